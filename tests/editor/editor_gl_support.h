#pragma once
// What the tests that run the real `donut` binary share: the default
// camera's axes (the direction a keyboard nudge moves a point) and a
// tolerant point comparison.
#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>

namespace donut::editor::gltest {

// The default camera (config/render.json): yaw 30, pitch 35 degrees.
inline const float yaw = glm::radians(30.0f), pitch = glm::radians(35.0f);
inline const glm::vec3 cameraRight(-std::sin(yaw), std::cos(yaw), 0.0f);
inline const glm::vec3 cameraUp(-std::sin(pitch) * std::cos(yaw), -std::sin(pitch) * std::sin(yaw), std::cos(pitch));

inline void requireNear(const glm::vec3& a, const glm::vec3& b) {
    INFO("(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")");
    REQUIRE(glm::length(a - b) < 1e-3f);
}

}  // namespace donut::editor::gltest
