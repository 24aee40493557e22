#pragma once
// The CPU evaluators: the engine's (single-threaded, basis tables + sweep),
// the engine's multi-threaded one, a naive per-vertex loop (the CPU
// baseline) and, when built, the double-precision reference.
#include "benchmarks/surface_evaluator.h"

namespace donut::bench {

// The textbook loop: for every vertex, the basis at (u, v) and the 16-term
// tensor product with periodic point lookups; single-threaded, float.
void evaluateNaiveCpu(const ControlNet& net, int level, SurfaceSamples& out);

std::unique_ptr<SurfaceEvaluator> createEngineCpuEvaluator();
std::unique_ptr<SurfaceEvaluator> createParallelCpuEvaluator(int threads = 0);  // 0: every hardware thread
std::unique_ptr<SurfaceEvaluator> createNaiveCpuEvaluator();
// Null when the reference (reference/, needs VTK) is not part of this build.
std::unique_ptr<SurfaceEvaluator> createReferenceEvaluator();

}  // namespace donut::bench
