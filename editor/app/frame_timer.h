#pragma once
// The interval between presented frames, with the levels in force
// (editor/core/frame_stats.h): each presented frame's interval is the time
// since the previous one, the first's since start() (or the timer's
// construction). The clock is steady_clock; tests pass the moments in.
#include "editor/core/editor.h"
#include "editor/core/frame_stats.h"

#include <chrono>

namespace donut::editor {

// What a frame showed: the editor's N in force, net revision and adaptive
// mode, the level drawn, and how it came (`afterIdle`, `viewOnly`); its
// interval is FrameTimer's to fill in.
FrameRecord shownFrame(const Editor& editor, int drawnLevel, bool afterIdle, bool viewOnly);

class FrameTimer {
public:
    using Clock = std::chrono::steady_clock;

    void start(Clock::time_point now = Clock::now()) { previous_ = now; }
    void presented(FrameRecord frame, Clock::time_point now = Clock::now());
    const FrameStats& stats() const { return stats_; }

private:
    FrameStats stats_;
    Clock::time_point previous_ = Clock::now();
};

}  // namespace donut::editor
