// Mirror of engine/adaptive/adaptive_topology.h: the packed layout of the adaptive
// mesh and each patch's faces. Needs uGrid (rows, cols; adaptive_params.glsl) and the Levels buffer:
// per patch (interiorU, edgeU, edgeV, interiorV), AdaptiveLevels' four vectors.
#include "lane_math.glsl"
layout(std430, binding = BINDING_ADAPTIVE_LEVELS) readonly buffer Levels { ivec4 levels[]; };

#ifdef ADAPTIVE_GENERAL_NET
// Any net (AdaptivePass builds these kernels with ADAPTIVE_GENERAL_NET for
// nets other than the seed's kind): the levels' entries are the patches,
// then, where a direction is open (uOpen), engine/adaptive/adaptive_topology.h's
// closing blocks as entries of the nodes past the last patch row or column:
// per col c the node (rows, c) (its edge along v: closingU[c] in .y), per
// row r the node (r, cols) (closingV[r] in .z), then (rows, cols); their
// other levels are 2 (no vertex), so every entry owns its corner and its
// edges' inner vertices as a patch does. Node (r, c) for 0 <= r <= rows,
// 0 <= c <= cols, wrapped where closed.
int patchIndex(int r, int c) {
    r = uOpen.x != 0 ? r : wrapOnce(r, uGrid.x);
    c = uOpen.y != 0 ? c : wrapOnce(c, uGrid.y);
    int patches = uGrid.x * uGrid.y, closingU = uOpen.x != 0 ? uGrid.y : 0;
    if (r < uGrid.x && c < uGrid.y) return r * uGrid.y + c;
    if (r == uGrid.x && c == uGrid.y) return patches + closingU + uGrid.x;
    return r == uGrid.x ? patches + c : patches + closingU + r;
}
int entryCount() {
    int patches = uGrid.x * uGrid.y;
    return patches + uOpen.x * uGrid.y + uOpen.y * uGrid.x + uOpen.x * uOpen.y;
}
// The node of entry q (the inverse of patchIndex).
ivec2 entryNode(int q) {
    int patches = uGrid.x * uGrid.y;
    if (q < patches) return divMod(q, uGrid.y);
    q -= patches;
    if (uOpen.x != 0 && q < uGrid.y) return ivec2(uGrid.x, q);
    q -= uOpen.x * uGrid.y;
    return q < uOpen.y * uGrid.x ? ivec2(q, uGrid.y) : ivec2(uGrid.x, uGrid.y);
}
#else
// -rows <= r < 2 rows, -cols <= c < 2 cols (lane_math.glsl).
int patchIndex(int r, int c) { return wrapOnce(r, uGrid.x) * uGrid.y + wrapOnce(c, uGrid.y); }
#endif
int interiorLevelU(int p) { return levels[p].x; }
int interiorLevelV(int p) { return levels[p].w; }
// Sides u = 0, u = 1, v = 0, v = 1 (AdaptiveLevels::sideLevel).
// Sides 1 and 3 are the next patch's 0 and 2; one read, by selects (lane_math.glsl).
int sideLevel(int p, int s) {
    ivec2 rc = divMod(p, uGrid.y);
    int owner = s == 1 ? patchIndex(rc.x + 1, rc.y) : (s == 3 ? patchIndex(rc.x, rc.y + 1) : p);
    ivec4 owned = levels[owner];
    return s <= 1 ? owned.y : owned.z;
}
// The interior level along side s (AdaptiveLevels::alongSide).
int alongSide(int p, int s) { return s <= 1 ? interiorLevelV(p) : interiorLevelU(p); }
uint interiorCount(int nu, int nv) { return nu > 2 && nv > 2 ? uint((nu - 2) * (nv - 2)) : 0u; }
uint patchVertexCount(int p) {
    return 1u + uint(levels[p].y - 2) + uint(levels[p].z - 2) + interiorCount(interiorLevelU(p), interiorLevelV(p));
}
uint stripTriangleCount(int p, int s) { return uint(sideLevel(p, s) - 1 + alongSide(p, s) - 3); }
uint patchTriangleCount(int p) {
    int nu = interiorLevelU(p), nv = interiorLevelV(p);
    if (nu == 2 || nv == 2) {  // a band between the sides along the other direction, fans at its ends (one quad: 2)
        int a = nv == 2 ? 2 : 0, e = nv == 2 ? 0 : 2;
        return uint(sideLevel(p, a) - 1 + sideLevel(p, a + 1) - 1 + sideLevel(p, e) - 2 + sideLevel(p, e + 1) - 2);
    }
    uint count = 2u * uint((nu - 3) * (nv - 3));
    for (int s = 0; s < 4; ++s) count += stripTriangleCount(p, s);
    return count;
}
