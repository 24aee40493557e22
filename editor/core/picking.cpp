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

std::optional<ScreenPoint> projectToScreen(const OrbitCamera& camera, const Viewport& viewport, const glm::vec3& world) {
    if (viewport.empty()) return std::nullopt;
    const glm::vec4 clip = camera.projection(viewport.aspect()) * camera.view() * glm::vec4(world, 1.0f);
    if (clip.w <= 1e-6f) return std::nullopt;
    const glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return ScreenPoint{{(ndc.x + 1.0f) * 0.5f * float(viewport.width), (1.0f - ndc.y) * 0.5f * float(viewport.height)},
                       glm::length(world - camera.eye())};
}

std::optional<int> pickControlPoint(const ControlNet& net, const OrbitCamera& camera, const Viewport& viewport,
                                    const PickQuery& query, const OccluderSource& occluder) {
    if (viewport.empty()) return std::nullopt;
    const glm::vec2 pointer = toPixel(query.screen, viewport);
    std::optional<int> best;
    float bestPixels = query.radiusPixels, bestDepth = 0.0f;
    for (int i = 0; i < net.pointCount(); ++i) {
        const auto onScreen = projectToScreen(camera, viewport, net.point(i));
        if (!onScreen) continue;
        const float pixels = glm::length(onScreen->pixel - pointer);
        if (pixels > query.radiusPixels) continue;
        // Closest to the pointer; between equals, the nearer one.
        if (best && (pixels > bestPixels || (pixels == bestPixels && onScreen->eyeDistance >= bestDepth))) continue;
        const SurfaceRaycaster* surface = query.xray || !occluder ? nullptr : occluder();
        if (surface != nullptr && hiddenBySurface(net, camera, i, *surface)) continue;
        best = i;
        bestPixels = pixels;
        bestDepth = onScreen->eyeDistance;
    }
    return best;
}

std::vector<int> pointsInRect(const ControlNet& net, const OrbitCamera& camera, const Viewport& viewport,
                              const ScreenRect& rect, bool xray, const OccluderSource& occluder) {
    std::vector<int> inside;
    const glm::vec2 lo = glm::min(rect.a, rect.b), hi = glm::max(rect.a, rect.b);
    for (int i = 0; i < net.pointCount(); ++i) {
        const auto onScreen = projectToScreen(camera, viewport, net.point(i));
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
