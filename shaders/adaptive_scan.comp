#version 430 core
// The adaptive mesh's prefix sums: each patch's first vertex and first
// triangle in the packed buffers, the draw's indirect command (all
// triangles, one instance) and the totals with the level range, for the
// HUD. One workgroup; each invocation sums a run of patches, the workgroup
// scans the runs in shared memory.
#include "bindings.h"
#include "adaptive_params.glsl"

layout(local_size_x = ADAPTIVE_SCAN_GROUP_SIZE) in;

#include "adaptive_layout.glsl"

layout(std430, binding = BINDING_ADAPTIVE_OFFSETS) writeonly buffer Offsets { uvec4 offsets[]; };
layout(std430, binding = BINDING_ADAPTIVE_COMMAND) writeonly buffer Command { uint command[5]; };
layout(std430, binding = BINDING_ADAPTIVE_STATS) writeonly buffer Stats { uvec4 stats; };
layout(std430, binding = BINDING_ADAPTIVE_CHANGED) readonly buffer Changed { uint changed; };

// A patch's triangles; a closing block has none.
#ifdef ADAPTIVE_GENERAL_NET
uint entryTriangleCount(int p) { return p < uGrid.x * uGrid.y ? patchTriangleCount(p) : 0u; }
#else
uint entryTriangleCount(int p) { return patchTriangleCount(p); }
#endif

shared uvec2 runTotals[ADAPTIVE_SCAN_GROUP_SIZE];
shared uint lowestLevel, highestLevel;

void main() {
    // The levels and the net are as last time (adaptive_edges.comp): so are the offsets, the command and
    // the totals. One value for the whole workgroup, so no invocation waits at a barrier alone.
    if (changed == 0u) return;
#ifdef ADAPTIVE_GENERAL_NET
    int patches = entryCount(), lane = int(gl_LocalInvocationID.x);  // the closing blocks too (adaptive_layout.glsl)
#else
    int patches = uGrid.x * uGrid.y, lane = int(gl_LocalInvocationID.x);
#endif
    int run = (patches + ADAPTIVE_SCAN_GROUP_SIZE - 1) / ADAPTIVE_SCAN_GROUP_SIZE;
    int first = lane * run, last = min(first + run, patches);
    if (lane == 0) {
        lowestLevel = 0xffffffffu;
        highestLevel = 0u;
    }
    barrier();
    uvec2 sum = uvec2(0u);
    uint lowest = 0xffffffffu, highest = 0u;
    for (int p = first; p < last; ++p) {
        sum += uvec2(patchVertexCount(p), entryTriangleCount(p));
        uvec4 patchLevels = uvec4(levels[p]);  // interiors and edges u = 0 and v = 0: every side once
#ifdef ADAPTIVE_GENERAL_NET
        // A closing block's one level is its edge's (.y past the last row, .z past the last col), the far corner none.
        ivec2 node = entryNode(p);
        bool closing = node.x == uGrid.x || node.y == uGrid.y;
        if (closing) patchLevels = node.x == uGrid.x ? uvec4(patchLevels.y) : uvec4(patchLevels.z);
        if (closing && node.x == uGrid.x && node.y == uGrid.y) continue;
#endif
        lowest = min(lowest, min(min(patchLevels.x, patchLevels.w), min(patchLevels.y, patchLevels.z)));
        highest = max(highest, max(max(patchLevels.x, patchLevels.w), max(patchLevels.y, patchLevels.z)));
    }
    runTotals[lane] = sum;
    atomicMin(lowestLevel, lowest);
    atomicMax(highestLevel, highest);
    barrier();
    // Inclusive Hillis-Steele scan of the runs.
    for (int step = 1; step < ADAPTIVE_SCAN_GROUP_SIZE; step *= 2) {
        uvec2 add = lane >= step ? runTotals[lane - step] : uvec2(0u);
        barrier();
        runTotals[lane] += add;
        barrier();
    }
    uvec2 offset = runTotals[lane] - sum;  // exclusive
    for (int p = first; p < last; ++p) {
        uvec2 count = uvec2(patchVertexCount(p), entryTriangleCount(p));
        offsets[p] = uvec4(offset, count);
        offset += count;
    }
    if (lane == ADAPTIVE_SCAN_GROUP_SIZE - 1) {
        command[0] = 3u * runTotals[lane].y;  // index count
        command[1] = 1u;                      // instances
        command[2] = 0u;                      // first index
        command[3] = 0u;                      // base vertex
        command[4] = 0u;                      // base instance
        stats = uvec4(runTotals[lane], lowestLevel, highestLevel);
    }
}
