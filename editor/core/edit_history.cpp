#include "editor/core/edit_history.h"

#include <utility>

namespace donut::editor {

void EditHistory::record(ControlNet before, std::string label) {
    for (const Step& step : redo_) bytes_ -= step.bytes();
    redo_.clear();
    undo_.push_back({std::move(before), std::move(label)});
    bytes_ += undo_.back().bytes();
    while (undo_.size() > 1 && (undo_.size() > maxSteps_ || bytes_ > maxBytes_)) {
        bytes_ -= undo_.front().bytes();
        undo_.pop_front();
        ++dropped_;
    }
}

std::string EditHistory::undo(ControlNet& current) {
    if (undo_.empty()) return {};
    Step step = std::move(undo_.back());
    undo_.pop_back();
    bytes_ -= step.bytes();
    std::swap(step.net, current);  // a load may have changed the net's size
    bytes_ += step.bytes();
    redo_.push_back(std::move(step));
    return redo_.back().label;
}

std::string EditHistory::redo(ControlNet& current) {
    if (redo_.empty()) return {};
    Step step = std::move(redo_.back());
    redo_.pop_back();
    bytes_ -= step.bytes();
    std::swap(step.net, current);
    bytes_ += step.bytes();
    undo_.push_back(std::move(step));
    return undo_.back().label;
}

}  // namespace donut::editor
