#pragma once
// evaluate/gpu_production_nonuniform/patches:P/N:L and
// evaluate/gpu_production_rational/patches:P/N:L: the production pass
// (EvaluatePass, so evaluate_nurbs.comp) on nets of the same points and patch
// count as the evaluate/gpu_production rows, one with non-uniform periodic
// knots, one with weights; each size first checked against the exact NURBS
// evaluation (engine/surface/nurbs_evaluator.h), timed like those rows, so
// bench-repeat's --pair gpu_production_rational:gpu_production gives the cost
// of the general kernel.
#include <span>

namespace donut::bench {

void registerNurbsBenchmarks(std::span<const int> levels, std::span<const int> netSides);

}  // namespace donut::bench
