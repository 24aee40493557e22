#pragma once
// The angle between two directions, for the checks that compare normals.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace donut::reference {

// In degrees; a vector with no direction (zero, or not finite) agrees with
// none: 180.
inline double angleDegrees(const glm::dvec3& a, const glm::dvec3& b) {
    const double c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
    if (!std::isfinite(c)) return 180.0;
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace donut::reference
