#pragma once
// Undo / redo as whole-net snapshots: nets are small (the default has 16
// points) and a snapshot can never get out of step with the edit it undoes.
#include "engine/control_net.h"

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

namespace donut::editor {

class EditHistory {
public:
    explicit EditHistory(std::size_t maxSteps = 256) : maxSteps_(maxSteps) {}

    // Records one finished edit: `before` is what undo brings back. Clears
    // the redo list.
    void record(ControlNet before, std::string label);

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    // Swaps `current` with the stored net; returns the step's label, or an
    // empty string when there is nothing to undo / redo.
    std::string undo(ControlNet& current);
    std::string redo(ControlNet& current);
    std::size_t undoCount() const { return undo_.size(); }
    std::size_t redoCount() const { return redo_.size(); }

private:
    struct Step {
        ControlNet net;
        std::string label;
    };
    std::size_t maxSteps_;
    std::deque<Step> undo_;
    std::vector<Step> redo_;
};

}  // namespace donut::editor
