#version 430 core
// Levels from the requests adaptive_levels.comp wrote (the engine's
// levelsFromRequests): each shared edge the finer of its two patches', the
// interior the patch's own, 3 unless the patch and all four neighbours ask
// for 2 (then it is one quad). One invocation per patch. A level that
// changed sets `changed`; the kernels after the scan do nothing while it is
// 0 (most camera moves keep every level; the CPU sets it for a new net).
#include "bindings.h"
#include "adaptive_params.glsl"

layout(local_size_x = ADAPTIVE_GROUP_SIZE) in;  // from the pass (passes/device_tuning.h)

layout(std430, binding = BINDING_ADAPTIVE_REQUESTS) readonly buffer Requests { int requests[]; };
layout(std430, binding = BINDING_ADAPTIVE_LEVELS) buffer Levels { ivec4 levels[]; };
layout(std430, binding = BINDING_ADAPTIVE_CHANGED) buffer Changed { uint changed; };

// r, c >= -1: GLSL leaves % of a negative number undefined.
int request(int r, int c) { return requests[((r + uGrid.x) % uGrid.x) * uGrid.y + ((c + uGrid.y) % uGrid.y)]; }

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= uGrid.x * uGrid.y) return;
    int r = p / uGrid.y, c = p % uGrid.y;
    int n = request(r, c), up = request(r - 1, c), down = request(r + 1, c);
    int left = request(r, c - 1), right = request(r, c + 1);
    bool allTwo = n == 2 && up == 2 && down == 2 && left == 2 && right == 2;
    // The screen asks one level for both directions: interiorU = interiorV.
    int interior = n >= 3 || allTwo ? n : 3;
    ivec4 chosen = ivec4(interior, max(n, up), max(n, left), interior);
    if (levels[p] != chosen) {
        levels[p] = chosen;
        atomicOr(changed, 1u);
    }
}
