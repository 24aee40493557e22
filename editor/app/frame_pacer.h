#pragma once
// Render on demand: a window with nothing happening sleeps (the window
// front end's glfwWaitEventsTimeout) instead of drawing. Input wakes it; what
// time alone moves (a held nudge or camera key, a stick:
// InputSystem::continuous), a replay and the frames ImGui needs to settle
// after a change keep it drawing; a held key's next repeat or hold
// (InputSystem::nextDeadline) ends the sleep. No GLFW, no clock of its own:
// the caller passes the time in and does the waiting.
#include <optional>

namespace donut::editor {

class FramePacer {
public:
    // Frames drawn after the last change: ImGui lays out hover and auto-sized
    // windows a frame late.
    static constexpr int settleFrames = 3;
    // The longest sleep: signals and gamepad state are looked at this often.
    static constexpr double idleWaitSeconds = 0.25;
    static constexpr double gamepadPollSeconds = 1.0 / 60.0;

    void noteActivity() { quietFrames_ = 0; }
    bool shouldDraw() const { return quietFrames_ < settleFrames; }
    // The frame about to be drawn is the last before the window sleeps,
    // unless something (input, a replay, time) keeps it drawing.
    bool lastBeforeIdle() const { return quietFrames_ == settleFrames - 1; }
    void drew() { ++quietFrames_; }
    // How long to wait for events at `now`: none (poll and go on) while
    // `busy` or frames are still to be drawn; else idleWaitSeconds, or
    // gamepadPollSeconds with gamepads connected, and never past `deadline`
    // (0 once it is due). Seconds on the caller's clock.
    std::optional<double> waitSeconds(bool busy, bool gamepadsConnected, std::optional<double> deadline,
                                      double now) const;

private:
    int quietFrames_ = 0;
};

}  // namespace donut::editor
