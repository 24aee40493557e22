#pragma once
// Adaptive tessellation, step two: which vertices exist and how each patch is
// triangulated at its levels (adaptive_levels.h). No GL, no evaluation.
//
// Packed vertex layout (the GPU pass uses the same): patch p = r * cols + c
// owns, from patchOffsets[p] on,
//   1 corner            (u, v) = (0, 0)
//   edgeU[p] - 2        (0, k / (edgeU[p] - 1)),  k = 1 .. edgeU[p] - 2
//   edgeV[p] - 2        (k / (edgeV[p] - 1), 0)
//   (nu - 2)(nv - 2)    (i / (nu - 1), j / (nv - 1)), i = 1 .. nu - 2, j = 1 .. nv - 2, j fastest
// with nu, nv = interiorU[p], interiorV[p] (none when the patch is one quad)
// in that patch's parameters. Its u = 1 and v = 1 sides are the u = 0 and
// v = 0 sides of patches (r + 1, c) and (r, c + 1): every vertex of a shared
// edge exists once, evaluated by one patch from one parameter, so both sides
// use it bit for bit.
//
// An open (clamped) direction does not wrap (AdaptiveLevels::openU, openV):
// its first patches' u = 0 (v = 0) sides are the boundary, and after all
// patches come closing blocks, each a corner and its edge's inner vertices,
// evaluated by the last patch at local parameter 1: for open u, per col c
// (1, 0) and (1, k / (closingU[c] - 1)) of patch (rows - 1, c); for open v,
// per row r (0, 1) and (k / (closingV[r] - 1), 1) of patch (r, cols - 1);
// open both ways, last the far corner (1, 1) of the last patch. No face joins
// an open direction's ends. Closed nets have no closing block (the GPU
// pass's layout).
//
// Triangulation of a patch: the interior grid's (nu - 3)(nv - 3) quads, and
// on each side a transition strip from the side's edge vertices to the first
// interior row along it, merged in order of the segments' midpoints (ties broken
// towards the middle, so a mirrored patch gets the mirrored strip). A patch
// whose edges are all 2 and interior 2 x 2 is one quad. A patch of interior
// level 2 in v (it requested one cell that way) has no interior vertex: it
// is one band of triangles between its sides v = 0 and v = 1, their
// segments merged the same way, and its sides u = 0, 1 (2 unless a
// neighbour made them finer) close the band's ends as fans from the first
// and last faces' third vertex; likewise interior 2 in u only, between
// u = 0 and u = 1.
#include "engine/adaptive/adaptive_levels.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace donut {

struct AdaptiveVertex {
    int patch = 0;
    double u = 0.0, v = 0.0;  // in that patch
};

// A triangle (corners = 3) or an interior grid quad (corners = 4) of one
// patch, counter-clockwise in (u, v); uv are the corners in the patch's own
// parameters (1 on its u = 1 and v = 1 sides).
struct AdaptiveFace {
    int patch = 0;
    int corners = 3;
    std::array<std::uint32_t, 4> index{};
    std::array<glm::dvec2, 4> uv{};
};

// The packed layout's offsets: patch p's block starts at [p], then each
// closing block's; back() is the vertex count (size patchCount() + 1 when
// closed).
std::vector<std::uint32_t> adaptiveVertexOffsets(const AdaptiveLevels& levels);

// Every vertex of the packed layout with its evaluating (patch, u, v).
std::vector<AdaptiveVertex> adaptiveVertices(const AdaptiveLevels& levels, const std::vector<std::uint32_t>& offsets);

// Calls `face` for each face of patch p, in a fixed order.
void forEachPatchFace(const AdaptiveLevels& levels, const std::vector<std::uint32_t>& offsets, int patch,
                      const std::function<void(const AdaptiveFace&)>& face);

// Triangles of the whole surface (a quad counts two).
std::size_t adaptiveTriangleCount(const AdaptiveLevels& levels);

}  // namespace donut
