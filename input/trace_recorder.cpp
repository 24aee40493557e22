#include "input/trace.h"

#include <ostream>

namespace donut::input {

void TraceRecorder::record(double time, const InputSnapshot& s) {
    if (first_ || s.keyboard != last_.keyboard) out_ << traceKeyboardLine(time, s.keyboard) << '\n';
    const MouseState& m = s.mouse;
    const MouseState& before = last_.mouse;
    // Delta is not written: the player derives it from successive positions.
    if (first_ || m.position != before.position || m.buttons != before.buttons || m.windowSize != before.windowSize ||
        m.present != before.present || m.scroll != glm::vec2(0.0f) || before.scroll != glm::vec2(0.0f))
        out_ << traceMouseLine(time, m) << '\n';
    for (const auto& pad : last_.gamepads)
        if (!s.gamepad(pad.id)) out_ << traceDisconnectLine(time, pad.id) << '\n';
    for (const auto& pad : s.gamepads) {
        const GamepadState* old = last_.gamepad(pad.id);
        if (!old) out_ << traceConnectLine(time, pad) << '\n';
        if (!old || *old != pad) out_ << traceGamepadLine(time, pad) << '\n';
    }
    out_.flush();
    last_ = s;
    first_ = false;
}

}  // namespace donut::input
