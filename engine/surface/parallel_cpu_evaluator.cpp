#include "engine/surface/parallel_cpu_evaluator.h"

#include "engine/base/error.h"
#include "engine/surface/basis.h"
#include "engine/surface/nurbs_grid.h"
#include "engine/surface/spline_direction.h"

#include <fmt/format.h>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <thread>
#include <vector>

namespace donut {

namespace {

struct BasisTables {
    std::vector<std::array<float, 4>> value, derivative;  // at t = k / span, k < span
};

BasisTables basisTables(int span) {
    BasisTables tables;
    tables.value.resize(std::size_t(span));
    tables.derivative.resize(std::size_t(span));
    for (int k = 0; k < span; ++k) {
        const double t = double(k) / span;
        const auto b = cubicBSplineBasis(t), d = cubicBSplineDerivative(t);
        for (std::size_t m = 0; m < 4; ++m) {
            tables.value[std::size_t(k)][m] = float(b[m]);
            tables.derivative[std::size_t(k)][m] = float(d[m]);
        }
    }
    return tables;
}

// Ring rows [firstRing, endRing): contract the patch's 4 rows of control
// points with B(u), B'(u) once per (ring row, patch column), then sweep v.
void evaluateRings(const ControlNet& net, const SurfaceGrid& grid, const BasisTables& tables, int firstRing,
                   int endRing, SurfaceSamples& out) {
    const int span = grid.span();
    for (int ring = firstRing; ring < endRing; ++ring) {
        const int r = ring / span;
        const auto& bu = tables.value[std::size_t(ring % span)];
        const auto& du = tables.derivative[std::size_t(ring % span)];
        glm::vec4* positions = out.positions.data() + std::size_t(ring) * std::size_t(grid.tubeCount());
        glm::vec4* tangentsU = out.tangentsU.data() + std::size_t(ring) * std::size_t(grid.tubeCount());
        glm::vec4* tangentsV = out.tangentsV.data() + std::size_t(ring) * std::size_t(grid.tubeCount());
        for (int c = 0; c < grid.cols; ++c) {
            glm::vec3 row[4], rowDu[4];
            for (int j = 0; j < 4; ++j) {
                const glm::vec3 &p0 = net.at(r, c + j), &p1 = net.at(r + 1, c + j), &p2 = net.at(r + 2, c + j),
                                &p3 = net.at(r + 3, c + j);
                row[j] = bu[0] * p0 + bu[1] * p1 + bu[2] * p2 + bu[3] * p3;
                rowDu[j] = du[0] * p0 + du[1] * p1 + du[2] * p2 + du[3] * p3;
            }
            const std::size_t first = std::size_t(c) * std::size_t(span);
            for (int k = 0; k < span; ++k) {
                const auto& bv = tables.value[std::size_t(k)];
                const auto& dv = tables.derivative[std::size_t(k)];
                const glm::vec3 pos = bv[0] * row[0] + bv[1] * row[1] + bv[2] * row[2] + bv[3] * row[3];
                const glm::vec3 tu = bv[0] * rowDu[0] + bv[1] * rowDu[1] + bv[2] * rowDu[2] + bv[3] * rowDu[3];
                const glm::vec3 tv = dv[0] * row[0] + dv[1] * row[1] + dv[2] * row[2] + dv[3] * row[3];
                positions[first + std::size_t(k)] = glm::vec4(pos, 1.0f);
                tangentsU[first + std::size_t(k)] = glm::vec4(tu, 0.0f);
                tangentsV[first + std::size_t(k)] = glm::vec4(tv, 0.0f);
            }
        }
    }
}

// Any net but the seed's kind: in float, from the span bases (rounded to
// float, one table per patch row and column), homogeneous points (w P, w) and
// the quotient rule; the grid is netGrid()'s (open where clamped).
struct NurbsTables {
    // lines[p][k]: patch p's basis at local k / span, k = 0 .. span (span: an open end).
    std::vector<BasisTables> rows, cols;
    std::vector<glm::vec4> points;  // homogeneous, row-major
};

BasisTables spanTables(const SpanBasis& basis, int span) {
    BasisTables tables;
    for (int k = 0; k <= span; ++k) {
        const SpanWeights w = evaluateSpanBasis(basis, double(k) / span);
        std::array<float, 4> value{}, derivative{};
        for (std::size_t m = 0; m < 4; ++m) {
            value[m] = float(w.value[m]);
            derivative[m] = float(w.first[m]);
        }
        tables.value.push_back(value);
        tables.derivative.push_back(derivative);
    }
    return tables;
}

NurbsTables nurbsTables(const ControlNet& net, int span) {
    NurbsTables t;
    for (int r = 0; r < net.patchRows(); ++r)
        t.rows.push_back(spanTables(spanBasis(net.uDirection(), net.rows(), net.patchRowSpan(r)), span));
    for (int c = 0; c < net.patchCols(); ++c)
        t.cols.push_back(spanTables(spanBasis(net.vDirection(), net.cols(), net.patchColSpan(c)), span));
    for (int i = 0; i < net.pointCount(); ++i) t.points.push_back(net.homogeneousPoint(i));
    return t;
}

void evaluateNurbsRings(const ControlNet& net, const SurfaceGrid& grid, const NurbsTables& t, int firstRing,
                        int endRing, SurfaceSamples& out) {
    const int span = grid.span();
    for (int ring = firstRing; ring < endRing; ++ring) {
        const int r = std::min(ring / span, grid.rows - 1), k = ring - r * span;  // the owning patch row
        const auto& bu = t.rows[std::size_t(r)].value[std::size_t(k)];
        const auto& du = t.rows[std::size_t(r)].derivative[std::size_t(k)];
        const std::size_t rowStart = std::size_t(ring) * std::size_t(grid.tubeCount());
        for (int c = 0; c < grid.cols; ++c) {
            glm::vec4 row[4], rowDu[4];
            for (int j = 0; j < 4; ++j) {
                const auto p = [&](int i) -> const glm::vec4& {
                    return t.points[std::size_t(net.index(net.patchRowSpan(r) + i, net.patchColSpan(c) + j))];
                };
                row[j] = bu[0] * p(0) + bu[1] * p(1) + bu[2] * p(2) + bu[3] * p(3);
                rowDu[j] = du[0] * p(0) + du[1] * p(1) + du[2] * p(2) + du[3] * p(3);
            }
            const int columns = span + (grid.openTube && c == grid.cols - 1 ? 1 : 0);
            for (int m = 0; m < columns; ++m) {
                const auto& bv = t.cols[std::size_t(c)].value[std::size_t(m)];
                const auto& dv = t.cols[std::size_t(c)].derivative[std::size_t(m)];
                const glm::vec4 a = bv[0] * row[0] + bv[1] * row[1] + bv[2] * row[2] + bv[3] * row[3];
                const glm::vec4 au = bv[0] * rowDu[0] + bv[1] * rowDu[1] + bv[2] * rowDu[2] + bv[3] * rowDu[3];
                const glm::vec4 av = dv[0] * row[0] + dv[1] * row[1] + dv[2] * row[2] + dv[3] * row[3];
                const glm::vec3 position = glm::vec3(a) / a.w;
                const std::size_t i = rowStart + std::size_t(c) * std::size_t(span) + std::size_t(m);
                out.positions[i] = glm::vec4(position, 1.0f);
                out.tangentsU[i] = glm::vec4((glm::vec3(au) - au.w * position) / a.w, 0.0f);
                out.tangentsV[i] = glm::vec4((glm::vec3(av) - av.w * position) / a.w, 0.0f);
            }
        }
    }
}

}  // namespace

ParallelCpuEvaluator::ParallelCpuEvaluator(const ParallelCpuEvaluatorDesc& desc)
    : threads_(desc.threads > 0 ? desc.threads : std::max(1, int(std::thread::hardware_concurrency()))) {}

void ParallelCpuEvaluator::evaluate(const ControlNet& net, int level) {
    if (level < 2) throw Error(fmt::format("tessellation level {} is below the minimum 2", level));
    const SurfaceGrid grid = netGrid(net, level);  // the seed's: {rows, cols, level}, closed
    if (samples_.positions.size() != grid.vertexCount()) samples_.resize(grid);
    samples_.grid = grid;
    const bool general = !net.uniformPeriodic();
    const BasisTables tables = general ? BasisTables{} : basisTables(grid.span());
    const NurbsTables nurbs = general ? nurbsTables(net, grid.span()) : NurbsTables{};
    const auto evaluate = [&](int first, int end) {
        if (general) evaluateNurbsRings(net, grid, nurbs, first, end, samples_);
        else evaluateRings(net, grid, tables, first, end, samples_);
    };

    // Contiguous blocks of ring rows: each thread writes its own rows only.
    // Starting a thread costs about as much as evaluating tens of thousands
    // of vertices, so small grids use fewer threads.
    constexpr std::size_t verticesPerThread = 32768;
    const int rings = grid.ringCount();
    const int workers = int(std::min<std::size_t>({std::size_t(threads_), std::size_t(rings),
                                                   std::max<std::size_t>(1, grid.vertexCount() / verticesPerThread)}));
    std::vector<std::jthread> pool;
    pool.reserve(std::size_t(workers));
    for (int w = 1; w < workers; ++w)
        pool.emplace_back([&, w] { evaluate(rings * w / workers, rings * (w + 1) / workers); });
    evaluate(0, rings / workers);
}

}  // namespace donut
