#version 430 core
// Baseline kernel, kept for the benchmarks: one invocation per vertex, the
// 16-term tensor product of the seed with every control point fetched through
// the connectivity array (the textbook / OpenSubdiv-style kernel). Same
// outputs as evaluate.comp; EvaluatePass dispatches it one invocation per
// unique vertex, (tube, ring) = gl_GlobalInvocationID.xy
// (EvaluateKernelShape::perVertex).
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
    int tube = int(gl_GlobalInvocationID.x), ring = int(gl_GlobalInvocationID.y);
    if (tube >= gridTubeCount()) return;
    int vertex = ring * gridTubeCount() + tube;
    int span = gridSpan();
    int patchIndex = (ring / span) * uGrid.y + tube / span;
    float u = float(ring % span) / float(span);
    float v = float(tube % span) / float(span);
    vec4 bu = bsplineBasis(u), du = bsplineDerivative(u);
    vec4 bv = bsplineBasis(v), dv = bsplineDerivative(v);

    vec3 position = vec3(0.0), tangentU = vec3(0.0), tangentV = vec3(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            vec3 p = controlPoints[connectivity[patchIndex * 16 + i * 4 + j]].xyz;
            position += bu[i] * bv[j] * p;
            tangentU += du[i] * bv[j] * p;
            tangentV += bu[i] * dv[j] * p;
        }
    positions[vertex] = vec4(position, 1.0);
    tangentsU[vertex] = vec4(tangentU, 0.0);
    tangentsV[vertex] = vec4(tangentV, 0.0);
}
