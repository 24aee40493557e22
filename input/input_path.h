#pragma once
// Binding paths name one control of one kind of device:
//   /keyboard/key/<key>            button   (shift, control, alt, super: either side)
//   /mouse/button/<left|right|middle>  button
//   /mouse/delta[/x|/y]            vector2 (axis), cursor pixels this update
//   /mouse/scroll[/x|/y]           vector2 (axis), wheel steps this update
//   /mouse/pointer                 pose, the cursor
//   /gamepad/button/<name>         button   (any connected gamepad)
//   /gamepad/stick/<left|right>[/x|/y]  vector2 (axis), -1..1, y up
//   /gamepad/trigger/<left|right>  axis, 0..1
//   /gamepad/pointer               pose, a crosshair at the centre of the view
#include "input/snapshot.h"

#include <glm/vec2.hpp>

#include <string>
#include <string_view>

namespace donut::input {

enum class DeviceKind { keyboard, mouse, gamepad };
enum class ValueKind { button, axis, vector2, pose };

enum class Control {
    key, key_alias, mouse_button, mouse_delta, mouse_scroll, mouse_pointer,
    gamepad_button, gamepad_stick, gamepad_trigger, gamepad_pointer
};

struct InputPath {
    Control control = Control::key;
    int code = 0;        // key, button, stick or trigger index
    int component = -1;  // -1: the whole control; 0: x; 1: y
    std::string text;    // as written, for messages

    DeviceKind device() const;
    ValueKind kind() const;
    // Identity of the physical control, ignoring the component: two bindings
    // of /gamepad/stick/left and /gamepad/stick/left/x share one control.
    long controlId() const { return long(control) * 1000 + code; }
    std::string displayName() const;  // "Left Shift", "Left Stick X", "Mouse Wheel"
};

// Throws donut::Error whose message is the reason alone (the caller adds
// file, action and binding).
InputPath parseInputPath(std::string_view text);

std::string_view toString(ValueKind kind);
std::string_view toString(DeviceKind kind);

// The value of a non-pose control as a vec2: buttons 0/1 and axes in x.
// `pad` is the gamepad to read for gamepad paths (null: released).
glm::vec2 readControl(const InputPath& path, const InputSnapshot& snapshot, const GamepadState* pad);

// The pointer in normalised device coordinates (-1..1, y up).
glm::vec2 pointerScreen(const InputPath& path, const InputSnapshot& snapshot);

}  // namespace donut::input
