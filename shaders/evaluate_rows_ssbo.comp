#version 430 core
// The previous production kernel, kept for the benchmarks
// (EvaluateKernelShape::ringRowPerPatchColumn). One invocation per (global
// ring row, patch column): the 4 rows of control points are contracted with B(u) and B'(u)
// once, then the sweep down the tube reuses them, so each vertex costs three
// 4-term sums instead of a 16-term tensor product per output.
#include "bindings.h"
#include "surface_grid.glsl"
#include "bspline_basis.glsl"

layout(local_size_x = EVALUATE_GROUP_SIZE) in;

layout(std430, binding = BINDING_CONTROL_POINTS) readonly buffer ControlPoints { vec4 controlPoints[]; };
layout(std430, binding = BINDING_CONNECTIVITY) readonly buffer Connectivity { int connectivity[]; };
layout(std430, binding = BINDING_POSITIONS) writeonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) writeonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) writeonly buffer TangentsV { vec4 tangentsV[]; };

void main() {
    int rows = uGrid.x, cols = uGrid.y, span = gridSpan();
    int invocation = int(gl_GlobalInvocationID.x);
    if (invocation >= gridRingCount() * cols) return;
    int ring = invocation / cols;
    int patchCol = invocation % cols;
    int patchRow = ring / span;
    float u = float(ring % span) / float(span);
    vec4 bu = bsplineBasis(u), du = bsplineDerivative(u);

    int patchIndex = patchRow * cols + patchCol;
    vec3 row[4], rowDu[4];
    for (int j = 0; j < 4; ++j) {
        vec3 p0 = controlPoints[connectivity[patchIndex * 16 + 0 * 4 + j]].xyz;
        vec3 p1 = controlPoints[connectivity[patchIndex * 16 + 1 * 4 + j]].xyz;
        vec3 p2 = controlPoints[connectivity[patchIndex * 16 + 2 * 4 + j]].xyz;
        vec3 p3 = controlPoints[connectivity[patchIndex * 16 + 3 * 4 + j]].xyz;
        row[j] = bu.x * p0 + bu.y * p1 + bu.z * p2 + bu.w * p3;
        rowDu[j] = du.x * p0 + du.y * p1 + du.z * p2 + du.w * p3;
    }

    int first = gridGlobalIndex(ring, patchCol * span);
    for (int k = 0; k < span; ++k) {
        float v = float(k) / float(span);
        vec4 bv = bsplineBasis(v), dv = bsplineDerivative(v);
        vec3 position = bv.x * row[0] + bv.y * row[1] + bv.z * row[2] + bv.w * row[3];
        vec3 tangentU = bv.x * rowDu[0] + bv.y * rowDu[1] + bv.z * rowDu[2] + bv.w * rowDu[3];
        vec3 tangentV = dv.x * row[0] + dv.y * row[1] + dv.z * row[2] + dv.w * row[3];
        positions[first + k] = vec4(position, 1.0);
        tangentsU[first + k] = vec4(tangentU, 0.0);
        tangentsV[first + k] = vec4(tangentV, 0.0);
    }
}
