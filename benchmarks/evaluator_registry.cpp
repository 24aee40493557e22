#include "benchmarks/cpu_evaluators.h"
#include "benchmarks/gpu_evaluators.h"
#ifdef DONUT_BENCH_WITH_OCCT
#include "benchmarks/occt_peer.h"
#endif
#include "benchmarks/osd_evaluators.h"
#include "benchmarks/storage_kernel_evaluator.h"

namespace donut::bench {

namespace {

std::unique_ptr<SurfaceEvaluator> storageKernel(const std::string& shaderDir, StorageKernel kernel) {
    return std::make_unique<StorageKernelEvaluator>(shaderDir, kernel);
}

std::vector<EvaluatorEntry> buildRegistry() {
    std::vector<EvaluatorEntry> entries = {
        {"gpu_production", "compute pass, evaluate.comp: (patch, u row) per invocation, rows contracted once, sweep "
                           "down v, control points in a uniform block",
         EvaluatorKind::gpu, unlimitedVertices,
         [](const std::string& dir) -> std::unique_ptr<SurfaceEvaluator> {
             return std::make_unique<ComputePassEvaluator>(EvaluatePassDesc{.shaderDir = dir});
         }},
        {"gpu_rows_ssbo", "compute pass, evaluate_rows_ssbo.comp: the previous kernel, (ring row, patch column) per "
                          "invocation, sweep down v, points through connectivity in storage buffers",
         EvaluatorKind::gpu, unlimitedVertices,
         [](const std::string& dir) { return storageKernel(dir, StorageKernel::ringRowPerPatchColumn); }},
        {"gpu_naive", "compute pass, evaluate_naive.comp: one invocation per vertex, 16-term tensor product, points "
                      "through connectivity (the baseline)",
         EvaluatorKind::gpu, unlimitedVertices,
         [](const std::string& dir) { return storageKernel(dir, StorageKernel::perVertex); }},
        {"gpu_seed_vertex", "the seed's technique: vertex shader over an instanced N x N grid, points in a uniform "
                            "block, transform feedback with rasterizer discard (seams written twice)",
         EvaluatorKind::gpu, unlimitedVertices,
         [](const std::string& dir) -> std::unique_ptr<SurfaceEvaluator> {
             return std::make_unique<SeedVertexShaderEvaluator>(dir);
         }},
        {"cpu_parallel", "engine ParallelCpuEvaluator: basis tables, rows contracted once, sweep, all hardware threads",
         EvaluatorKind::cpu, unlimitedVertices, [](const std::string&) { return createParallelCpuEvaluator(); }},
        {"cpu_engine", "engine CpuEvaluator: basis tables, rows contracted once, sweep, one thread", EvaluatorKind::cpu,
         unlimitedVertices, [](const std::string&) { return createEngineCpuEvaluator(); }},
        {"cpu_naive", "naive CPU loop: per vertex basis + 16-term tensor product, one thread (the CPU baseline)",
         EvaluatorKind::cpu, unlimitedVertices, [](const std::string&) { return createNaiveCpuEvaluator(); }},
    };
    if (createReferenceEvaluator())
        entries.push_back({"cpu_reference", "reference/: double precision, Cox-de Boor weights, one thread",
                           EvaluatorKind::cpu, std::size_t(300'000),
                           [](const std::string&) { return createReferenceEvaluator(); }});
    addOpenSubdivEvaluators(entries);
#ifdef DONUT_BENCH_WITH_OCCT
    addOcctEvaluators(entries);
#endif
    return entries;
}

}  // namespace

const std::vector<EvaluatorEntry>& evaluatorRegistry() {
    static const std::vector<EvaluatorEntry> registry = buildRegistry();
    return registry;
}

}  // namespace donut::bench
