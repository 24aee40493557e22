#include "benchmarks/nurbs_benchmarks.h"

#include "benchmarks/bench_nets.h"
#include "benchmarks/bench_session.h"
#include "benchmarks/gpu_evaluators.h"
#include "engine/base/error.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/nurbs_grid.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace donut::bench {

namespace {

enum class NurbsRow { nonUniform, rational };

// Breakpoints 0, 0.5, 1.5, 3, 3.5, ...: steps of 0.5, 1 and 1.5 in turn, no repeated knot.
std::vector<double> unevenKnots(int points) {
    std::vector<double> t{0.0};
    for (int k = 0; k < points; ++k) t.push_back(t.back() + 0.5 * double(1 + k % 3));
    return t;
}

// The uniform row's net (its points), made non-uniform or rational; the same patches.
ControlNet nurbsBenchmarkNet(NurbsRow row, int side) {
    const ControlNet base = benchmarkNet(side, side);
    if (row == NurbsRow::nonUniform)
        return ControlNet(side, side, base.points(), {Closure::periodic, unevenKnots(side)},
                          {Closure::periodic, unevenKnots(side)});
    std::vector<float> weights;  // in [0.5, 1.5]: a spread of 3
    for (int i = 0; i < base.pointCount(); ++i) weights.push_back(1.0f + 0.5f * std::sin(0.7f * float(i)));
    return ControlNet(side, side, base.points(), {}, {}, std::move(weights));
}

// The largest distance of `samples` from the exact surface, over the net's
// extent, at every stride-th vertex.
double errorAgainstExactNurbs(const ControlNet& net, const SurfaceSamples& samples, std::size_t stride) {
    const SurfaceGrid& g = samples.grid;
    const NetBases bases(net);
    double worst = 0.0;
    for (std::size_t i = 0; i < g.vertexCount(); i += stride) {
        const int a = int(i / std::size_t(g.tubeCount())), b = int(i % std::size_t(g.tubeCount()));
        const int r = std::min(a / g.span(), g.rows - 1), c = std::min(b / g.span(), g.cols - 1);
        const NurbsSample s = evaluateNurbs(net, bases, {r, c}, double(a - r * g.span()) / g.span(),
                                            double(b - c * g.span()) / g.span());
        const double d = glm::length(glm::dvec3(glm::vec3(samples.positions[i])) - s.position);
        if (!(d <= worst)) worst = d;  // a NaN is the worst
    }
    return worst / net.extent();
}

// One pass for both rows, kept with the session's evaluators (released before its context).
SurfaceEvaluator& nurbsEvaluator() {
    auto& slot = session().evaluators["gpu_production (nurbs rows)"];
    if (!slot) slot = std::make_unique<ComputePassEvaluator>(EvaluatePassDesc{.shaderDir = session().shaderDir});
    return *slot;
}

void benchNurbs(benchmark::State& state, NurbsRow row, const std::string& key, int side, int level) {
    const ControlNet net = nurbsBenchmarkNet(row, side);
    const SurfaceGrid grid = netGrid(net, level);
    if (auto problem = checkTessellationLevel(level, grid.rows, grid.cols, session().limits); !problem.empty()) {
        state.SkipWithError(("skipped: " + problem).c_str());
        return;
    }
    SurfaceEvaluator& evaluator = nurbsEvaluator();
    try {
        evaluator.prepare(net, level);
        evaluator.run();  // the first dispatch discarded (JIT, first touch)
    } catch (const Error& e) {
        state.SkipWithError(fmt::format("skipped: {}", e.what()).c_str());
        return;
    }
    if (session().checked.insert(key).second) {
        const std::size_t stride = std::max<std::size_t>(1, grid.vertexCount() / 20'000);
        const double error = errorAgainstExactNurbs(net, evaluator.result(), stride);
        if (!(error < agreementTolerance)) {
            session().checked.erase(key);
            state.SkipWithError(fmt::format("wrong result: {:.2e} from the exact surface", error).c_str());
            return;
        }
    }
    timeIterations(state, [&] { evaluator.run(); });
    countSurface(state, grid);
    state.SetBytesProcessed(std::int64_t(evaluator.bytesWritten()) * std::int64_t(state.iterations()));
}

}  // namespace

void registerNurbsBenchmarks(std::span<const int> levels, std::span<const int> netSides) {
    for (int side : netSides)
        for (int level : levels)
            for (const auto& [row, name] : {std::pair{NurbsRow::nonUniform, "gpu_production_nonuniform"},
                                            std::pair{NurbsRow::rational, "gpu_production_rational"}}) {
                const std::string key = fmt::format("evaluate/{}/patches:{}/N:{}", name, side * side, level);
                benchmark::RegisterBenchmark(key.c_str(),
                                             [row = row, key, side, level](benchmark::State& state) {
                                                 benchNurbs(state, row, key, side, level);
                                             })
                    ->UseManualTime()
                    ->Unit(benchmark::kMillisecond);
            }
}

}  // namespace donut::bench
