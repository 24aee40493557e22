#include "editor/core/surface_probe.h"

#include "editor/core/editor.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/surface/spline_direction.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <utility>

namespace donut::editor {

namespace {

// The same point seen from the other side (curvature.h's conventions).
void turnOver(SurfaceCurvature& c) {
    c.normal = -c.normal;
    c.L = -c.L;
    c.M = -c.M;
    c.N = -c.N;
    c.mean = -c.mean;
    const double k1 = c.k1;
    c.k1 = -c.k2;
    c.k2 = -k1;
    c.radius1 = radiusOfCurvature(c.k1);
    c.radius2 = radiusOfCurvature(c.k2);
    std::swap(c.direction1, c.direction2);
}

std::string number(double value) { return fmt::format("{:.4g}", value); }

}  // namespace

SurfaceProbe probeAt(const ControlNet& net, PatchId patch, double u, double v, float orientation) {
    const NurbsSample sample = evaluateNurbs(net, patch, u, v);
    SurfaceProbe probe{patch, u, v, sample.position, surfaceCurvature(sample)};
    if (orientation < 0.0f && !probe.curvature.singular) turnOver(probe.curvature);
    return probe;
}

double grevilleParameter(const ControlNet& net, RefineDirection direction, int index) {
    const bool rows = direction == RefineDirection::rows;
    const SplineDirection& d = rows ? net.uDirection() : net.vDirection();
    const std::vector<double> t = breakpoints(d, rows ? net.rows() : net.cols());
    return (extendedKnot(t, d.closure, index - 2) + extendedKnot(t, d.closure, index - 1) +
            extendedKnot(t, d.closure, index)) /
           3.0;
}

SurfaceProbe probeAtPoint(const ControlNet& net, int point, float orientation) {
    const auto [row, u] = patchAtParameter(net, RefineDirection::rows, grevilleParameter(net, RefineDirection::rows, point / net.cols()));
    const auto [col, v] = patchAtParameter(net, RefineDirection::cols, grevilleParameter(net, RefineDirection::cols, point % net.cols()));
    SurfaceProbe probe = probeAt(net, {row, col}, u, v, orientation);
    probe.point = point;
    return probe;
}

std::vector<std::string> probeLines(const SurfaceProbe& p) {
    const std::string where = p.underPointer ? "pointer" : fmt::format("point {}", p.point);
    std::vector<std::string> lines{
        fmt::format("probe ({}): patch ({}, {}) u {:.3f} v {:.3f}", where, p.patch.row, p.patch.col, p.u, p.v)};
    const SurfaceCurvature& c = p.curvature;
    if (c.singular) {
        lines.push_back("singular: no normal, no curvature here");
        return lines;
    }
    lines.push_back(fmt::format("K {} 1/L^2, H {} 1/L", number(c.gaussian), number(c.mean)));
    lines.push_back(fmt::format("k1 {}, k2 {} 1/L{}", number(c.k1), number(c.k2), c.umbilic ? " (umbilic)" : ""));
    lines.push_back(fmt::format("radii 1/|k| {}, {} L", number(std::abs(c.radius1)), number(std::abs(c.radius2))));
    return lines;
}

std::vector<ProbeSegment> principalSegments(const SurfaceProbe& probe, double length) {
    if (probe.curvature.singular) return {};
    const auto along = [&](const glm::dvec3& d) {
        return ProbeSegment{glm::vec3(probe.position - 0.5 * length * d), glm::vec3(probe.position + 0.5 * length * d)};
    };
    return {along(probe.curvature.direction1), along(probe.curvature.direction2)};
}

double worldLength(const OrbitCamera& camera, const Viewport& viewport, const glm::dvec3& point, double pixels) {
    const glm::dvec3 eye(camera.eye()), forward = glm::normalize(glm::dvec3(camera.target()) - eye);
    const double depth = std::max(glm::dot(point - eye, forward), 1e-6);
    return pixels * 2.0 * depth * std::tan(glm::radians(double(camera.fovDegrees())) / 2.0) /
           double(std::max(viewport.height, 1));
}

const std::optional<SurfaceProbe>& ProbeTracker::update(const Editor& editor) {
    const SelectionController& selector = editor.selector();
    const OrbitCamera& camera = editor.view().camera();
    Key key{editor.document().netRevision(), selector.pointer(), editor.selection().active(), camera.view(),
            camera.fovDegrees(), editor.view().viewport()};
    if (key_ && *key_ == key) return probe_;
    if (orientationRevision_ != key.netRevision) {
        orientation_ = netOrientation(editor.net());
        orientationRevision_ = key.netRevision;
    }
    probe_.reset();
    if (const auto hit = key.pointer ? selector.surfaceUnder(*key.pointer) : std::nullopt) {
        probe_ = probeAt(editor.net(), hit->patch, hit->u, hit->v, orientation_);
        probe_->underPointer = true;
    } else if (key.active) {
        probe_ = probeAtPoint(editor.net(), *key.active, orientation_);
    }
    key_ = std::move(key);
    return probe_;
}

}  // namespace donut::editor
