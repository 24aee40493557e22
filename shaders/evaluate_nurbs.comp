#version 430 core
// The general evaluation kernel: any net that is not the seed's kind
// (clamped directions, non-uniform knots, weights). Same work shape as
// evaluate.comp: one workgroup per uRowsPerGroup ring rows of one run of
// patches along a patch row; its invocations stride along the rows.
// Differences, and why:
// - Points are homogeneous (w P, w) and the sums are 4-vectors; position and
//   tangents come from the quotient rule (S = A / w, S_u = (A_u - w_u S) / w),
//   as engine/surface/nurbs_evaluator.cpp does in double.
// - Each patch row and column has its own span basis, as the 4 x 4 matrix
//   that turns the span's four B-spline coefficients into its cubic's Bezier
//   points (from spline_direction.h's spanBasis, in float) in the NurbsBases
//   block: the same address for every invocation of a workgroup, so a
//   uniform block serves. Each (ring row, patch) turns its four contracted
//   columns into Bezier points once, so a vertex is two 4-term sums with
//   the Bernstein basis and a 3-term one with the hodograph's (cheaper than
//   the span basis itself). Bezier form,
//   not the power basis: the conversion's coefficients and the Bernstein
//   values are non-negative, so homogeneous sums of weights 1e4 apart keep
//   float's relative precision (a power-basis Horner sum lost 100x of it at
//   the weight spread's limit, docs/nets.md).
// - The conversion skips the matrix's structural zeros: by the blossom, a
//   span's Bezier points 1 and 2 lie on its middle leg (coefficients 1, 2
//   only), point 0 uses coefficients 0..2 and point 3 uses 1..3, whatever the
//   knots (10 of 16 terms).
// - A workgroup's invocations evaluate NURBS_ROWS_PER_STEP ring rows at once,
//   G / NURBS_ROWS_PER_STEP invocations striding along each (G =
//   EVALUATE_ROW_GROUP_SIZE): the (ring row, patch) set-up (contraction and
//   conversion, the same instructions in every invocation) then serves that
//   many rows in one go. On llvmpipe, whose SIMD lanes each do that set-up,
//   it was most of the time at N = 33 with one row a step (docs/benchmarks.md).
//   Every vertex is the same arithmetic whichever invocation computes it, so a
//   partial run still writes the full pass's bits.
// - Patch column c uses point columns span(c) .. span(c)+3 and a repeated
//   knot skips spans: the window of contracted columns slides forward until
//   it ends at span(c)+3, at one place in the code, so a partial run computes
//   each column as the full pass does, bit for bit.
// - A clamped direction's grid is open (engine/surface/surface_grid.h): one
//   more vertex row (column), written by the last patch at local parameter 1.
#include "bindings.h"

#ifndef EVALUATE_ROW_GROUP_SIZE
#define EVALUATE_ROW_GROUP_SIZE 8
#endif
#ifndef CONTROL_POINT_CAPACITY
#define CONTROL_POINT_CAPACITY 4096
#endif
#ifndef EVALUATE_RUN_CAPACITY
#define EVALUATE_RUN_CAPACITY 2048
#endif
#ifndef NURBS_PATCH_CAPACITY
#define NURBS_PATCH_CAPACITY 256
#endif
#ifndef NURBS_ROWS_PER_STEP
#define NURBS_ROWS_PER_STEP 1  // divides EVALUATE_ROW_GROUP_SIZE
#endif

layout(local_size_x = EVALUATE_ROW_GROUP_SIZE) in;

// Blocks, not plain uniforms: zink inlines plain uniforms that feed loop
// bounds into the compiled shader (docs/hardening.md). The same layout as
// evaluate.comp's; uOpen is (openRing, openTube).
layout(std140, binding = BINDING_EVALUATE_DISPATCH) uniform EvaluateDispatch {
    ivec3 uGrid;            // (patch rows, patch cols, level N)
    int uBandFirstRow;      // point row of the band's first row of points
    int uBandRowStride;     // points per padded row
    int uRowsPerGroup;      // ring rows each workgroup evaluates
    ivec2 uOpen;
};

// (patch row inside the band's point rows: its span less uBandFirstRow,
// first patch column, end patch column, patch row).
layout(std140, binding = BINDING_EVALUATE_RUNS) uniform EvaluateRuns { ivec4 uRuns[EVALUATE_RUN_CAPACITY]; };

layout(std140, binding = BINDING_CONTROL_POINT_BAND) uniform ControlPointBand { vec4 bandPoints[CONTROL_POINT_CAPACITY]; };

// Row r's basis: N_k(t) = sum_m rowBases[r][m][k] B_m(t), B_m the cubic
// Bernstein polynomials (column m of the mat4: Bezier point m in terms of the
// four B-spline coefficients), likewise for columns; colSpans[c / 4][c % 4]
// is patch column c's span.
layout(std140, binding = BINDING_NURBS_BASES) uniform NurbsBases {
    mat4 rowBases[NURBS_PATCH_CAPACITY];
    mat4 colBases[NURBS_PATCH_CAPACITY];
    ivec4 colSpans[NURBS_PATCH_CAPACITY / 4];
};

layout(std430, binding = BINDING_POSITIONS) writeonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) writeonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) writeonly buffer TangentsV { vec4 tangentsV[]; };

// The cubic Bernstein polynomials at t and their derivatives.
vec4 bernstein(float t) {
    float s = 1.0 - t;
    return vec4(s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t);
}
vec4 bernsteinDerivative(float t) {
    float s = 1.0 - t;
    return vec4(-3.0 * s * s, 3.0 * s * (s - 2.0 * t), 3.0 * t * (2.0 * s - t), 3.0 * t * t);
}
// The quadratic ones, for the hodograph: d/dt sum B_m b_m = sum_j B2_j(t) 3 (b_{j+1} - b_j).
vec3 bernsteinQuadratic(float t) {
    float s = 1.0 - t;
    return vec3(s * s, 2.0 * t * s, t * t);
}

vec4 contractColumn(int firstPoint, int m, vec4 w) {
    return w.x * bandPoints[firstPoint + m] + w.y * bandPoints[firstPoint + uBandRowStride + m] +
           w.z * bandPoints[firstPoint + 2 * uBandRowStride + m] + w.w * bandPoints[firstPoint + 3 * uBandRowStride + m];
}

int colSpan(int c) { return colSpans[c / 4][c % 4]; }

// The row's curve over a patch as Bezier points from its four contracted
// columns q (the structural zeros of the patch column's basis skipped).
mat4 toBezier(mat4 c, vec4 q0, vec4 q1, vec4 q2, vec4 q3) {
    return mat4(c[0].x * q0 + c[0].y * q1 + c[0].z * q2, c[1].y * q1 + c[1].z * q2, c[2].y * q1 + c[2].z * q2,
                c[3].y * q1 + c[3].z * q2 + c[3].w * q3);
}

void main() {
    const int lanesPerRow = EVALUATE_ROW_GROUP_SIZE / NURBS_ROWS_PER_STEP;
    int rowLane = int(gl_LocalInvocationID.x) / lanesPerRow;
    int columnLane = int(gl_LocalInvocationID.x) % lanesPerRow;
    int span = uGrid.z - 1;
    int tubeCount = uGrid.y * span + uOpen.y;
    ivec4 run = uRuns[gl_WorkGroupID.y];
    int patchRow = run.w;
    int firstPoint = run.x * uBandRowStride;
    // The last patch row of an open direction also writes the closing row.
    int rowsInPatch = span + (uOpen.x != 0 && patchRow == uGrid.x - 1 ? 1 : 0);
    int firstRow = int(gl_WorkGroupID.x) * uRowsPerGroup;
    int endRow = min(firstRow + uRowsPerGroup, rowsInPatch);
    mat4 rowBasis = rowBases[patchRow];

    for (int stepRow = firstRow; stepRow < endRow; stepRow += NURBS_ROWS_PER_STEP) {
        // An invocation past the group's last row does the set-up and writes nothing.
        int rowInPatch = stepRow + rowLane;
        bool rowInGroup = rowInPatch < endRow;
        float u = float(rowInPatch) / float(span);
        vec4 bu = rowBasis * bernstein(u), du = rowBasis * bernsteinDerivative(u);
        vec4 q0 = vec4(0.0), q1 = vec4(0.0), q2 = vec4(0.0), q3 = vec4(0.0);
        vec4 d0 = vec4(0.0), d1 = vec4(0.0), d2 = vec4(0.0), d3 = vec4(0.0);
        int nextColumn = colSpan(run.y);  // the window q0..q3 ends before it
        int rowStart = (patchRow * span + rowInPatch) * tubeCount;
        for (int patchCol = run.y; patchCol < run.z; ++patchCol) {
            int windowEnd = colSpan(patchCol) + 4;
            for (; nextColumn < windowEnd; ++nextColumn) {
                q0 = q1; q1 = q2; q2 = q3;
                d0 = d1; d1 = d2; d2 = d3;
                q3 = contractColumn(firstPoint, nextColumn, bu);
                d3 = contractColumn(firstPoint, nextColumn, du);
            }
            mat4 colBasis = colBases[patchCol];
            mat4 bezier = toBezier(colBasis, q0, q1, q2, q3), bezierU = toBezier(colBasis, d0, d1, d2, d3);
            // Its v-derivative's (hodograph's) three points: per vertex 3 terms, not 4.
            mat3x4 hodograph =
                3.0 * mat3x4(bezier[1] - bezier[0], bezier[2] - bezier[1], bezier[3] - bezier[2]);
            int columns = rowInGroup ? span + (uOpen.y != 0 && patchCol == uGrid.y - 1 ? 1 : 0) : 0;
            int segment = rowStart + patchCol * span;
            for (int k = columnLane; k < columns; k += lanesPerRow) {
                float v = float(k) / float(span);  // exactly 1 at an open end
                vec4 bv = bernstein(v);
                vec4 a = bezier * bv, au = bezierU * bv, av = hodograph * bernsteinQuadratic(v);
                vec3 position = a.xyz / a.w;
                positions[segment + k] = vec4(position, 1.0);
                tangentsU[segment + k] = vec4((au.xyz - au.w * position) / a.w, 0.0);
                tangentsV[segment + k] = vec4((av.xyz - av.w * position) / a.w, 0.0);
            }
        }
    }
}
