#pragma once
// The window's frame loop, as state: when a frame is drawn (FramePacer),
// what it presents (render/window_present.h), which frames follow an idle
// wait (their interval is the wait: FrameRecord::afterIdle). The window front
// end (window_front_end.h) asks it before and after each step and frame; a
// new framebuffer size, an uncovered window or a new layout make the
// picture on screen stale: frames are drawn again, the next two whole. No
// GL, no GLFW.
#include "editor/app/frame_pacer.h"
#include "render/window_present.h"

#include <optional>

namespace donut::editor {

class FrameLoop {
public:
    explicit FrameLoop(bool viewOnlyPossible) : present_(viewOnlyPossible) {}

    // Before the step: how long to wait for events (FramePacer::waitSeconds);
    // the caller waits, then says so with slept().
    std::optional<double> waitSeconds(bool busy, bool gamepadsConnected, std::optional<double> deadline,
                                      double now) const {
        return pacer_.waitSeconds(busy, gamepadsConnected, deadline, now);
    }
    void slept() { slept_ = true; }
    // The framebuffer's size this iteration (the window's first counts as new).
    void framebufferSized(int width, int height);
    // The screen's picture is stale (uncovered, laid out anew): draw, whole.
    void invalidate();
    // Something changed the picture (input, a replay, time): draw.
    void noteActivity() { pacer_.noteActivity(); }

    bool shouldDraw() const { return pacer_.shouldDraw(); }
    bool lastBeforeIdle() const { return pacer_.lastBeforeIdle(); }
    // WindowPresent's, for the frame about to be drawn.
    bool needsPanel(bool readBack) const { return present_.needsPanel(readBack); }
    bool presentsWhole(bool changedOutsideView) const { return present_.presentsWhole(changedOutsideView); }
    // After the frame was presented (`whole` or its view alone): whether an
    // idle wait came since the last presented frame.
    bool presented(bool whole);

private:
    FramePacer pacer_;
    WindowPresent present_;
    bool slept_ = false;
    int width_ = 0, height_ = 0;
};

}  // namespace donut::editor
