#include "engine/surface/cpu_evaluator.h"

#include "engine/base/error.h"
#include "engine/surface/basis.h"
#include "engine/surface/nurbs_grid.h"

#include <fmt/format.h>

namespace donut {

namespace {

glm::dvec3 tensor(const ControlNet& net, PatchId patch, const std::array<double, 4>& bu,
                  const std::array<double, 4>& bv) {
    glm::dvec3 sum(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) sum += bu[i] * bv[j] * glm::dvec3(net.at(patch.row + i, patch.col + j));
    return sum;
}

}  // namespace

SurfacePoint evaluateSurface(const ControlNet& net, PatchId patch, double u, double v) {
    const auto bu = cubicBSplineBasis(u), bv = cubicBSplineBasis(v);
    const auto du = cubicBSplineDerivative(u), dv = cubicBSplineDerivative(v);
    return {tensor(net, patch, bu, bv), tensor(net, patch, du, bv), tensor(net, patch, bu, dv)};
}

SurfaceSecondDerivatives evaluateSecondDerivatives(const ControlNet& net, PatchId patch, double u, double v) {
    const auto bu = cubicBSplineBasis(u), bv = cubicBSplineBasis(v);
    const auto du = cubicBSplineDerivative(u), dv = cubicBSplineDerivative(v);
    const auto ddu = cubicBSplineSecondDerivative(u), ddv = cubicBSplineSecondDerivative(v);
    return {tensor(net, patch, ddu, bv), tensor(net, patch, du, dv), tensor(net, patch, bu, ddv)};
}

SurfacePoint evaluateGridVertex(const ControlNet& net, const SurfaceGrid& grid, int ring, int tube) {
    const int span = grid.span();
    const PatchId patch{ring / span, tube / span};
    return evaluateSurface(net, patch, double(ring % span) / span, double(tube % span) / span);
}

void CpuEvaluator::evaluate(const ControlNet& net, int level) {
    if (level < 2) throw Error(fmt::format("tessellation level {} is below the minimum 2", level));
    // Every other kind: the exact NURBS evaluation into the same layout.
    if (!net.uniformPeriodic()) {
        samples_ = evaluateNetGrid(net, level);
        return;
    }
    const SurfaceGrid grid{net.rows(), net.cols(), level};
    samples_.resize(grid);
    const int span = grid.span();

    // Basis tables for the span's parameters, shared by every patch.
    std::vector<std::array<float, 4>> basis(static_cast<std::size_t>(span)), deriv(static_cast<std::size_t>(span));
    for (int k = 0; k < span; ++k) {
        const double t = double(k) / span;
        const auto b = cubicBSplineBasis(t), d = cubicBSplineDerivative(t);
        for (int m = 0; m < 4; ++m) {
            basis[std::size_t(k)][std::size_t(m)] = float(b[std::size_t(m)]);
            deriv[std::size_t(k)][std::size_t(m)] = float(d[std::size_t(m)]);
        }
    }

    // For each ring row: contract the 4 rows of control points with B(u) and
    // B'(u) once, then sweep down the tube reusing the contraction.
    for (int ring = 0; ring < grid.ringCount(); ++ring) {
        const int r = ring / span;
        const auto& bu = basis[std::size_t(ring % span)];
        const auto& du = deriv[std::size_t(ring % span)];
        for (int c = 0; c < grid.cols; ++c) {
            glm::vec3 row[4], rowDu[4];
            for (int j = 0; j < 4; ++j) {
                row[j] = rowDu[j] = glm::vec3(0.0f);
                for (int i = 0; i < 4; ++i) {
                    const glm::vec3& p = net.at(r + i, c + j);
                    row[j] += bu[std::size_t(i)] * p;
                    rowDu[j] += du[std::size_t(i)] * p;
                }
            }
            for (int k = 0; k < span; ++k) {
                const auto& bv = basis[std::size_t(k)];
                const auto& dv = deriv[std::size_t(k)];
                glm::vec3 pos(0.0f), tu(0.0f), tv(0.0f);
                for (int j = 0; j < 4; ++j) {
                    pos += bv[std::size_t(j)] * row[j];
                    tu += bv[std::size_t(j)] * rowDu[j];
                    tv += dv[std::size_t(j)] * row[j];
                }
                const std::size_t index = grid.globalIndex(ring, c * span + k);
                samples_.positions[index] = glm::vec4(pos, 1.0f);
                samples_.tangentsU[index] = glm::vec4(tu, 0.0f);
                samples_.tangentsV[index] = glm::vec4(tv, 0.0f);
            }
        }
    }
}

}  // namespace donut
