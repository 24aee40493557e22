// Mirror of engine/adaptive_topology.h: the packed layout of the adaptive
// mesh and each patch's faces. Needs uGrid (rows, cols; adaptive_params.glsl) and the Levels buffer.
layout(std430, binding = BINDING_ADAPTIVE_LEVELS) readonly buffer Levels { ivec4 levels[]; };

int patchIndex(int r, int c) {
    return ((r % uGrid.x + uGrid.x) % uGrid.x) * uGrid.y + ((c % uGrid.y + uGrid.y) % uGrid.y);
}
int interiorLevel(int p) { return levels[p].x; }
// Sides u = 0, u = 1, v = 0, v = 1 (AdaptiveLevels::sideLevel).
int sideLevel(int p, int s) {
    int r = p / uGrid.y, c = p % uGrid.y;
    if (s == 0) return levels[p].y;
    if (s == 1) return levels[patchIndex(r + 1, c)].y;
    if (s == 2) return levels[p].z;
    return levels[patchIndex(r, c + 1)].z;
}
uint interiorCount(int n) { return n > 2 ? uint((n - 2) * (n - 2)) : 0u; }
uint patchVertexCount(int p) { return 1u + uint(levels[p].y - 2) + uint(levels[p].z - 2) + interiorCount(levels[p].x); }
uint patchTriangleCount(int p) {
    int n = interiorLevel(p);
    if (n == 2) return 2u;
    uint count = 2u * uint((n - 3) * (n - 3));
    for (int s = 0; s < 4; ++s) count += uint(sideLevel(p, s) - 1 + n - 3);
    return count;
}
