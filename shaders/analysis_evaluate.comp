#version 430 core
// Surface analysis (docs/analysis.md): per vertex of the evaluated grid (the
// production pass's layout, surface_grid.glsl), the exact second derivatives
// S_uu, S_uv, S_vv by the quotient rule and from them K, H and k1
// (curvature.glsl, the mirror of engine/surface/curvature.h). A kernel of its
// own, run only while an analysis mode is shown, so the production kernels
// keep their speed and memory. One invocation per vertex, any kind of net:
// homogeneous points (w P, w), each patch row's and column's span basis in
// Bezier form (non-negative coefficients, as evaluate_nurbs.comp's).
#include "bindings.h"
#include "curvature.glsl"

layout(local_size_x = EVALUATE_GROUP_SIZE) in;

// A block, not plain uniforms: parameters that steer the work come from
// blocks (docs/hardening.md).
layout(std140, binding = BINDING_ANALYSIS_DISPATCH) uniform AnalysisDispatch {
    ivec4 uGrid;  // (patch rows, patch cols, level N, points per padded row)
    ivec4 uGridOpen;  // (openRing, openTube, vertex count, -)
};
#define SURFACE_GRID_IN_BLOCK
#define SURFACE_GRID_OPEN_IN_BLOCK
#include "surface_grid.glsl"

layout(std430, binding = BINDING_ANALYSIS_POINTS) readonly buffer AnalysisPoints { vec4 points[]; };
// Patch row r's basis is bases[r], patch column c's bases[uGrid.x + c]:
// N_k(t) = sum_m bezier[m][k] B_m(t), B_m the cubic Bernstein polynomials;
// span.x is the span's first point row (column).
struct SpanBasisBezier {
    mat4 bezier;
    ivec4 span;
};
layout(std430, binding = BINDING_ANALYSIS_BASES) readonly buffer AnalysisBases { SpanBasisBezier bases[]; };
// Workgroup row y evaluates the rectangle regions[y] of the grid: (first
// ring row, rows, first tube column, columns), the vertices of a run of
// patches (a full pass: one, the whole grid). Each vertex is computed alone,
// so a partial pass writes what a full one does, bit for bit.
layout(std430, binding = BINDING_ANALYSIS_REGIONS) readonly buffer AnalysisRegions { ivec4 regions[]; };
layout(std430, binding = BINDING_SURFACE_CURVATURE) writeonly buffer SurfaceCurvature { vec4 curvature[]; };

vec4 bernstein(float t) {
    float s = 1.0 - t;
    return vec4(s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t);
}
vec4 bernstein1(float t) {
    float s = 1.0 - t;
    return vec4(-3.0 * s * s, 3.0 * s * (s - 2.0 * t), 3.0 * t * (2.0 * s - t), 3.0 * t * t);
}
vec4 bernstein2(float t) {
    float s = 1.0 - t;
    return vec4(6.0 * s, 6.0 * (t - 2.0 * s), 6.0 * (s - 2.0 * t), 6.0 * t);
}

// Patch and local vertex of a global grid row (column): the last patch of an
// open direction also owns the closing row, at local parameter 1.
ivec2 patchAndLocal(int global, int patches, int span) {
    int p = min(global / span, patches - 1);
    return ivec2(p, global - p * span);
}

void main() {
    ivec4 region = regions[gl_WorkGroupID.y];
    int local = int(gl_GlobalInvocationID.x);
    if (local >= region.y * region.w) return;
    int globalRing = region.x + local / region.w, globalTube = region.z + local % region.w;
    int vertex = globalRing * gridTubeCount() + globalTube;
    int span = gridSpan();
    ivec2 ring = patchAndLocal(globalRing, uGrid.x, span);
    ivec2 tube = patchAndLocal(globalTube, uGrid.y, span);
    float u = float(ring.y) / float(span), v = float(tube.y) / float(span);
    mat4 rowBasis = bases[ring.x].bezier, colBasis = bases[uGrid.x + tube.x].bezier;
    vec4 bu = rowBasis * bernstein(u), bu1 = rowBasis * bernstein1(u), bu2 = rowBasis * bernstein2(u);
    vec4 bv = colBasis * bernstein(v), bv1 = colBasis * bernstein1(v), bv2 = colBasis * bernstein2(v);
    int first = bases[ring.x].span.x * uGrid.w + bases[uGrid.x + tube.x].span.x;
    // The homogeneous surface and its derivatives: a (u order, v order).
    vec4 a00 = vec4(0.0), a10 = vec4(0.0), a01 = vec4(0.0), a20 = vec4(0.0), a11 = vec4(0.0), a02 = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
        // The row's four points contracted along v, three ways.
        vec4 c0 = vec4(0.0), c1 = vec4(0.0), c2 = vec4(0.0);
        for (int j = 0; j < 4; ++j) {
            vec4 p = points[first + i * uGrid.w + j];
            c0 += bv[j] * p;
            c1 += bv1[j] * p;
            c2 += bv2[j] * p;
        }
        a00 += bu[i] * c0;
        a10 += bu1[i] * c0;
        a20 += bu2[i] * c0;
        a01 += bu[i] * c1;
        a11 += bu1[i] * c1;
        a02 += bu[i] * c2;
    }
    // The quotient rule to second order (The NURBS Book, eq. 4.20), as
    // engine/surface/nurbs_evaluator.cpp.
    float w = a00.w;
    vec3 s = a00.xyz / w;
    vec3 su = (a10.xyz - a10.w * s) / w, sv = (a01.xyz - a01.w * s) / w;
    vec3 suu = (a20.xyz - 2.0 * a10.w * su - a20.w * s) / w;
    vec3 svv = (a02.xyz - 2.0 * a01.w * sv - a02.w * s) / w;
    vec3 suv = (a11.xyz - a10.w * sv - a01.w * su - a11.w * s) / w;
    curvature[vertex] = surfaceCurvature(su, sv, suu, suv, svv);
}
