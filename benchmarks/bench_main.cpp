// donut-bench: times every surface evaluator over N = 17 .. 513 and nets of
// 16 .. 4096 patches, headless through EGL, with Google Benchmark (so
// --benchmark_format=json, --benchmark_filter and repetitions work).
// Timing is wall clock around one complete evaluation (GL: dispatch +
// glFinish); the first run of every size is discarded (shader JIT, first
// touch). GL_TIME_ELAPSED is not used: on llvmpipe it does not count compute
// or vertex work (it reads about 0 ms).
#include "benchmarks/adaptive_benchmarks.h"
#include "benchmarks/agreement.h"
#include "benchmarks/bench_nets.h"
#include "benchmarks/bench_session.h"
#include "benchmarks/edit_benchmarks.h"
#include "benchmarks/editor_frame.h"
#include "benchmarks/nurbs_benchmarks.h"
#ifdef DONUT_BENCH_WITH_OCCT
#include "benchmarks/occt_benchmarks.h"
#endif
#include "benchmarks/osd_evaluators.h"
#include "benchmarks/tuning_sweep.h"
#include "engine/base/error.h"
#include "engine/base/log.h"
#include "passes/device_tuning.h"
#include "passes/gpu_limits.h"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <thread>

using namespace donut;
using namespace donut::bench;

namespace {

constexpr int levels[] = {17, 33, 65, 129, 257, 513};
constexpr int netSides[] = {4, 16, 64};  // 16, 256, 4096 patches

std::string sizeProblem(const EvaluatorEntry* entry, const SurfaceGrid& grid) {
    if (entry && !entry->unavailable.empty()) return "skipped: " + entry->unavailable;
    if (auto problem = checkTessellationLevel(grid.level, grid.rows, grid.cols, session().limits); !problem.empty())
        return "skipped: " + problem;
    if (entry && grid.vertexCount() > entry->maxVertices)
        return fmt::format("skipped: {} runs only up to {} vertices (this size has {})", entry->name,
                           entry->maxVertices, grid.vertexCount());
    return {};
}

void reportRates(benchmark::State& state, const SurfaceGrid& grid, std::size_t bytes, double timedSeconds, double roof) {
    countSurface(state, grid);
    state.SetBytesProcessed(std::int64_t(bytes) * std::int64_t(state.iterations()));
    if (timedSeconds > 0 && roof > 0)
        state.counters["pct_of_store_roof"] = 100.0 * double(bytes) * double(state.iterations()) / timedSeconds / roof;
}

void benchEvaluate(benchmark::State& state, const EvaluatorEntry* entry, int side, int level) {
    const SurfaceGrid grid{side, side, level};
    if (auto problem = sizeProblem(entry, grid); !problem.empty()) {
        state.SkipWithError(problem.c_str());
        return;
    }
    const ControlNet net = benchmarkNet(side, side);
    SurfaceEvaluator& evaluator = session().evaluator(*entry);
    try {
        evaluator.prepare(net, level);  // includes the discarded first run
    } catch (const Error& e) {
        state.SkipWithError(fmt::format("skipped: {}", e.what()).c_str());
        return;
    }
    const double roof = session().roof(entry->kind, grid).bytesPerSecond;
    const auto timed = timeCheckedEvaluator(state, evaluator, fmt::format("{}/{}/{}", entry->name, side, level), net, grid);
    if (timed) reportRates(state, grid, evaluator.bytesWritten(), *timed, roof);
}

void benchRoof(benchmark::State& state, EvaluatorKind kind, int side, int level) {
    const SurfaceGrid grid{side, side, level};
    if (auto problem = sizeProblem(nullptr, grid); !problem.empty()) {
        state.SkipWithError(problem.c_str());
        return;
    }
    const BenchSession::Roof roof = session().roof(kind, grid);
    if (kind == EvaluatorKind::gpu) session().glRoof->prepare(grid);
    else session().cpuRoof.prepare(grid.vertexCount());
    const double timed = timeIterations(state, [&] {
        if (kind == EvaluatorKind::gpu) session().glRoof->runPattern(roof.pattern);
        else session().cpuRoof.run();
    });
    if (kind == EvaluatorKind::cpu) session().cpuRoof.prepare(0);
    reportRates(state, grid, grid.vertexCount() * bytesPerSurfaceVertex, timed, roof.bytesPerSecond);
    if (kind == EvaluatorKind::gpu) state.SetLabel(GlStoreRoof::patternName(roof.pattern));
}

// Evaluation + bump-mapped draw at 1280 x 720, and the evaluation's share
// of it (the evaluation alone timed in the same benchmark).
void benchFrame(benchmark::State& state, int side, int level) {
    const SurfaceGrid grid{side, side, level};
    if (auto problem = sizeProblem(nullptr, grid); !problem.empty()) {
        state.SkipWithError(problem.c_str());
        return;
    }
    if (!session().fullFrame) session().fullFrame = std::make_unique<FullFrame>(session().shaderDir);
    FullFrame& frame = *session().fullFrame;
    frame.prepare(benchmarkNet(side, side), level);
    const double evaluation = medianSeconds(roofRepetitions, [&] { frame.evaluateOnly(); });
    const double timed = timeIterations(state, [&] { frame.frame(); });
    state.counters["frames_per_second"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
    countSurface(state, grid);
    if (timed > 0) state.counters["evaluation_share_pct"] = 100.0 * evaluation * double(state.iterations()) / timed;
}

void registerBenchmarks() {
    for (int side : netSides)
        for (int level : levels) {
            const std::string size = fmt::format("patches:{}/N:{}", side * side, level);
            for (EvaluatorKind kind : {EvaluatorKind::gpu, EvaluatorKind::cpu})
                benchmark::RegisterBenchmark(
                    fmt::format("store_roof/{}/{}", kind == EvaluatorKind::gpu ? "gl" : "cpu", size).c_str(),
                    [=](benchmark::State& state) { benchRoof(state, kind, side, level); })
                    ->UseManualTime()
                    ->Unit(benchmark::kMillisecond);
            for (const EvaluatorEntry& entry : evaluatorRegistry())
                benchmark::RegisterBenchmark(fmt::format("evaluate/{}/{}", entry.name, size).c_str(),
                                             [&entry, side, level](benchmark::State& state) {
                                                 benchEvaluate(state, &entry, side, level);
                                             })
                    ->UseManualTime()
                    ->Unit(benchmark::kMillisecond);
        }
    registerNurbsBenchmarks(levels, netSides);
    // The donut only, N <= 257: llvmpipe rasterises a 513 frame in tens of seconds.
    for (int level : levels)
        if (level <= 257)
            benchmark::RegisterBenchmark(
                fmt::format("frame/production+surface_{}x{}/patches:16/N:{}", frameWidth, frameHeight, level).c_str(),
                [=](benchmark::State& state) { benchFrame(state, 4, level); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
    registerEditBenchmarks(levels, netSides);
    registerEditorFrameBenchmarks();
    registerAdaptiveBenchmarks();
#ifdef DONUT_BENCH_WITH_OCCT
    registerOcctBenchmarks();
#endif
}

// Our defaults go first so that the same flags given by the user win.
std::vector<char*> withDefaultFlags(int argc, char** argv) {
    // Every repetition goes to --benchmark_out (scripts/bench-report takes spreads from them), aggregates to the console.
    static const char* defaults[] = {"--benchmark_repetitions=11", "--benchmark_display_aggregates_only=true",
                                     "--benchmark_min_time=0.05"};
    std::vector<char*> args{argv[0]};
    for (const char* flag : defaults) args.push_back(const_cast<char*>(flag));
    for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
    return args;
}

void addContext(const GlInfo& info, const AgreementReport& agreement) {
    const char* lpThreads = std::getenv("LP_NUM_THREADS");
    benchmark::AddCustomContext("renderer", info.renderer);
    benchmark::AddCustomContext("gl_version", info.version);
    benchmark::AddCustomContext("gl_platform", info.platform);
    benchmark::AddCustomContext("LP_NUM_THREADS",
                                lpThreads ? lpThreads : fmt::format("unset (llvmpipe then uses one thread per CPU: {})",
                                                                    std::thread::hardware_concurrency()));
    benchmark::AddCustomContext("cpu_threads", std::to_string(session().cpuRoof.threads()));
    const char* ompWait = std::getenv("OMP_WAIT_POLICY");  // osd_omp: libgomp spins a while after each region unless passive
    benchmark::AddCustomContext("OMP_WAIT_POLICY", ompWait ? ompWait : "unset (libgomp's default: spin, then sleep)");
    benchmark::AddCustomContext(
        "timing", "wall clock (steady_clock) around one whole evaluation: GL dispatch or draw + glFinish; first run "
                  "per size discarded (JIT); median and spread over repetitions. GL_TIME_ELAPSED is not used: on "
                  "llvmpipe it does not count compute or vertex work (reads ~0 ms)");
    benchmark::AddCustomContext(
        "store_roof", "pct_of_store_roof = bytes written per second / the roof of the same kind measured in this run "
                      "for the same grid: gl = streaming-write compute kernel (faster of one vertex per invocation "
                      "and evaluate.comp's store pattern), cpu = std::fill of the three arrays on cpu_threads threads");
    benchmark::AddCustomContext("vertices", "vertices = unique surface vertices per evaluation (rows*cols*(N-1)^2), "
                                            "samples = rows*cols*N^2 (what per-patch evaluators compute: the seed "
                                            "technique and OpenSubdiv evaluate seams twice); bytes count what is "
                                            "written");
    benchmark::AddCustomContext("opensubdiv", openSubdivSummary());
    const EvaluateTuning tuning = evaluateTuning();
    benchmark::AddCustomContext("evaluate_tuning", fmt::format("{}: workgroups of {} invocations, about {} per dispatch: "
                                                               "{}", tuning.device, tuning.rowGroupSize,
                                                               tuning.targetWorkgroups, tuning.reason));
    const AdaptiveTuning adaptive = adaptiveTuning();
    benchmark::AddCustomContext("adaptive_tuning",
                                fmt::format("{}: workgroups of {}, patches share them while a dispatch keeps {}; the scan "
                                            "{} invocations: {}", adaptive.device, adaptive.groupSize,
                                            adaptive.targetWorkgroups, adaptive.scanGroupSize, adaptive.reason));
    benchmark::AddCustomContext("memory_budget_mib", std::to_string(session().limits.memoryBudgetBytes >> 20));
    benchmark::AddCustomContext("agreement", agreement.summary);
    benchmark::AddCustomContext("full_frame", fmt::format("frame/*: production evaluation + clear + bump-mapped Phong "
                                                          "draw (passes/surface_pass.h) at {} x {}, glFinish; "
                                                          "evaluation_share_pct = evaluation alone / frame",
                                                          frameWidth, frameHeight));
}

// --gl-info: the context donut-bench would time on, in one line (scripts/bench-gpu checks it).
int printGlInfo() {
    try {
        const GlInfo info = createHeadlessContext(ContextDesc{}, Logger{})->info();
        std::cout << fmt::format("renderer: {}; vendor: {}; OpenGL {}; platform: {}\n", info.renderer, info.vendor,
                                 info.version, info.platform);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "donut-bench: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 2 && std::string(argv[1]) == "--gl-info") return printGlInfo();
    auto args = withDefaultFlags(argc, argv);
    int count = int(args.size());
    benchmark::Initialize(&count, args.data());
    if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
    try {
        const Logger log;
        session().context = createHeadlessContext(ContextDesc{}, log);
        session().limits = queryGpuLimits();
        session().glRoof = std::make_unique<GlStoreRoof>(session().shaderDir);
        const AgreementReport agreement = checkAgreement(session().shaderDir);
        if (!agreement.ok) {
            std::cerr << "donut-bench: the evaluators disagree, nothing timed:\n" << agreement.failures;
            return 1;
        }
        addContext(session().context->info(), agreement);
        registerBenchmarks();
        registerTuningSweep();
        benchmark::RunSpecifiedBenchmarks();
        benchmark::Shutdown();
    } catch (const std::exception& e) {
        std::cerr << "donut-bench: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
