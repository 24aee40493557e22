#include "input/gamepad_normalize.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>

namespace donut::input {

float normalizeTrigger(float raw) { return std::clamp((raw + 1.0f) * 0.5f, 0.0f, 1.0f); }

glm::vec2 normalizeStick(float x, float y, float deadZone) {
    glm::vec2 v{x, -y};
    const float length = glm::length(v);
    if (length <= deadZone) return glm::vec2(0.0f);
    const float scaled = std::min(1.0f, (length - deadZone) / (1.0f - deadZone));
    return v / length * scaled;
}

GamepadState GamepadNormalizer::normalize(const RawGamepad& raw) {
    GamepadState g;
    g.id = raw.id;
    g.name = raw.name;
    g.buttons = raw.buttons;
    g.sticks[0] = normalizeStick(raw.axes[0], raw.axes[1], stickDeadZone_);
    g.sticks[1] = normalizeStick(raw.axes[2], raw.axes[3], stickDeadZone_);
    auto& seen = seen_[std::size_t(raw.id) % seen_.size()];
    for (std::size_t i = 0; i < 2; ++i) {
        const float value = raw.axes[4 + i];
        seen[i] = seen[i] || value != 0.0f;
        g.triggerPresent[i] = seen[i];
        g.triggers[i] = seen[i] ? normalizeTrigger(value) : 0.0f;
    }
    return g;
}

}  // namespace donut::input
