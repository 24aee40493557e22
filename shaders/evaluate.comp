#version 430 core
// Production evaluation kernel (EvaluateKernelShape::rowPerWorkgroup).
// One workgroup per (uRowsPerGroup ring rows u, patch): gl_WorkGroupID =
// (block of rows inside the patch, patch column, patch row inside the band).
// For each of its rows the workgroup contracts the patch's 4 x 4 control
// points with B(u) and B'(u) (the same values in every invocation, read from
// a uniform block), then its invocations stride along the row: invocation l
// writes v = l, l + G, l + 2G, ... (G = EVALUATE_ROW_GROUP_SIZE), three
// 4-term sums and three vec4 stores each. The pass picks uRowsPerGroup so
// there are enough workgroups for the device but not so many that their
// start-up cost shows (llvmpipe: small N).
// Why (llvmpipe, measured): neighbouring invocations storing to neighbouring
// vec4s, each moving forward through memory, streams 2x faster than lanes
// that each write their own run or that step a whole row at a time (TLB);
// per-lane storage-buffer loads run one lane at a time, uniform-block loads
// of the same address do not. On a GPU the same layout is a coalesced store.
#include "bindings.h"
#include "surface_grid.glsl"
#include "bspline_basis.glsl"

#ifndef EVALUATE_ROW_GROUP_SIZE
#define EVALUATE_ROW_GROUP_SIZE 8
#endif
#ifndef CONTROL_POINT_CAPACITY
#define CONTROL_POINT_CAPACITY 4096
#endif

layout(local_size_x = EVALUATE_ROW_GROUP_SIZE) in;

// A band of the net, rows pre-wrapped and each row padded with its first 3
// points again, so patch (r, c) reads rows r-uBandFirstRow+i, columns c+j
// with no modulo (see EvaluatePass::uploadBands).
layout(std140, binding = BINDING_CONTROL_POINT_BAND) uniform ControlPointBand { vec4 bandPoints[CONTROL_POINT_CAPACITY]; };
uniform int uBandFirstRow;   // patch row of gl_WorkGroupID.z == 0
uniform int uBandRowStride;  // points per padded row
uniform int uRowsPerGroup;   // ring rows each workgroup evaluates

layout(std430, binding = BINDING_POSITIONS) writeonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) writeonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) writeonly buffer TangentsV { vec4 tangentsV[]; };

void main() {
    int span = gridSpan();
    int patchCol = int(gl_WorkGroupID.y);
    int bandRow = int(gl_WorkGroupID.z);
    int patchRow = uBandFirstRow + bandRow;
    int firstPoint = bandRow * uBandRowStride + patchCol;
    int firstRow = int(gl_WorkGroupID.x) * uRowsPerGroup;
    int endRow = min(firstRow + uRowsPerGroup, span);
    float dt = 1.0 / float(span);

    for (int rowInPatch = firstRow; rowInPatch < endRow; ++rowInPatch) {
        float u = float(rowInPatch) / float(span);
        vec4 bu = bsplineBasis(u), du = bsplineDerivative(u);
        vec3 row[4], rowDu[4];  // indexed by j, the column of the patch
        for (int j = 0; j < 4; ++j) {
            vec3 p0 = bandPoints[firstPoint + j].xyz;
            vec3 p1 = bandPoints[firstPoint + uBandRowStride + j].xyz;
            vec3 p2 = bandPoints[firstPoint + 2 * uBandRowStride + j].xyz;
            vec3 p3 = bandPoints[firstPoint + 3 * uBandRowStride + j].xyz;
            row[j] = bu.x * p0 + bu.y * p1 + bu.z * p2 + bu.w * p3;
            rowDu[j] = du.x * p0 + du.y * p1 + du.z * p2 + du.w * p3;
        }
        // The patch's vertices of this ring row are contiguous (no wrap inside).
        int rowStart = (patchRow * span + rowInPatch) * gridTubeCount() + patchCol * span;
        for (int k = int(gl_LocalInvocationID.x); k < span; k += EVALUATE_ROW_GROUP_SIZE) {
            float v = float(k) * dt;
            vec4 bv = bsplineBasis(v), dv = bsplineDerivative(v);
            vec3 position = bv.x * row[0] + bv.y * row[1] + bv.z * row[2] + bv.w * row[3];
            vec3 tangentU = bv.x * rowDu[0] + bv.y * rowDu[1] + bv.z * rowDu[2] + bv.w * rowDu[3];
            vec3 tangentV = dv.x * row[0] + dv.y * row[1] + dv.z * row[2] + dv.w * row[3];
            positions[rowStart + k] = vec4(position, 1.0);
            tangentsU[rowStart + k] = vec4(tangentU, 0.0);
            tangentsV[rowStart + k] = vec4(tangentV, 0.0);
        }
    }
}
