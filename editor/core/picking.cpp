#include "editor/core/picking.h"

#include "editor/core/view_geometry.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vector_relational.hpp>
#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace donut::editor {

bool hiddenBySurface(const ControlNet& net, const OrbitCamera& camera, int point, const SurfaceRaycaster& surface) {
    // A point lying on the surface must still count as visible.
    const double depthSlack = 1e-3 * std::max(net.extent(), 1e-6);
    const glm::dvec3 eye(camera.eye());
    const glm::dvec3 toPoint = glm::dvec3(net.point(point)) - eye;
    const auto hit = surface.cast({eye, glm::normalize(toPoint)});
    return hit && hit->distance < glm::length(toPoint) - depthSlack;
}

glm::vec2 toPixel(glm::vec2 screen, const Viewport& viewport) {
    return {(screen.x + 1.0f) * 0.5f * float(viewport.width), (1.0f - screen.y) * 0.5f * float(viewport.height)};
}

ScreenProjector::ScreenProjector(const OrbitCamera& camera, const Viewport& viewport)
    : viewport_(viewport), eye_(camera.eye()) {
    if (!viewport.empty()) viewProjection_ = camera.projection(viewport.aspect()) * camera.view();
}

std::optional<ScreenPoint> ScreenProjector::operator()(const glm::vec3& world) const {
    if (viewport_.empty()) return std::nullopt;
    const glm::vec4 clip = viewProjection_ * glm::vec4(world, 1.0f);
    if (clip.w <= 1e-6f) return std::nullopt;
    const glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return ScreenPoint{{(ndc.x + 1.0f) * 0.5f * float(viewport_.width), (1.0f - ndc.y) * 0.5f * float(viewport_.height)},
                       glm::length(world - eye_)};
}

std::optional<ScreenPoint> projectToScreen(const OrbitCamera& camera, const Viewport& viewport, const glm::vec3& world) {
    return ScreenProjector(camera, viewport)(world);
}

std::optional<int> pickControlPoint(const ControlNet& net, const OrbitCamera& camera, const Viewport& viewport,
                                    const PickQuery& query, const OccluderSource& occluder) {
    if (viewport.empty()) return std::nullopt;
    const glm::vec2 pointer = toPixel(query.screen, viewport);
    // The points within the radius, closest to the pointer first; between
    // equals, the nearer one, then the lower index. The first the surface
    // does not hide wins: one ray cast per hidden point in front of it.
    struct Candidate {
        float pixels, depth;
        int point;
        bool operator<(const Candidate& o) const {
            return pixels != o.pixels ? pixels < o.pixels : (depth != o.depth ? depth < o.depth : point < o.point);
        }
    };
    std::vector<Candidate> candidates;
    const ScreenProjector project(camera, viewport);
    for (int i = 0; i < net.pointCount(); ++i) {
        const auto onScreen = project(net.point(i));
        if (!onScreen) continue;
        const float pixels = glm::length(onScreen->pixel - pointer);
        if (pixels <= query.radiusPixels) candidates.push_back({pixels, onScreen->eyeDistance, i});
    }
    std::sort(candidates.begin(), candidates.end());
    const SurfaceRaycaster* surface = query.xray || !occluder || candidates.empty() ? nullptr : occluder();
    for (const Candidate& c : candidates)
        if (surface == nullptr || !hiddenBySurface(net, camera, c.point, *surface)) return c.point;
    return std::nullopt;
}

std::vector<int> pointsInRect(const ControlNet& net, const OrbitCamera& camera, const Viewport& viewport,
                              const ScreenRect& rect, bool xray, const OccluderSource& occluder) {
    std::vector<int> inside;
    const glm::vec2 lo = glm::min(rect.a, rect.b), hi = glm::max(rect.a, rect.b);
    const ScreenProjector project(camera, viewport);
    for (int i = 0; i < net.pointCount(); ++i) {
        const auto onScreen = project(net.point(i));
        if (!onScreen || glm::any(glm::lessThan(onScreen->pixel, lo)) || glm::any(glm::greaterThan(onScreen->pixel, hi)))
            continue;
        const SurfaceRaycaster* surface = xray || !occluder ? nullptr : occluder();
        if (surface != nullptr && hiddenBySurface(net, camera, i, *surface)) continue;
        inside.push_back(i);
    }
    return inside;
}

SelectionBox SelectionBox::begin(const OrbitCamera& camera, const Viewport& viewport, glm::vec2 screen) {
    const Ray ray = camera.pixelRay(toPixel(screen, viewport), std::max(viewport.width, 1), std::max(viewport.height, 1));
    const glm::vec3 target = camera.target();
    return {glm::dvec3(hitPlane(ray, target, cameraAxes(camera).forward).value_or(target)), screen};
}

std::optional<ScreenRect> SelectionBox::rect(const OrbitCamera& camera, const Viewport& viewport) const {
    const auto start = projectToScreen(camera, viewport, glm::vec3(anchor));
    if (!start) return std::nullopt;
    return ScreenRect{start->pixel, toPixel(now, viewport)};
}

int occluderLevel(const ControlNet& net) {
    // About 100k cast vertices at most; 33 (the raycaster's default) for small nets.
    const double perPatch = 100000.0 / double(net.patchCount());
    return std::clamp(int(std::sqrt(perPatch)), 4, SurfaceRaycaster::defaultLevel);
}

}  // namespace donut::editor
