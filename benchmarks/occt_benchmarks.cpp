// OpenCASCADE beside donut (issue 38), only where DONUT_HAVE_OCCT:
//   preset/<evaluator>/net:<preset>/N:L  occt_d1, occt_d1_parallel, cpu_engine, cpu_parallel_1t (one
//                                        thread), cpu_parallel, gpu_production on every net preset
//                                        (uniform, rational, open, non-uniform, creased); each result
//                                        first checked against the exact NURBS (positions, tangents)
//   mesh/<mesher>/net:<case>/D:<d>       occt_brepmesh (BRepMesh_IncrementalMesh, parallel) and
//                                        donut_adaptive (chooseAdaptive, `donut export --deflection`)
//                                        at the same D, each mesh's deviation by `donut check
//                                        --deflection`'s sampler
// A donut row run after its OCCT peer in the same process reports the ratio (x_occt_d1*: its rate
// over OCCT's; of_occt_triangles, of_occt_time); scripts/bench-repeat takes them over runs.
#include "benchmarks/occt_benchmarks.h"

#include "benchmarks/bench_nets.h"
#include "benchmarks/bench_session.h"
#include "benchmarks/cpu_evaluators.h"
#include "benchmarks/occt_peer.h"
#include "engine/base/error.h"
#include "engine/base/worst_error.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/nurbs_grid.h"
#include "testing/sample_nets.h"

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <map>
#include <string>

namespace donut::bench {

namespace {

constexpr int presetLevels[] = {17, 65, 257};

// The peer each donut evaluator's ratio is taken against (one thread against one, all against all).
const std::map<std::string, std::string>& occtPeers() {
    static const std::map<std::string, std::string> peers = {{"cpu_engine", "occt_d1"},
                                                             {"cpu_parallel_1t", "occt_d1"},
                                                             {"cpu_parallel", "occt_d1_parallel"},
                                                             {"gpu_production", "occt_d1_parallel"}};
    return peers;
}

// Seconds per evaluation of the last repetition of each preset row, for the ratios.
std::map<std::string, double>& secondsPerRun() {
    static std::map<std::string, double> seconds;
    return seconds;
}

// cpu_parallel_1t: ParallelCpuEvaluator on one thread (donut's fast float path, thread for thread against
// occt_d1; cpu_engine takes the exact double path on these nets); the others are the registry's.
SurfaceEvaluator& presetEvaluator(const std::string& name) {
    if (name == "cpu_parallel_1t") {
        auto& slot = session().evaluators[name];
        if (!slot) slot = createParallelCpuEvaluator(1);
        return *slot;
    }
    for (const EvaluatorEntry& entry : evaluatorRegistry())
        if (entry.name == name) return session().evaluator(entry);
    throw Error(fmt::format("donut-bench has no evaluator {}", name));
}

// Positions and tangents of every stride-th vertex against evaluateNurbs, over the net's extent (NaN: the worst).
double errorAgainstExactNet(const ControlNet& net, const SurfaceSamples& samples, std::size_t stride) {
    const SurfaceGrid& g = samples.grid;
    if (samples.positions.size() != g.vertexCount() || g.vertexCount() != netGrid(net, g.level).vertexCount())
        return std::numeric_limits<double>::infinity();
    const NetBases bases(net);
    WorstError worst;
    for (std::size_t i = 0; i < g.vertexCount(); i += stride) {
        const int a = int(i / std::size_t(g.tubeCount())), b = int(i % std::size_t(g.tubeCount()));
        const int r = std::min(a / g.span(), g.rows - 1), c = std::min(b / g.span(), g.cols - 1);
        const NurbsSample s = evaluateNurbs(net, bases, {r, c}, double(a - r * g.span()) / g.span(),
                                            double(b - c * g.span()) / g.span());
        worst.add(glm::length(glm::dvec3(glm::vec3(samples.positions[i])) - s.position));
        worst.add(glm::length(glm::dvec3(glm::vec3(samples.tangentsU[i])) - s.du));
        worst.add(glm::length(glm::dvec3(glm::vec3(samples.tangentsV[i])) - s.dv));
    }
    return worst.value() / net.extent();
}

void benchPreset(benchmark::State& state, const std::string& evaluatorName, const NetPreset& preset, int level) {
    const ControlNet net = preset.build();
    const SurfaceGrid grid = netGrid(net, level);
    SurfaceEvaluator& evaluator = presetEvaluator(evaluatorName);
    try {
        evaluator.prepare(net, level);  // includes the discarded first run
    } catch (const Error& e) {
        return state.SkipWithError(fmt::format("skipped: {}", e.what()).c_str());
    }
    const std::string key = fmt::format("preset/{}/{}/{}", evaluatorName, preset.name, level);
    if (session().checked.insert(key).second) {
        const double error = errorAgainstExactNet(net, evaluator.result(), std::max<std::size_t>(1, grid.vertexCount() / 20'000));
        if (!(error < agreementTolerance)) {
            session().checked.erase(key);
            return state.SkipWithError(fmt::format("wrong result: {:.2e} from the exact surface", error).c_str());
        }
    }
    const double timed = timeIterations(state, [&] { evaluator.run(); });
    countSurface(state, grid);
    // The grid's bytes (the CPU evaluators' bytesWritten counts the seed's layout: points, not patches).
    state.SetBytesProcessed(std::int64_t(grid.vertexCount() * bytesPerSurfaceVertex) * std::int64_t(state.iterations()));
    if (!(timed > 0)) return;
    const double seconds = timed / double(state.iterations());
    secondsPerRun()[fmt::format("{}/{}/{}", evaluatorName, preset.name, level)] = seconds;
    if (auto peer = occtPeers().find(evaluatorName); peer != occtPeers().end()) {
        const auto occt = secondsPerRun().find(fmt::format("{}/{}/{}", peer->second, preset.name, level));
        if (occt != secondsPerRun().end()) {
            state.counters["x_" + peer->second] = occt->second / seconds;
        }
    }
}

// The mesh rows' nets: the default donut, the exact torus and the 24 x 24 net with one bump (adaptiveCases's).
struct MeshCase {
    std::string name;
    ControlNet net;
    double deflection;
};
const std::vector<MeshCase>& meshCases() {
    static const std::vector<MeshCase> cases = {{"donut", ControlNet::defaultDonut(), 1e-3},
                                                {"torus", *presetNet("torus"), 1e-3},
                                                {"bumped_24x24", bumpedTorus(24, 24), 2e-3}};
    return cases;
}
constexpr double coarseDeflection = 0.05;  // a cheap size of every mesh row (the quick pass's)

// What a mesh row measured once in this process: its triangles, its deviation, its seconds (last repetition).
struct MeshFigures {
    std::size_t triangles = 0, trianglesOver = 0, trianglesOverClosest = 0;
    double worstClosest = 0.0;
    Deviation deviation;
    double seconds = 0.0;
};
std::map<std::string, MeshFigures>& meshFigures() {
    static std::map<std::string, MeshFigures> figures;
    return figures;
}

void countMesh(benchmark::State& state, const MeshFigures& f, double deflection) {
    state.counters["triangles"] = double(f.triangles);
    state.counters["deviation"] = f.deviation.worst;
    state.counters["D"] = deflection;
    state.counters["within_D"] = f.deviation.worst <= deflection ? 1.0 : 0.0;
    state.counters["samples"] = double(f.deviation.samples);
    state.SetLabel(fmt::format("worst {:.3g} at patch ({}, {}) u {:.3f} v {:.3f}", f.deviation.worst,
                               f.deviation.patch.row, f.deviation.patch.col, f.deviation.u, f.deviation.v));
}

void benchOcctMesh(benchmark::State& state, const MeshCase& c, double deflection) {
    ParameterMesh mesh;
    try {
        mesh = occtBRepMesh(c.net, deflection);  // the first, untimed: the deviation's
    } catch (const Error& e) {
        return state.SkipWithError(fmt::format("skipped: {}", e.what()).c_str());
    }
    const std::string key = fmt::format("occt_brepmesh/{}/{}", c.name, deflection);
    auto [it, first] = meshFigures().try_emplace(key);
    MeshFigures& f = it->second;
    if (first) {
        const MeshDeviation measured = meshDeviation(c.net, mesh, deflection);
        f = {mesh.triangles.size(), measured.trianglesOver, measured.trianglesOverClosest, measured.worstClosest,
             measured.deviation, 0.0};
    }
    const double timed = timeIterations(state, [&] { benchmark::DoNotOptimize(occtBRepMesh(c.net, deflection).triangles.data()); });
    if (timed > 0) f.seconds = timed / double(state.iterations());
    countMesh(state, f, deflection);
    // Where OCCT's mesh leaves D (the label's worst), and how many of those triangles do so from the closest point too.
    state.counters["triangles_over_D"] = double(f.trianglesOver);
    state.counters["closest_over_D"] = double(f.trianglesOverClosest);
    state.counters["closest_deviation"] = f.worstClosest;
}

void benchDonutMesh(benchmark::State& state, const MeshCase& c, double deflection) {
    const std::string key = fmt::format("donut_adaptive/{}/{}", c.name, deflection);
    auto [it, first] = meshFigures().try_emplace(key);
    MeshFigures& f = it->second;
    try {
        if (first) {
            const AdaptiveChoice choice = chooseAdaptive(c.net, deflection);
            f = {choice.tessellation.triangleCount(), 0, 0, 0.0, adaptiveDeviation(c.net, choice.tessellation), 0.0};
        }
    } catch (const Error& e) {
        meshFigures().erase(key);
        return state.SkipWithError(fmt::format("skipped: {}", e.what()).c_str());
    }
    const double timed = timeIterations(state, [&] {
        benchmark::DoNotOptimize(chooseAdaptive(c.net, deflection).tessellation.mesh.positions.data());
    });
    if (timed > 0) f.seconds = timed / double(state.iterations());
    countMesh(state, f, deflection);
    const auto occt = meshFigures().find(fmt::format("occt_brepmesh/{}/{}", c.name, deflection));
    if (occt != meshFigures().end() && occt->second.triangles > 0) {
        state.counters["of_occt_triangles"] = double(f.triangles) / double(occt->second.triangles);
        if (occt->second.seconds > 0 && f.seconds > 0) state.counters["of_occt_time"] = f.seconds / occt->second.seconds;
    }
}

}  // namespace

void registerOcctBenchmarks() {
    for (const NetPreset& preset : netPresets())
        for (int level : presetLevels)
            for (const char* name : {"occt_d1", "occt_d1_parallel", "cpu_engine", "cpu_parallel_1t", "cpu_parallel",
                                     "gpu_production"})
                benchmark::RegisterBenchmark(fmt::format("preset/{}/net:{}/N:{}", name, preset.name, level).c_str(),
                                             [name = std::string(name), &preset, level](benchmark::State& state) {
                                                 benchPreset(state, name, preset, level);
                                             })
                    ->UseManualTime()
                    ->Unit(benchmark::kMillisecond);
    for (const MeshCase& c : meshCases())
        for (double deflection : {coarseDeflection, c.deflection}) {
            const std::string size = fmt::format("net:{}/D:{}", c.name, deflection);
            benchmark::RegisterBenchmark(("mesh/occt_brepmesh/" + size).c_str(),
                                         [&c, deflection](benchmark::State& state) { benchOcctMesh(state, c, deflection); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
            benchmark::RegisterBenchmark(("mesh/donut_adaptive/" + size).c_str(),
                                         [&c, deflection](benchmark::State& state) { benchDonutMesh(state, c, deflection); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
    benchmark::AddCustomContext(
        "opencascade",
        fmt::format("{}: preset/*: occt_d1 = Geom_BSplineSurface::D1 per vertex (one thread; _parallel: every hardware "
                    "thread), beside donut's evaluators on the net presets, x_occt_d1* = donut's rate over OCCT's in "
                    "this run; mesh/*: BRepMesh_IncrementalMesh (linear deflection D, angular 0.5 rad, parallel) "
                    "against donut's adaptive mesh (chooseAdaptive) at the same D: triangles, deviation by donut "
                    "check --deflection's sampler (barycentric (i, j, k) / 13 of every triangle against the "
                    "reference), within_D, of_occt_triangles and of_occt_time",
                    occtVersion()));
}

}  // namespace donut::bench
