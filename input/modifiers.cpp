#include "input/modifiers.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace donut::input {
namespace {

float remap(float magnitude, const DeadZone& zone) {
    if (magnitude <= zone.lower) return 0.0f;
    if (magnitude >= zone.upper) return 1.0f;
    return (magnitude - zone.lower) / (zone.upper - zone.lower);
}

float signedPower(float v, float exponent) { return std::copysign(std::pow(std::abs(v), exponent), v); }

struct Apply {
    glm::vec2 value;
    bool isVector;
    float deltaTime;

    glm::vec2 operator()(const DeadZone& zone) const {
        if (zone.kind == DeadZone::Kind::axial || !isVector)
            return {std::copysign(remap(std::abs(value.x), zone), value.x),
                    std::copysign(remap(std::abs(value.y), zone), value.y)};
        const float length = glm::length(value);
        if (length <= zone.lower) return glm::vec2(0.0f);
        return value / length * remap(length, zone);
    }
    glm::vec2 operator()(const Scale& s) const { return value * s.factor; }
    glm::vec2 operator()(const Invert& inv) const { return {inv.x ? -value.x : value.x, inv.y ? -value.y : value.y}; }
    glm::vec2 operator()(const Exponent& e) const {
        if (!isVector) return {signedPower(value.x, e.exponent), signedPower(value.y, e.exponent)};
        const float length = glm::length(value);
        if (length == 0.0f) return value;
        return value / length * std::pow(length, e.exponent);
    }
    glm::vec2 operator()(const Swizzle&) const { return {value.y, value.x}; }
    glm::vec2 operator()(const DeltaTime&) const { return value * deltaTime; }
};

}  // namespace

glm::vec2 applyModifier(const Modifier& modifier, glm::vec2 value, bool isVector, float deltaTime) {
    return std::visit(Apply{value, isVector, deltaTime}, modifier);
}

glm::vec2 applyModifiers(const std::vector<Modifier>& modifiers, glm::vec2 value, bool isVector, float deltaTime) {
    for (const auto& m : modifiers) value = applyModifier(m, value, isVector, deltaTime);
    return value;
}

}  // namespace donut::input
