#version 430 core
// The screen's levels (engine/adaptive_screen.cpp's screenLevels, in float),
// every camera move: each patch requests the level whose grid meets its
// object-space tolerance, a pixel tolerance at the patch's nearest depth
// (the nearest eye depth of its 16 control points, at least the near plane).
// By the bound of engine/adaptive_levels.h a grid cell of side
// h = 1 / (n - 1) is within h^2 (Muu + 2 Muv + Mvv) / 8; the transition
// strips' triangles span no more than a cell (their sides are at least as
// fine as the interior, docs/adaptive.md), so the grid's rule is enough.
// Each invocation also works out its four neighbours' requests, so it can
// write its shared edges' levels (the finer side's) without a second pass.
#include "bindings.h"

layout(local_size_x = EVALUATE_GROUP_SIZE) in;
uniform ivec2 uGrid;              // patch rows, cols
uniform mat4 uView;
uniform float uTolerancePerDepth; // pixels * 2 / (P[1][1] * viewport height)
uniform float uNearPlane;
uniform int uMaxLevel;

layout(std430, binding = BINDING_CONTROL_POINTS) readonly buffer Points { vec4 points[]; };
layout(std430, binding = BINDING_ADAPTIVE_CURVATURE) readonly buffer Curvature { vec4 curvature[]; };
layout(std430, binding = BINDING_ADAPTIVE_LEVELS) writeonly buffer Levels { ivec4 levels[]; };

// For r, c >= -1: GLSL leaves % of a negative number undefined (Mesa gives a negative remainder).
int patchIndex(int r, int c) { return ((r + uGrid.x) % uGrid.x) * uGrid.y + ((c + uGrid.y) % uGrid.y); }

int requestedLevel(int r, int c) {
    float depth = 3.4e38;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) depth = min(depth, -(uView * vec4(points[patchIndex(r + i, c + j)].xyz, 1.0)).z);
    float tolerance = uTolerancePerDepth * max(depth, uNearPlane);
    vec3 m = curvature[patchIndex(r, c)].xyz;
    float spans = ceil(sqrt((m.x + 2.0 * m.y + m.z) / (8.0 * tolerance)));
    return int(clamp(spans + 1.0, 2.0, float(uMaxLevel)));
}

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= uGrid.x * uGrid.y) return;
    int r = p / uGrid.y, c = p % uGrid.y;
    int n = requestedLevel(r, c);
    int up = requestedLevel(r - 1, c), down = requestedLevel(r + 1, c);
    int left = requestedLevel(r, c - 1), right = requestedLevel(r, c + 1);
    // levelsFromRequests: a patch of level 2 is one quad only when all its sides are 2 too.
    bool allTwo = n == 2 && up == 2 && down == 2 && left == 2 && right == 2;
    levels[p] = ivec4(n >= 3 || allTwo ? n : 3, max(n, up), max(n, left), n);
}
