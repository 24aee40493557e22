#version 430 core
// Production evaluation kernel (EvaluateKernelShape::rowPerWorkgroup).
// One workgroup per uRowsPerGroup whole ring rows u of one run of patches
// along a patch row: gl_WorkGroupID = (block of rows inside the patch row,
// run of the dispatch). A full pass has one run per patch row, the whole row.
// For each of its rows the workgroup contracts the control columns
// with B(u) and B'(u) (the same values in every invocation, read from a
// uniform block), then walks the run's patches along the row; in each patch its
// invocations stride along the row: invocation l writes v = l, l + G, ...
// (G = EVALUATE_ROW_GROUP_SIZE), three 4-term sums and three vec4 stores. The pass picks uRowsPerGroup so
// there are enough workgroups for the device but not so many that their
// start-up cost shows (llvmpipe: small N).
// A partial pass (moved points) dispatches only the runs of patches that use
// them: a run starting at column c0 > 0 first contracts columns c0 .. c0+2
// to fill its window, at the same place in the code as the full pass does
// (column m at loop step m - 3), so each vertex it writes is the full pass's
// arithmetic, bit for bit.
// Why (llvmpipe, measured): neighbouring invocations storing to neighbouring
// vec4s, moving forward through whole rows, streams 2x faster than lanes
// that each write their own run or that step a whole row at a time (TLB);
// per-lane storage-buffer loads run one lane at a time, uniform-block loads
// of the same address do not. On a GPU the same layout is a coalesced store.
#include "bindings.h"

// Each dispatch's parameters, one block per dispatch (EvaluatePass writes
// them all at once and binds each one's range). A block, not plain uniforms:
// zink inlines plain uniforms that feed loop bounds into the compiled shader,
// and Mesa 22.3 then ran a variant built for other values (docs/hardening.md).
layout(std140, binding = BINDING_EVALUATE_DISPATCH) uniform EvaluateDispatch {
    ivec3 uGrid;            // (rows, cols, level N), as surface_grid.glsl reads it
    int uBandFirstRow;      // patch row of the band's first row of points
    int uBandRowStride;     // points per padded row
    int uRowsPerGroup;      // ring rows each workgroup evaluates
    ivec2 uUnused;
};
#define SURFACE_GRID_IN_BLOCK
#include "surface_grid.glsl"
#include "bspline_basis.glsl"

#ifndef EVALUATE_ROW_GROUP_SIZE
#define EVALUATE_ROW_GROUP_SIZE 8
#endif
#ifndef CONTROL_POINT_CAPACITY
#define CONTROL_POINT_CAPACITY 4096
#endif
#ifndef EVALUATE_RUN_CAPACITY
#define EVALUATE_RUN_CAPACITY 2048
#endif

layout(local_size_x = EVALUATE_ROW_GROUP_SIZE) in;

// The dispatch's runs: (patch row inside the band, first patch column, end
// patch column, 0), one per gl_WorkGroupID.y; a block for the same reason.
layout(std140, binding = BINDING_EVALUATE_RUNS) uniform EvaluateRuns { ivec4 uRuns[EVALUATE_RUN_CAPACITY]; };

// A band of the net, rows pre-wrapped and each row padded with its first 3
// points again, so patch (r, c) reads rows r-uBandFirstRow+i, columns c+j
// with no modulo (see EvaluatePass::uploadBands).
layout(std140, binding = BINDING_CONTROL_POINT_BAND) uniform ControlPointBand { vec4 bandPoints[CONTROL_POINT_CAPACITY]; };

layout(std430, binding = BINDING_POSITIONS) writeonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) writeonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) writeonly buffer TangentsV { vec4 tangentsV[]; };

// Control column m of the band's patch row r, contracted down its 4 control
// rows with weights w: sum_i w_i P[r + i][m].
vec3 contractColumn(int firstPoint, int m, vec4 w) {
    return w.x * bandPoints[firstPoint + m].xyz + w.y * bandPoints[firstPoint + uBandRowStride + m].xyz +
           w.z * bandPoints[firstPoint + 2 * uBandRowStride + m].xyz +
           w.w * bandPoints[firstPoint + 3 * uBandRowStride + m].xyz;
}

void main() {
    int span = gridSpan();
    ivec4 run = uRuns[gl_WorkGroupID.y];
    int bandRow = run.x;
    int patchRow = uBandFirstRow + bandRow;
    int firstPoint = bandRow * uBandRowStride;
    int firstRow = int(gl_WorkGroupID.x) * uRowsPerGroup;
    int endRow = min(firstRow + uRowsPerGroup, span);
    float dt = 1.0 / float(span);

    for (int rowInPatch = firstRow; rowInPatch < endRow; ++rowInPatch) {
        float u = float(rowInPatch) / float(span);
        vec4 bu = bsplineBasis(u), du = bsplineDerivative(u);
        // Patch column c uses contracted control columns c .. c+3: slide the
        // window, so each column is loaded once per ring row, not 4 times.
        vec3 q0 = contractColumn(firstPoint, 0, bu), q1 = contractColumn(firstPoint, 1, bu);
        vec3 q2 = contractColumn(firstPoint, 2, bu);
        vec3 d0 = contractColumn(firstPoint, 0, du), d1 = contractColumn(firstPoint, 1, du);
        vec3 d2 = contractColumn(firstPoint, 2, du);
        int rowStart = (patchRow * span + rowInPatch) * gridTubeCount();
        // Steps before run.y only fill the window: q0..q2 above are shifted
        // out before the first write.
        for (int patchCol = max(run.y - 3, 0); patchCol < run.z; ++patchCol) {
            vec3 q3 = contractColumn(firstPoint, patchCol + 3, bu);
            vec3 d3 = contractColumn(firstPoint, patchCol + 3, du);
            if (patchCol >= run.y) {
                // The patch's vertices of this ring row are contiguous, and so
                // are consecutive patches': the workgroup writes whole rows.
                int segment = rowStart + patchCol * span;
                for (int k = int(gl_LocalInvocationID.x); k < span; k += EVALUATE_ROW_GROUP_SIZE) {
                    float v = float(k) * dt;
                    vec4 bv = bsplineBasis(v), dv = bsplineDerivative(v);
                    vec3 position = bv.x * q0 + bv.y * q1 + bv.z * q2 + bv.w * q3;
                    vec3 tangentU = bv.x * d0 + bv.y * d1 + bv.z * d2 + bv.w * d3;
                    vec3 tangentV = dv.x * q0 + dv.y * q1 + dv.z * q2 + dv.w * q3;
                    positions[segment + k] = vec4(position, 1.0);
                    tangentsU[segment + k] = vec4(tangentU, 0.0);
                    tangentsV[segment + k] = vec4(tangentV, 0.0);
                }
            }
            q0 = q1; q1 = q2; q2 = q3;
            d0 = d1; d1 = d2; d2 = d3;
        }
    }
}
