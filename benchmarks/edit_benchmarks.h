#pragma once
// edit/one_point/patches:P/N:L: one control point moved and the surface
// brought up to date through EvaluatePass::evaluate (finding the moved
// point, uploading it, re-evaluating the patches that use it) + glFinish:
// what a drag step costs, timed like the evaluate/gpu_production rows.
// edit/selection/patches:4096/points:P/N:33: a held move of P points on a
// 64 x 64 net (the editor's gesture step, then the same evaluation).
#include <span>

namespace donut::bench {

void registerEditBenchmarks(std::span<const int> levels, std::span<const int> netSides);

}  // namespace donut::bench
