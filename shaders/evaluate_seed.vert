#version 430 core
#extension GL_ARB_enhanced_layouts : require
// The seed's technique, kept for the benchmarks: evaluation in the vertex
// shader of an instanced N x N grid (instance = patch, vertex = (i, j)), the
// control points in a uniform block, the outputs captured with transform
// feedback under GL_RASTERIZER_DISCARD. Every patch writes its own N x N
// vertices, so seams are written twice (the compute passes share them).
// The seed's connectivity[patch][i][j] is computed (periodic indices) rather
// than read: 16 ints per patch do not fit a uniform block for large nets.
#include "bindings.h"
#include "surface_grid.glsl"
#include "bspline_basis.glsl"

#ifndef CONTROL_POINT_CAPACITY
#define CONTROL_POINT_CAPACITY 4096
#endif

layout(std140, binding = BINDING_CONTROL_POINT_BAND) uniform ControlPointBand { vec4 bandPoints[CONTROL_POINT_CAPACITY]; };

layout(xfb_buffer = XFB_BUFFER_POSITIONS, xfb_offset = 0) out vec4 outPosition;
layout(xfb_buffer = XFB_BUFFER_TANGENTS_U, xfb_offset = 0) out vec4 outTangentU;
layout(xfb_buffer = XFB_BUFFER_TANGENTS_V, xfb_offset = 0) out vec4 outTangentV;

void main() {
    int rows = uGrid.x, cols = uGrid.y, level = uGrid.z;
    int patchRow = gl_InstanceID / cols, patchCol = gl_InstanceID % cols;
    int i = gl_VertexID / level, j = gl_VertexID % level;
    float u = float(i) / float(level - 1), v = float(j) / float(level - 1);
    vec4 bu = bsplineBasis(u), du = bsplineDerivative(u);
    vec4 bv = bsplineBasis(v), dv = bsplineDerivative(v);
    vec3 position = vec3(0.0), tangentU = vec3(0.0), tangentV = vec3(0.0);
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
            vec3 p = bandPoints[((patchRow + a) % rows) * cols + (patchCol + b) % cols].xyz;
            position += bu[a] * bv[b] * p;
            tangentU += du[a] * bv[b] * p;
            tangentV += bu[a] * dv[b] * p;
        }
    outPosition = vec4(position, 1.0);
    outTangentU = vec4(tangentU, 0.0);
    outTangentV = vec4(tangentV, 0.0);
}
