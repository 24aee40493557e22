#include "editor/core/edit_history.h"

#include <utility>

namespace donut::editor {

void EditHistory::record(ControlNet before, std::string label, std::optional<std::string> pathBefore) {
    for (const Step& step : redo_) bytes_ -= step.bytes();
    redo_.clear();
    undo_.push_back({std::move(before), std::move(label), std::move(pathBefore)});
    bytes_ += undo_.back().bytes();
    while (undo_.size() > 1 && (undo_.size() > maxSteps_ || bytes_ > maxBytes_)) {
        bytes_ -= undo_.front().bytes();
        undo_.pop_front();
        ++dropped_;
    }
}

std::string EditHistory::swapWith(Step& step, ControlNet& current, std::string& path) {
    bytes_ -= step.bytes();
    std::swap(step.net, current);  // a load may have changed the net's size
    if (step.path) std::swap(*step.path, path);
    bytes_ += step.bytes();
    return step.label;
}

std::string EditHistory::undo(ControlNet& current, std::string& path) {
    if (undo_.empty()) return {};
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
    return swapWith(redo_.back(), current, path);
}

std::string EditHistory::redo(ControlNet& current, std::string& path) {
    if (redo_.empty()) return {};
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
    return swapWith(undo_.back(), current, path);
}

}  // namespace donut::editor
