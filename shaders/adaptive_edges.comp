#version 430 core
// Levels from the requests (n_u, n_v) adaptive_levels.comp wrote (the
// engine's levelsFromRequests): each shared edge the finer of its two
// patches' requests in its own direction (the edge u = 0 runs along v: the
// larger n_v; v = 0 the larger n_u), the interior the patch's own (2 one
// way: one cell that way, a band; one quad when all four sides are 2). One
// invocation per patch. A level that changed sets `changed`; the
// kernels after the scan do nothing while it is 0 (most camera moves keep
// every level; the CPU sets it for a new net).
#include "bindings.h"
#include "adaptive_params.glsl"
#include "lane_math.glsl"

layout(local_size_x = ADAPTIVE_GROUP_SIZE) in;  // from the pass (passes/device_tuning.h)

layout(std430, binding = BINDING_ADAPTIVE_REQUESTS) readonly buffer Requests { ivec2 requests[]; };
layout(std430, binding = BINDING_ADAPTIVE_LEVELS) buffer Levels { ivec4 levels[]; };
layout(std430, binding = BINDING_ADAPTIVE_CHANGED) buffer Changed { uint changed; };

// One patch off the net at most (lane_math.glsl).
ivec2 request(int r, int c) { return requests[wrapOnce(r, uGrid.x) * uGrid.y + wrapOnce(c, uGrid.y)]; }

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= uGrid.x * uGrid.y) return;
    ivec2 rc = divMod(p, uGrid.y);
    int r = rc.x, c = rc.y;
    ivec2 n = request(r, c), up = request(r - 1, c), left = request(r, c - 1);
    // The sides u = 0, u = 1 (along v) and v = 0, v = 1 (along u); this patch owns u = 0 and v = 0.
    ivec4 chosen = ivec4(n.x, max(n.y, up.y), max(n.x, left.x), n.y);
    if (levels[p] != chosen) {
        levels[p] = chosen;
        atomicOr(changed, 1u);
    }
}
