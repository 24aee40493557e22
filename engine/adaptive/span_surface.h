#pragma once
// One patch of any net (knots, clamped ends, weights) for evaluating many
// positions: its 4 x 4 homogeneous points (w P, w) and the two span bases
// (spanBasis), so a point is two basis evaluations and a 4 x 4 contraction.
// The seed's kind keeps basis.h's fixed basis in its callers (the same bits
// as before).
#include "engine/surface/control_net.h"
#include "engine/surface/spline_direction.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>

namespace donut {

class SpanSurface {
public:
    SpanSurface(const ControlNet& net, PatchId patch);

    // N_k at local parameter t in [0, 1], k = 0 .. 3 for the span's points.
    std::array<double, 4> basisU(double u) const { return valueAt(u_, u); }
    std::array<double, 4> basisV(double v) const { return valueAt(v_, v); }
    const glm::dvec4& point(std::size_t i, std::size_t j) const { return h_[i][j]; }
    // A homogeneous sum of the points to its position (w = 1 when not rational: left undivided).
    glm::dvec3 project(const glm::dvec4& h) const { return rational_ ? glm::dvec3(h) / h.w : glm::dvec3(h); }
    glm::dvec3 position(double u, double v) const;

private:
    static std::array<double, 4> valueAt(const SpanBasis& basis, double t);

    SpanBasis u_, v_;
    std::array<std::array<glm::dvec4, 4>, 4> h_{};
    bool rational_ = false;
};

}  // namespace donut
