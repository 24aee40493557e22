#pragma once
// Checks of an evaluated grid of any net (engine/surface/nurbs_grid.h's
// layout) against the independent reference (reference/nurbs_reference.h):
// each grid vertex mapped to its global parameters through the breakpoints.
// Shared by the GPU pass's and the CPU evaluators' tests.
#include "engine/base/worst_error.h"
#include "engine/surface/control_net.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "engine/surface/surface_samples.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/reference/nurbs_test_support.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace donut::test {

// `net` with every point times `pointFactor` and every weight times
// `weightFactor`: the same surface, scaled. At 1e6 and 1e34 (a rational net)
// w P is beyond float's range, though every coordinate and weight is in it.
inline ControlNet scaledNet(const ControlNet& net, float pointFactor, float weightFactor) {
    std::vector<glm::vec3> points = net.points();
    for (glm::vec3& p : points) p *= pointFactor;
    std::vector<float> weights = net.weights();
    for (float& w : weights) w *= weightFactor;
    return ControlNet(net.rows(), net.cols(), points, net.uDirection(), net.vDirection(), weights);
}

// A net clamped both ways: the grid's four corners are its four corner points (in float, within 1e-5 of its extent).
inline void checkCornersInterpolated(const ControlNet& net, const SurfaceSamples& samples) {
    const SurfaceGrid& g = samples.grid;
    const auto corner = [&](int a, int b) { return glm::vec3(samples.positions[g.globalIndex(a, b)]); };
    const float tolerance = 1e-5f * float(net.extent());
    CHECK(glm::length(corner(0, 0) - net.at(0, 0)) <= tolerance);
    CHECK(glm::length(corner(g.ringCount() - 1, 0) - net.at(net.rows() - 1, 0)) <= tolerance);
    CHECK(glm::length(corner(0, g.tubeCount() - 1) - net.at(0, net.cols() - 1)) <= tolerance);
    CHECK(glm::length(corner(g.ringCount() - 1, g.tubeCount() - 1) - net.at(net.rows() - 1, net.cols() - 1)) <=
          tolerance);
}

inline std::string describe(const ControlNet& net) {
    return fmt::format("{} x {} net, u {}, v {}, {}uniform, {}rational", net.rows(), net.cols(),
                       net.uDirection().closure == Closure::clamped ? "clamped" : "periodic",
                       net.vDirection().closure == Closure::clamped ? "clamped" : "periodic",
                       net.uDirection().knots.empty() && net.vDirection().knots.empty() ? "" : "non-",
                       net.rational() ? "" : "non-");
}

// Grid line `line` of a direction: its owning patch (the last row of an open
// direction belongs to the last patch, at local 1) and the global parameter,
// from the breakpoints, as the reference takes it.
struct Line {
    int span = 0;
    double local = 0.0;
    double global = 0.0;
    double spanLength = 1.0;
};
inline Line gridLine(const ControlNet& net, bool u, int line, int patches, int span) {
    const int patch = std::min(line / span, patches - 1);
    const SplineDirection& d = u ? net.uDirection() : net.vDirection();
    const int points = u ? net.rows() : net.cols();
    const std::vector<double> t = breakpoints(d, points);
    Line l;
    l.span = u ? net.patchRowSpan(patch) : net.patchColSpan(patch);
    l.local = double(line - patch * span) / double(span);
    l.spanLength = t[std::size_t(l.span + 1)] - t[std::size_t(l.span)];
    l.global = t[std::size_t(l.span)] + l.local * l.spanLength;
    return l;
}

struct Agreement {
    double position = 0.0;       // worst distance over the net's extent
    double normalDegrees = 0.0;  // worst angle of t_u x t_v, regular points
    double tangent = 0.0;        // worst local tangent error over the largest tangent
};

// Every read-back vertex against the reference at its global parameters.
inline Agreement againstReference(const ControlNet& net, const SurfaceSamples& s) {
    const reference::NurbsNet ref = asReference(net);
    const SurfaceGrid& g = s.grid;
    Agreement worst;
    double largestTangent = 0.0, worstTangentError = 0.0;
    for (int a = 0; a < g.ringCount(); ++a) {
        const Line u = gridLine(net, true, a, g.rows, g.span());
        for (int b = 0; b < g.tubeCount(); ++b) {
            const Line v = gridLine(net, false, b, g.cols, g.span());
            // At an interior knot the global parameter names the span on its
            // right; the vertex belongs there too except at a closing end.
            const reference::NurbsPoint p = (u.local == 1.0 || v.local == 1.0)
                                                ? reference::evaluateNurbsSpan(ref, u.span, v.span, u.local, v.local)
                                                : reference::evaluateNurbs(ref, u.global, v.global);
            const std::size_t i = g.globalIndex(a, b);
            worst.position = worseError(worst.position,
                                        glm::length(glm::dvec3(glm::vec3(s.positions[i])) - p.position) / net.extent());
            // The pass's tangents are local: the global ones times the span's length.
            const glm::dvec3 tu = p.du * u.spanLength, tv = p.dv * v.spanLength;
            const glm::dvec3 gu(glm::vec3(s.tangentsU[i])), gv(glm::vec3(s.tangentsV[i]));
            largestTangent = std::max({largestTangent, glm::length(tu), glm::length(tv)});
            worstTangentError = worseError(worseError(worstTangentError, glm::length(gu - tu)), glm::length(gv - tv));
            const glm::dvec3 normal = glm::cross(tu, tv);
            if (glm::length(normal) < 1e-6 * glm::length(tu) * glm::length(tv)) continue;  // singular
            const double cosine = glm::dot(glm::normalize(normal), glm::normalize(glm::cross(gu, gv)));
            // (std::clamp keeps a NaN: a NaN normal is the worst error, not none.)
            worst.normalDegrees =
                worseError(worst.normalDegrees, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi);
        }
    }
    worst.tangent = worstTangentError / largestTangent;
    return worst;
}

inline void checkLayout(const ControlNet& net, int level, const SurfaceSamples& s) {
    const SurfaceGrid expected = netGrid(net, level);
    CHECK(s.grid.rows == net.patchRows());
    CHECK(s.grid.cols == net.patchCols());
    CHECK(s.grid.openRing == (net.uDirection().closure == Closure::clamped));
    CHECK(s.grid.openTube == (net.vDirection().closure == Closure::clamped));
    // One vertex per unique surface point: (patches (N - 1) + 1 if open) each way.
    const std::size_t ring = std::size_t(net.patchRows() * (level - 1) + (expected.openRing ? 1 : 0));
    const std::size_t tube = std::size_t(net.patchCols() * (level - 1) + (expected.openTube ? 1 : 0));
    CHECK(s.positions.size() == ring * tube);
}

inline std::vector<ControlNet> netsOfEveryKind() {
    std::vector<ControlNet> nets;
    for (const NetPreset& preset : netPresets()) nets.push_back(preset.build());
    unsigned seed = 3600;
    for (const NurbsKind kind : allNurbsKinds())
        for (int trial = 0; trial < 2; ++trial) nets.push_back(randomNurbsNet(kind, seed++));
    return nets;
}

}  // namespace donut::test
