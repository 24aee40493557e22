#pragma once
// One thing a device did, at its own moment: what the GLFW callbacks push
// between two frames and tests write by hand. InputTimeline turns them, in
// order, into InputSystem updates.
#include "input/controls.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <vector>

namespace donut::input {

struct InputEvent {
    enum class Kind { key, mouseButton, scroll, cursor } kind = Kind::key;
    double time = 0.0;       // seconds, on the clock the updates use
    int control = 0;         // a Key (key) or a MouseButton (mouseButton)
    bool down = false;       // key, mouseButton
    glm::vec2 value{0.0f};   // scroll: wheel steps; cursor: window pixels, y down

    static InputEvent keyChange(double time, Key key, bool down) { return {Kind::key, time, int(key), down, {}}; }
    static InputEvent button(double time, MouseButton b, bool down) { return {Kind::mouseButton, time, int(b), down, {}}; }
    static InputEvent scroll(double time, glm::vec2 steps) { return {Kind::scroll, time, 0, false, steps}; }
    static InputEvent cursor(double time, glm::vec2 pixel) { return {Kind::cursor, time, 0, false, pixel}; }
    bool operator==(const InputEvent&) const = default;
};

// Events in arrival order. Cursor motion coalesces: a cursor event right
// after another replaces it, so a fast mouse queues one position between two
// key, button or wheel events, and each of those still sees the cursor where
// it was at its moment.
class InputEventQueue {
public:
    void push(const InputEvent& event) {
        const bool motion = event.kind == InputEvent::Kind::cursor;
        if (motion && !events_.empty() && events_.back().kind == InputEvent::Kind::cursor) events_.back() = event;
        else events_.push_back(event);
    }
    bool empty() const { return events_.empty(); }
    std::size_t size() const { return events_.size(); }
    // Everything queued, oldest first; the queue is empty afterwards.
    std::vector<InputEvent> take() {
        std::vector<InputEvent> taken;
        taken.swap(events_);
        return taken;
    }
    // The same for events stamped when they were dispatched (GLFW), which can
    // be a whole slow frame after they happened; `since`: when the previous
    // batch was taken, the earliest any of these can have happened. A release
    // moves as early as the order allows (to the event before it, or
    // `since`), so a key counts as held only for what is known: a quick tap
    // that spans a slow frame stays a tap instead of a hold that fires a
    // repeat, and a repeat or a nudge stops at most a frame early.
    std::vector<InputEvent> take(double since) {
        std::vector<InputEvent> taken = take();
        double before = since;
        for (InputEvent& e : taken) {
            const bool release = (e.kind == InputEvent::Kind::key || e.kind == InputEvent::Kind::mouseButton) && !e.down;
            e.time = release ? before : std::max(e.time, before);
            before = e.time;
        }
        return taken;
    }
    void clear() { events_.clear(); }

private:
    std::vector<InputEvent> events_;
};

}  // namespace donut::input
