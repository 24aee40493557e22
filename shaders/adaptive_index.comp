#version 430 core
// The adaptive mesh's triangles (engine/adaptive_topology.h, line for line):
// each patch's uPatchLanes invocations (adaptive_packing.glsl) stride over
// the interior grid's quads (two triangles each), then over the four sides,
// each merging one side's transition strip (a patch one cell deep one way:
// one band between two sides), writing from the patch's first triangle on. Each
// triangle's patch goes with it, for surface.frag's patch view.
#include "bindings.h"
#include "adaptive_params.glsl"

layout(local_size_x = ADAPTIVE_GROUP_SIZE) in;  // from the pass (passes/device_tuning.h)

#include "adaptive_layout.glsl"
#include "adaptive_packing.glsl"

layout(std430, binding = BINDING_ADAPTIVE_OFFSETS) readonly buffer Offsets { uvec4 offsets[]; };
layout(std430, binding = BINDING_ADAPTIVE_CHANGED) readonly buffer Changed { uint changed; };
layout(std430, binding = BINDING_ADAPTIVE_INDICES) writeonly buffer Indices { uint indices[]; };
layout(std430, binding = BINDING_ADAPTIVE_TRIANGLE_PATCHES) writeonly buffer TrianglePatches { uint trianglePatches[]; };

uint blockEdgeU(int p) { return offsets[p].x + 1u; }
uint blockEdgeV(int p) { return blockEdgeU(p) + uint(levels[p].y - 2); }
uint blockInterior(int p) { return blockEdgeV(p) + uint(levels[p].z - 2); }

uint interiorVertex(int p, int i, int j) {
    return blockInterior(p) + uint(i - 1) * uint(interiorLevelV(p) - 2) + uint(j - 1);
}

// Vertex k of side s of patch (r, c), running with increasing u or v.
uint sideVertex(int r, int c, int s, int k) {
    int m = sideLevel(patchIndex(r, c), s);
    int ownerRow = s == 1 ? r + 1 : r, ownerCol = s == 3 ? c + 1 : c;
    bool alongV = s <= 1;
    int owner = patchIndex(ownerRow, ownerCol);
    if (k == 0) return offsets[owner].x;
    if (k == m - 1)
        return offsets[alongV ? patchIndex(ownerRow, ownerCol + 1) : patchIndex(ownerRow + 1, ownerCol)].x;
    return (alongV ? blockEdgeU(owner) : blockEdgeV(owner)) + uint(k - 1);
}

void emit(int p, uint triangle, uint a, uint b, uint c) {
    if (uFlip != 0) {
        uint t = b;
        b = c;
        c = t;
    }
    indices[3u * triangle] = a;
    indices[3u * triangle + 1u] = b;
    indices[3u * triangle + 2u] = c;
    trianglePatches[triangle] = uint(p);
}

// Vertex j of the first interior row along side s.
uint innerVertex(int p, int s, int j) {
    if (s == 0) return interiorVertex(p, 1, j);
    if (s == 1) return interiorVertex(p, interiorLevelU(p) - 2, j);
    if (s == 2) return interiorVertex(p, j, 1);
    return interiorVertex(p, j, interiorLevelV(p) - 2);
}

// Whether the merge takes A's segment k next, not B's j (engine/adaptive_topology.cpp's
// mergeSegments): A's k < aSpan by midpoint (k + 1/2) / aSpan, B's j < bLast by
// (j + 1/2) / bSpan; at a tie the one nearer the middle goes second.
bool takesA(int k, int aSpan, int j, int bLast, int bSpan) {
    if (j == bLast) return true;
    if (k == aSpan) return false;
    int midA = (2 * k + 1) * bSpan, midB = (2 * j + 1) * aSpan;
    return midA < midB || (midA == midB && 2 * k + 1 <= aSpan);
}

void strip(int p, int r, int c, int s, uint triangle) {
    int m = sideLevel(p, s), n = alongSide(p, s);
    bool reverse = s == 0 || s == 3;  // these sides run clockwise in (u, v)
    int k = 0, j = 1;
    while (k < m - 1 || j < n - 2) {
        bool advanceA = takesA(k, m - 1, j, n - 2, n - 1);
        uint a = sideVertex(r, c, s, k), b = innerVertex(p, s, j);
        uint next = advanceA ? sideVertex(r, c, s, k + 1) : innerVertex(p, s, j + 1);
        // A: (A_k, A_k+1, B_j); B: (A_k, B_j+1, B_j); reversed sides swap the last two.
        if (reverse) emit(p, triangle, a, b, next);
        else emit(p, triangle, a, next, b);
        ++triangle;
        if (advanceA) ++k;
        else ++j;
    }
}

// A patch one cell deep across (engine/adaptive_topology.cpp's bandFaces):
// the strip between side a (0 or 2) and side a + 1, both whole.
void band(int p, int r, int c, int a, uint triangle) {
    int mA = sideLevel(p, a), mB = sideLevel(p, a + 1);
    bool reverse = a == 0;  // u = 0 and u = 1 read this way run clockwise in (u, v)
    int k = 0, j = 0;
    while (k < mA - 1 || j < mB - 1) {
        bool advanceA = takesA(k, mA - 1, j, mB - 1, mB - 1);
        uint first = sideVertex(r, c, a, k), b = sideVertex(r, c, a + 1, j);
        uint next = advanceA ? sideVertex(r, c, a, k + 1) : sideVertex(r, c, a + 1, j + 1);
        if (reverse) emit(p, triangle, first, b, next);
        else emit(p, triangle, first, next, b);
        ++triangle;
        if (advanceA) ++k;
        else ++j;
    }
}

// Lanes lane, lane + lanes, ... of patch (r, c)'s triangles: the interior quads, then the four strips.
void indexPatch(int p, int r, int c, int lane, int lanes) {
    int nu = interiorLevelU(p), nv = interiorLevelV(p);
    uint first = offsets[p].y;
    if (nu == 2 && nv == 2) {  // one quad of the four corners
        if (lane == 0) {
            uint a = sideVertex(r, c, 0, 0), b = sideVertex(r, c, 1, 0), d = sideVertex(r, c, 1, 1),
                 e = sideVertex(r, c, 0, 1);
            emit(p, first, a, b, d);
            emit(p, first + 1u, a, d, e);
        }
        return;
    }
    if (nu == 2 || nv == 2) {  // one band: one lane
        if (lane == 0) band(p, r, c, nv == 2 ? 2 : 0, first);
        return;
    }
    int cellsU = nu - 3, cellsV = nv - 3;
    for (int q = lane; q < cellsU * cellsV; q += lanes) {
        ivec2 cell = divMod(q, cellsV);
        int i = cell.x + 1, j = cell.y + 1;
        uint a = interiorVertex(p, i, j), b = interiorVertex(p, i + 1, j), d = interiorVertex(p, i + 1, j + 1),
             e = interiorVertex(p, i, j + 1);
        emit(p, first + 2u * uint(q), a, b, d);
        emit(p, first + 2u * uint(q) + 1u, a, d, e);
    }
    for (int side = lane; side < 4; side += lanes) {
        uint triangle = first + 2u * uint(cellsU * cellsV);
        for (int s = 0; s < side; ++s) triangle += stripTriangleCount(p, s);
        strip(p, r, c, side, triangle);
    }
}

void main() {
    if (changed == 0u) return;  // the levels and the net are as last time (adaptive_levels.comp)
    PatchSlot slot = patchSlot();
    if (slot.valid) indexPatch(slot.p, slot.r, slot.c, slot.lane, uPatchLanes);
}
