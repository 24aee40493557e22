#pragma once
// The engine's nets as the independent reference's (reference/nurbs_reference.h).
#include "engine/surface/control_net.h"
#include "engine/surface/nurbs_grid.h"
#include "reference/nurbs_checks.h"
#include "reference/nurbs_reference.h"

namespace donut::test {

// The engine's exact CPU samples of any net (evaluateNetGrid), as the checks take a source.
inline const reference::SampleSource exactGridSource = [](const ControlNet& net, int level) {
    return evaluateNetGrid(net, level);
};

// The engine's net as the reference reads it (plain data: the reference's own conversion).
inline reference::NurbsNet asReference(const ControlNet& net) { return reference::toNurbsNet(net); }

// `net` with its last row (u) of points and weights made the first's: a clamped direction closed by welding.
inline ControlNet weldRows(const ControlNet& net) {
    std::vector<glm::vec3> points = net.points();
    std::vector<float> weights = net.weights();
    const int last = net.rows() - 1;
    for (int c = 0; c < net.cols(); ++c) {
        points[std::size_t(net.index(last, c))] = points[std::size_t(net.index(0, c))];
        if (!weights.empty()) weights[std::size_t(net.index(last, c))] = weights[std::size_t(net.index(0, c))];
    }
    return ControlNet(net.rows(), net.cols(), points, net.uDirection(), net.vDirection(), weights);
}

// The length of span `span` of a direction (its breakpoints' difference):
// the factor between the engine's local derivatives and the reference's global ones.
inline double spanLength(const SplineDirection& d, int points, int span) {
    const auto t = breakpoints(d, points);
    return t[std::size_t(span + 1)] - t[std::size_t(span)];
}

}  // namespace donut::test
