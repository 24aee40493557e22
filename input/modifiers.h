#pragma once
// Per-binding value processing, applied in the order the bindings file lists
// them. Values travel as vec2: a button or axis value sits in x.
#include <glm/vec2.hpp>

#include <variant>
#include <vector>

namespace donut::input {

// Maps a magnitude in [lower, upper] to [0, 1]: at or below lower reads 0, at
// or above upper reads 1. radial: on the vector's length, keeping its
// direction (sticks); axial: on each component on its own (triggers, axes).
struct DeadZone {
    enum class Kind { radial, axial } kind = Kind::radial;
    float lower = 0.2f;
    float upper = 1.0f;
};
struct Scale {
    glm::vec2 factor{1.0f};
};
struct Invert {
    bool x = true, y = true;
};
// sign(v) * |v|^exponent: on each component for axes, on the length for vectors.
struct Exponent {
    float exponent = 2.0f;
};
// Swaps x and y: an axis then drives a vector's y.
struct Swizzle {};
// Multiplies by the update's time step: turns a rate (units per second, from
// a stick or a held key) into an amount for this update, like mouse motion.
struct DeltaTime {};

using Modifier = std::variant<DeadZone, Scale, Invert, Exponent, Swizzle, DeltaTime>;

// `isVector`: the value has two meaningful components (changes radial and
// exponent behaviour).
glm::vec2 applyModifier(const Modifier& modifier, glm::vec2 value, bool isVector, float deltaTime);
glm::vec2 applyModifiers(const std::vector<Modifier>& modifiers, glm::vec2 value, bool isVector, float deltaTime);

}  // namespace donut::input
