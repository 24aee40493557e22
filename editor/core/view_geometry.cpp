#include "editor/core/view_geometry.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <cmath>

namespace donut::editor {

const char* toString(AxisLock lock) {
    switch (lock) {
        case AxisLock::none: return "free";
        case AxisLock::x: return "X";
        case AxisLock::y: return "Y";
        case AxisLock::z: return "Z";
    }
    return "?";
}

glm::vec3 axisVector(AxisLock lock) {
    switch (lock) {
        case AxisLock::x: return {1, 0, 0};
        case AxisLock::y: return {0, 1, 0};
        case AxisLock::z: return {0, 0, 1};
        case AxisLock::none: break;
    }
    return glm::vec3(0.0f);
}

CameraAxes cameraAxes(const OrbitCamera& camera) {
    const glm::mat4 v = camera.view();
    return {{v[0][0], v[1][0], v[2][0]}, {v[0][1], v[1][1], v[2][1]}, {-v[0][2], -v[1][2], -v[2][2]}};
}

std::optional<glm::vec3> hitPlane(const Ray& ray, const glm::vec3& point, const glm::vec3& normal) {
    const double along = glm::dot(ray.direction, glm::dvec3(normal));
    if (std::abs(along) < 1e-9) return std::nullopt;  // the ray runs in the plane
    const double t = glm::dot(glm::dvec3(point) - ray.origin, glm::dvec3(normal)) / along;
    if (t <= 0.0) return std::nullopt;
    return glm::vec3(ray.origin + t * ray.direction);
}

std::optional<double> closestOnLine(const Ray& ray, const glm::vec3& origin, const glm::vec3& axis) {
    const glm::dvec3 a(axis), w = ray.origin - glm::dvec3(origin);
    const double b = glm::dot(a, ray.direction), d = glm::dot(a, w), e = glm::dot(ray.direction, w);
    const double denominator = 1.0 - b * b;  // both directions are unit
    if (denominator < 1e-6) return std::nullopt;  // the axis points along the ray
    return (d - b * e) / denominator;
}

PointerDrag::PointerDrag(int point, const glm::vec3& position, const glm::vec3& viewDirection, glm::vec2 screen,
                         const Ray& ray)
    : point_(point), planeNormal_(viewDirection), planePoint_(position), lastScreen_(screen),
      lastHit_(hitPlane(ray, position, viewDirection)), lineOrigin_(position) {}

glm::vec3 PointerDrag::moveTo(const Ray& ray, glm::vec2 screen, AxisLock lock, const glm::vec3& position, float factor) {
    lastScreen_ = screen;
    if (lock != AxisLock::none) {
        // Along the locked world axis through the point: the spot on that
        // line nearest the pointer's ray.
        const glm::vec3 axis = axisVector(lock);
        if (lock_ != lock || !lastParam_) {
            lock_ = lock;
            lineOrigin_ = position;
            lastParam_ = closestOnLine(ray, lineOrigin_, axis);
            return glm::vec3(0.0f);
        }
        const auto param = closestOnLine(ray, lineOrigin_, axis);
        if (!param) return glm::vec3(0.0f);
        const glm::vec3 delta = axis * float((*param - *lastParam_) * double(factor));
        lastParam_ = param;
        return delta;
    }
    if (lock_ != AxisLock::none) {  // a lock was just released: start again from here
        lock_ = AxisLock::none;
        planePoint_ = position;
        lastHit_ = hitPlane(ray, planePoint_, planeNormal_);
        return glm::vec3(0.0f);
    }
    const auto hit = hitPlane(ray, planePoint_, planeNormal_);
    if (!hit) return glm::vec3(0.0f);
    const glm::vec3 delta = lastHit_ ? (*hit - *lastHit_) * factor : glm::vec3(0.0f);
    lastHit_ = hit;
    return delta;
}

glm::vec3 PointerDrag::depth(float distance, AxisLock lock, const Ray& lastRay) {
    glm::vec3 delta = planeNormal_ * distance;
    if (lock != AxisLock::none) delta = axisVector(lock) * glm::dot(delta, axisVector(lock));
    planePoint_ += planeNormal_ * distance;
    lastHit_ = hitPlane(lastRay, planePoint_, planeNormal_);
    lastParam_.reset();
    return delta;
}

}  // namespace donut::editor
