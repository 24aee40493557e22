#pragma once
// The drawn grid's crease sides. The grid (surface_grid.h) stores a vertex on
// a patch boundary once, with the derivatives of the patch that owns it (the
// one after). Where an interior knot has multiplicity 3 the surface is only
// C0 there, so the patches before that knot line need derivatives of their
// own on it: each such patch's far row (local u = 1), or far column (v = 1),
// evaluated on the patch itself. The draw takes the position from the grid
// (bit for bit the same point: no cracks) and the tangents and curvature from
// here, so a crease shows sharp on both sides. Evaluated on the CPU in double
// (nurbs_evaluator.h): a few vertices per crease line and patch, and only for
// nets that have one. No GL in here.
#include "engine/surface/control_net.h"
#include "engine/surface/surface_grid.h"

#include <glm/vec4.hpp>

#include <vector>

namespace donut {

// A vertex of patch `patch` at local (i, j) of 0 .. span.
struct SideVertex {
    PatchId patch;
    int i = 0, j = 0;
};

struct CreaseSides {
    // Per patch row, then per patch column: the first side vertex of its far
    // row (column), -1 where the knot after it is not a crease. Patch (r, c)'s
    // far-row vertex j (0 .. span) is rowFirst + c (span + 1) + j; its
    // far-column vertex i is colFirst + r (span + 1) + i. A corner on both
    // kinds of line is taken from the far row (the patch's own corner either way).
    std::vector<int> firsts;
    std::vector<SideVertex> vertices;   // each side vertex: its patch and local (i, j)
    bool empty() const { return vertices.empty(); }
};

// The crease sides of `net`'s grid (netGrid's layout); empty without an interior triple knot.
CreaseSides creaseSides(const ControlNet& net, const SurfaceGrid& grid);
// Per side vertex two vec4s: (S_u, 0), (S_v, 0) on its own patch (local parameters, as the GPU's tangents).
std::vector<glm::vec4> creaseSideTangents(const ControlNet& net, const SurfaceGrid& grid, const CreaseSides& sides);
// Per side vertex (K, H, k1, 1 where singular else 0), as the analysis pass writes (curvature.h).
std::vector<glm::vec4> creaseSideCurvature(const ControlNet& net, const SurfaceGrid& grid, const CreaseSides& sides);

}  // namespace donut
