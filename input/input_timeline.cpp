#include "input/input_timeline.h"

#include <algorithm>

namespace donut::input {
namespace {

// The state with only what the timeline keeps: no per-update motion.
InputSnapshot withoutDelta(InputSnapshot s) {
    s.mouse.delta = glm::vec2(0.0f);
    return s;
}

}  // namespace

InputTimeline::InputTimeline(InputSystem& input, Listener listener) : input_(input), listener_(std::move(listener)) {}

void InputTimeline::change(double time, const InputSnapshot& after) {
    time = clamp(time);
    const InputSnapshot next = withoutDelta(after);
    InputSnapshot moved = state_;
    moved.mouse.position = next.mouse.position;
    if (moved == next) {
        state_ = next;  // only the cursor moved: the next update sees it
        return;
    }
    runDue(time);
    // Time passes, and the cursor moves, with the devices as they were.
    state_.mouse.position = next.mouse.position;
    if (started_ && (time > last_ || state_.mouse.position != positionAtLastUpdate_)) update(time);
    state_ = next;
    update(time);
    state_.mouse.scroll = glm::vec2(0.0f);  // wheel steps count once
}

void InputTimeline::apply(const InputEvent& event) {
    InputSnapshot after = state_;
    using K = InputEvent::Kind;
    switch (event.kind) {
        case K::key:
            if (event.control < 0 || std::size_t(event.control) >= kMaxKeys) return;
            if (after.keyboard.isDown(Key(event.control)) == event.down) return;
            after.keyboard.press(Key(event.control), event.down);
            break;
        case K::mouseButton: {
            if (event.control < 0 || std::size_t(event.control) >= kMouseButtonCount) return;
            bool& button = after.mouse.buttons[std::size_t(event.control)];
            if (button == event.down) return;
            button = event.down;
            break;
        }
        case K::scroll:
            if (event.value == glm::vec2(0.0f)) return;
            after.mouse.scroll = event.value;
            break;
        case K::cursor: after.mouse.position = event.value; break;
    }
    change(event.time, after);
}

void InputTimeline::advance(double time) {
    time = clamp(time);
    runDue(time);
    update(time);
}

void InputTimeline::runDue(double until) {
    for (int n = 0; n < kMaxDueUpdates; ++n) {
        const auto due = input_.nextDeadline();
        if (!due || *due > until) return;
        update(clamp(*due));
        const auto next = input_.nextDeadline();
        if (next && *next <= *due) return;  // no progress: leave it to the next update
    }
}

void InputTimeline::update(double time) {
    InputSnapshot seen = state_;
    seen.mouse.delta = started_ ? state_.mouse.position - positionAtLastUpdate_ : glm::vec2(0.0f);
    if (filter_) filter_(seen);
    input_.update(seen, time);
    started_ = true;
    last_ = time;
    positionAtLastUpdate_ = state_.mouse.position;
    if (listener_) listener_(seen, time);
}

}  // namespace donut::input
