#version 430 core
// Levels from the requests (n_u, n_v) adaptive_levels.comp wrote (the
// engine's levelsFromRequests): each shared edge the finer of its two
// patches' requests in its own direction (the edge u = 0 runs along v: the
// larger n_v; v = 0 the larger n_u), the interior the patch's own, each
// direction at least 3 unless both sides along it are 2 (then 2: one cell
// that way, a band; one quad when all four are 2). One invocation per patch. A level that changed sets `changed`; the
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
    ivec2 n = request(r, c), up = request(r - 1, c), down = request(r + 1, c);
    ivec2 left = request(r, c - 1), right = request(r, c + 1);
    // The sides u = 0, u = 1 (along v) and v = 0, v = 1 (along u); this patch owns u = 0 and v = 0.
    int sideU0 = max(n.y, up.y), sideU1 = max(n.y, down.y), sideV0 = max(n.x, left.x), sideV1 = max(n.x, right.x);
    bool oneCellV = sideU0 == 2 && sideU1 == 2, oneCellU = sideV0 == 2 && sideV1 == 2;
    ivec4 chosen = ivec4(oneCellU ? 2 : max(n.x, 3), sideU0, sideV0, oneCellV ? 2 : max(n.y, 3));
    if (levels[p] != chosen) {
        levels[p] = chosen;
        atomicOr(changed, 1u);
    }
}
