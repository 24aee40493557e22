#pragma once
// Turns device changes, each at its own moment, into InputSystem updates in
// time order, so nothing that happens between two frames (or inside one
// replay step) is lost and a chord is decided at the key's moment:
//
// - a change (a key, a button, the wheel, a whole trace line) gets one update
//   that sees the devices right after it, at its time, with a zero step;
//   before it, one update at the same time with the devices as they were
//   (and the cursor where it has moved), so a held key's nudge and a drag's
//   last motion count up to the change and not past it;
// - cursor motion alone makes no update: the next update sees the newest
//   position (a fast mouse costs nothing);
// - a held repeat or hold fires in an update at its exact deadline
//   (InputSystem::nextDeadline), so the count for a held duration does not
//   depend on frame or replay step;
// - advance(time) is the frame: those deadlines, then one update at `time`.
//
// After every update the listener runs (the editor driver, the recorder).
// Pure: the GLFW backend, the trace player and tests feed it.
#include "input/input_event.h"
#include "input/input_system.h"
#include "input/snapshot.h"

#include <functional>

namespace donut::input {

class InputTimeline {
public:
    // `seen` is what the actions saw (after the filter), at `time`.
    using Listener = std::function<void(const InputSnapshot& seen, double time)>;
    // Edits what the actions see in every update (the UI has the mouse).
    using Filter = std::function<void(InputSnapshot&)>;
    // Due moments one call handles at most; later ones wait for the next call
    // (a key held through a long stall fires at most this many times at once).
    static constexpr int kMaxDueUpdates = 256;

    explicit InputTimeline(InputSystem& input, Listener listener = {});
    void setListener(Listener listener) { listener_ = std::move(listener); }
    void setFilter(Filter filter) { filter_ = std::move(filter); }

    // The devices as the last change left them (delta and scroll zero).
    const InputSnapshot& state() const { return state_; }
    double time() const { return last_; }  // of the last update

    // The devices became `after` at `time` (its delta is ignored: the
    // timeline derives motion from positions; its scroll is this change's).
    void change(double time, const InputSnapshot& after);
    // One event applied to state(); a key already down going down again (OS
    // auto-repeat) changes nothing.
    void apply(const InputEvent& event);
    // A frame: due deadlines up to `time`, then one update at `time`.
    void advance(double time);

private:
    void runDue(double until);
    void update(double time);
    double clamp(double time) const { return started_ && time < last_ ? last_ : time; }

    InputSystem& input_;
    Listener listener_;
    Filter filter_;
    InputSnapshot state_;
    glm::vec2 positionAtLastUpdate_{0.0f};
    double last_ = 0.0;
    bool started_ = false;
};

}  // namespace donut::input
