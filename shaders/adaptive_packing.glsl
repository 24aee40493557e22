// Which patch an invocation of adaptive_levels.comp, adaptive_evaluate.comp
// or adaptive_index.comp works on (passes/device_tuning.h's
// adaptivePatchLanes): uPatchLanes consecutive invocations share a patch, so
// a workgroup takes ADAPTIVE_GROUP_SIZE / uPatchLanes consecutive patches
// (one each when uPatchLanes is the group size). The workgroups are counted
// over x, then y (AdaptivePass::dispatchPatches): one dispatch dimension may
// hold no more than 65 535 of them. Needs uGrid and uPatchLanes (adaptive_params.glsl).
#include "lane_math.glsl"
struct PatchSlot {
    int p;      // the patch, r * cols + c; meaningful only when `valid`
    int r, c;
    int lane;   // 0 .. uPatchLanes - 1 within the patch
    bool valid; // false past the last patch (the last workgroup's spare slots)
};

PatchSlot patchSlot() {
    int perGroup = ADAPTIVE_GROUP_SIZE / uPatchLanes;
    int group = int(gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x);
    int local = int(gl_LocalInvocationID.x);
    ivec2 slot = divMod(local, uPatchLanes);
    int p = group * perGroup + slot.x;
    bool valid = p < uGrid.x * uGrid.y;
    ivec2 rc = divMod(p, uGrid.y);
    return PatchSlot(p, rc.x, rc.y, slot.y, valid);
}
