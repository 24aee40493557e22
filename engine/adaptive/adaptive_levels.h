#pragma once
// Adaptive tessellation, step one: a level per patch from a chordal-deviation
// tolerance, and one level per shared edge (docs/adaptive.md). No GL in here.
//
// The bound: over a triangle whose vertices span Ru in u and Rv in v, the
// linear interpolant of the patch p(u, v) is within
//   (Muu Ru^2 + 2 Muv Ru Rv + Mvv Rv^2) / 8
// of p at the same parameter (so of the surface), where Muu, Muv, Mvv bound
// |p_uu|, |p_uv|, |p_vv| on the patch. For a cubic B-spline patch they are the
// largest second differences of its 4 x 4 control points (p_uu is a
// convex combination of c[i+2][j] - 2 c[i+1][j] + c[i][j], and so on).
#include "engine/surface/control_net.h"

#include <vector>

namespace donut {

struct PatchCurvature {
    double uu = 0.0, uv = 0.0, vv = 0.0;  // bounds of |p_uu|, |p_uv|, |p_vv| over the patch
};

// From the patch's control points. Mirror-symmetric patches get equal bounds
// bit for bit (every difference is formed in an order that does not depend on
// the direction the points are read in).
PatchCurvature patchCurvature(const ControlNet& net, PatchId patch);

// Tighter, local bounds: the patch cut into localCells x localCells squares,
// each bounded by the second derivatives at its centre plus half its side
// times the third derivatives' bounds (third differences of the control
// points), and never above the patch's own bound.
inline constexpr int localCells = 8;
struct LocalCurvature {
    PatchCurvature patch;
    std::vector<PatchCurvature> cells;  // localCells^2, u-major
    // Muu + 2 Muv + Mvv of square (a, b): h^2 / 8 of it bounds a grid cell of
    // side h over that square.
    double squareBound(int a, int b) const;
    // Each of Muu, Muv, Mvv at its largest over the squares: one bound for
    // a face that touches any of them (the terms apart, each its own square).
    PatchCurvature largestTerms() const;
};
LocalCurvature localCurvature(const ControlNet& net, PatchId patch);

// The bound above for a triangle spanning ru x rv of the parameter square.
inline double deviationBound(const PatchCurvature& m, double ru, double rv) {
    return (m.uu * ru * ru + 2.0 * m.uv * ru * rv + m.vv * rv * rv) / 8.0;
}

// A patch's requested levels (vertices per patch edge, as SurfaceGrid's N)
// in each direction: u around the ring (the rows), v around the tube.
struct LevelRequest {
    int u = 2, v = 2;
    bool operator==(const LevelRequest& other) const { return u == other.u && v == other.v; }
};

// Per-patch levels and the shared edges' levels. Patch p = r * cols + c
// (rows x cols = the net's patchRows() x patchCols(), its non-empty spans).
// interiorU[p] x interiorV[p] is the patch's own grid. edgeU[p] is the level
// of the edge u = 0 of patch (r, c) (it runs along v), shared with patch
// (r - 1, c) (its u = 1 edge); edgeV[p] that of v = 0 (along u), shared with
// (r, c - 1). Each shared edge is the finer of its two patches' requests in
// its own direction; the interior is the patch's request (2 one way: one
// cell that way, adaptive_topology.h's band; one quad when all four sides are 2).
//
// An open (clamped) direction does not wrap: in u the edges u = 0 of row 0
// are the boundary, the patch's own request, and the edges u = 1 of the last
// row, with no patch after them, have levels of their own, closingU[c]
// (likewise v = 0 of col 0 and closingV[r] for v = 1 of the last col).
struct AdaptiveLevels {
    int rows = 0, cols = 0;
    std::vector<int> interiorU, interiorV, edgeU, edgeV;
    bool openU = false, openV = false;
    std::vector<int> closingU, closingV;  // cols and rows entries, when open

    int patchCount() const { return rows * cols; }
    int patchIndex(int r, int c) const { return ((r % rows + rows) % rows) * cols + ((c % cols + cols) % cols); }
    // The four sides of patch (r, c): u = 0, u = 1, v = 0, v = 1.
    int sideLevel(int patch, int side) const;
    // The interior level along side s (v for sides 0, 1; u for sides 2, 3).
    int alongSide(int patch, int side) const;
    int minLevel() const;
    int maxLevel() const;
};

// Edges and interiors from requested per-patch levels (each >= 2), closed both ways.
AdaptiveLevels levelsFromRequests(int rows, int cols, const std::vector<LevelRequest>& requested);
// The same with either direction open (not wrapping: boundaries at its ends).
AdaptiveLevels levelsFromRequests(int rows, int cols, const std::vector<LevelRequest>& requested, bool openU,
                                  bool openV);
// The net's patches, open where the net is clamped.
AdaptiveLevels levelsFromRequests(const ControlNet& net, const std::vector<LevelRequest>& requested);
// The same level in both directions.
AdaptiveLevels levelsFromRequests(int rows, int cols, const std::vector<int>& requested);

// The coarsest (n_u, n_v), fewest cells (n_u - 1)(n_v - 1), whose faces of
// at most h_u x h_v meet the bound h_u^2 Muu + 2 h_u h_v Muv + h_v^2 Mvv <=
// 8 tolerance (the directional terms apart, the mixed one shared), with each
// term its largest over the squares such a face can touch (ceil(8 h) + 1
// each way: every window of them), at most maxLevel each; {0, 0} when none
// does.
LevelRequest tightestBoundedRequest(const LocalCurvature& curvature, double tolerance, int maxLevel);
// The same for these bounds, each to be met on its own (one bound for the whole patch: the screen's).
LevelRequest tightestBoundedRequest(const std::vector<PatchCurvature>& bounds, double tolerance, int maxLevel);

// The per-patch requests whose grid cells meet `tolerance` by the bound on
// every square, at most maxLevel. That covers every face of the
// triangulation adaptive_mesh.h builds: with sides no coarser than the
// interior along them (each side is the finer of two requests) a transition
// strip's triangle spans no more than one cell in each direction
// (tests/engine/adaptive_test.cpp). Throws donut::Error naming the patch
// when the tolerance needs more, or when the tolerance is not a positive
// finite number.
std::vector<LevelRequest> boundedRequests(const ControlNet& net, double tolerance, int maxLevel);

// The level-selection defaults: the engine's cap on a patch level.
inline constexpr int maxAdaptiveLevel = 1025;

}  // namespace donut
