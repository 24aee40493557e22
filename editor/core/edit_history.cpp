#include "editor/core/edit_history.h"

#include <utility>

namespace donut::editor {

void EditHistory::record(ControlNet before, std::string label) {
    undo_.push_back({std::move(before), std::move(label)});
    if (undo_.size() > maxSteps_) undo_.pop_front();
    redo_.clear();
}

std::string EditHistory::undo(ControlNet& current) {
    if (undo_.empty()) return {};
    Step step = std::move(undo_.back());
    undo_.pop_back();
    std::swap(step.net, current);
    redo_.push_back(std::move(step));
    return redo_.back().label;
}

std::string EditHistory::redo(ControlNet& current) {
    if (redo_.empty()) return {};
    Step step = std::move(redo_.back());
    redo_.pop_back();
    std::swap(step.net, current);
    undo_.push_back(std::move(step));
    return undo_.back().label;
}

}  // namespace donut::editor
