#pragma once
// adaptive/<row>/<net>/D:<tolerance>: adaptive tessellation against the
// uniform level at equal deviation (docs/adaptive.md), on the CPU:
//   adaptive               tessellateAdaptive at the chosen levels (evaluation, faces, normals)
//   uniform_same_path      the same code at the coarsest uniform level meeting D
//   uniform_cpu_engine     CpuEvaluator + buildSurfaceMesh at that level (today's CPU export)
//   choose_levels          chooseAdaptive: the bound, the mesh and the confirming samples
// Counters: triangles, level range, sampled deviation, the uniform N.
namespace donut::bench {

void registerAdaptiveBenchmarks();

}  // namespace donut::bench
