#pragma once
// Normalisation at the device edge, kept out of the GLFW backend so it can be
// tested: GLFW reports sticks with y down and triggers -1 (rest) .. 1.
#include "input/snapshot.h"

#include <array>
#include <string>

namespace donut::input {

// In GLFW's order: GLFW_GAMEPAD_AXIS_LEFT_X .. GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER.
struct RawGamepad {
    int id = 0;
    std::string name;
    std::array<bool, kGamepadButtonCount> buttons{};
    std::array<float, 6> axes{};
};

float normalizeTrigger(float raw);  // -1..1 -> 0..1, clamped
// y flipped to up, clamped to the unit disc, a small radial dead zone against
// drift (rescaled so the response stays continuous).
glm::vec2 normalizeStick(float x, float y, float deadZone);

// A mapping without a trigger makes GLFW report exactly 0 for it, which would
// read as half pressed. A trigger counts as present once it has reported
// anything else (a real trigger rests at -1), per connected pad.
class GamepadNormalizer {
public:
    explicit GamepadNormalizer(float stickDeadZone = 0.08f) : stickDeadZone_(stickDeadZone) {}
    GamepadState normalize(const RawGamepad& raw);
    void forget(int id) { seen_[std::size_t(id) % seen_.size()] = {}; }  // on disconnect

private:
    float stickDeadZone_;
    std::array<std::array<bool, 2>, 16> seen_{};
};

}  // namespace donut::input
