#pragma once
// The level the draw uses, apart from the evaluated level N: a sub-grid of
// the evaluated grid whose triangles stop getting smaller once they would be
// finer than the device's target edge on screen. Drawn vertex k of a patch
// edge (0 .. drawn - 1) is evaluated vertex drawnToEvaluated(k): the nearest
// to k (N - 1) / (drawn - 1), exact every stride-th vertex when drawn - 1
// divides N - 1. Both patch corners are always kept and every patch uses the
// same selection, so neighbours share their seam vertices: watertight.
// Export, check and benchmarks keep N; only the draw coarsens.
#include "engine/surface/control_net.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <string>

namespace donut {

struct DrawLevel {
    int evaluated = 0;         // N
    int drawn = 0;             // vertices per drawn patch edge, 2 .. N
    float patchPixels = 0.0f;  // the longest patch edge on screen, pixels (infinite: behind the eye)
    bool budgeted = false;     // drawn coarser than the pixels ask, to stay within a triangle budget
    bool coarsened() const { return drawn < evaluated; }
    // Evaluated vertex index (0 .. N - 1) of drawn vertex k (0 .. drawn - 1);
    // shaders/surface.vert computes the same in integers.
    int drawnToEvaluated(int k) const { return (k * (evaluated - 1) + (drawn - 1) / 2) / (drawn - 1); }
};

// The longest patch edge on a width x height viewport, in pixels: the
// chord between neighbouring patch corners (the surface at u, v in {0, 1}:
// (P0 + 4 P1 + P2) / 6 each way), times chordToArc for the curve's bulge.
// Infinite when a corner lies at or behind the eye (no projection bounds it).
// Nets of another kind than the seed's: their patch corners evaluated
// exactly (engine/surface/nurbs_grid.h at level 2), no wrap where clamped.
float longestPatchEdgePixels(const ControlNet& net, const glm::mat4& viewProjection, int width, int height);

// A patch edge that turns by 90 degrees (the default donut's) is 1.11 times
// its chord; a little more covers the other nets the editor makes.
inline constexpr float chordToArc = 1.2f;

// Enough segments per patch edge to keep them at most `edgePixels` long on
// screen (patchPixels / edgePixels), never more than N - 1. The count is
// rounded up to a divisor of N - 1 when one is within 1.5x (uniform spacing),
// else to the next of 1, 2, 3, 4, 6, 8, 12, 16, 24, ... so that zooming does
// not change the drawn grid on every frame.
DrawLevel chooseDrawLevel(int evaluatedLevel, float patchPixels, float edgePixels);

// The finest drawn level at most `level.drawn` whose patchCount * 2 (drawn - 1)^2
// triangles stay within `triangleBudget` (0: no budget), never below 2 (one
// quad per patch, the coarsest watertight draw); `budgeted` when it lowered it.
DrawLevel withinTriangleBudget(DrawLevel level, int patchCount, std::int64_t triangleBudget);

// How many patches one instance of the grid draws (surface.vert): 1 for
// nets of at most `groupAbove` patches (the seed asks for one instance of the
// grid per patch); else the largest divisor of patchCount that is at most
// `maxPerInstance` and keeps the instance's indices (6 (drawn - 1)^2 a
// patch) within `maxIndices`; at least 1.
int patchesPerInstance(int patchCount, int drawn, int maxPerInstance, int groupAbove, std::int64_t maxIndices);

// "N = 33", or "N = 257, drawn at 65: finer than pixels" for the HUD and logs.
std::string describeDrawLevel(const DrawLevel& level);

}  // namespace donut
