#version 430 core
// The benchmarks' store-bandwidth roof: writes the three surface arrays
// (vec4 per vertex, the bytes an evaluation writes) with no arithmetic and
// no loads, in one of two patterns; the benchmark reports the faster.
//  - default: one vertex per invocation, gl_GlobalInvocationID = (tube, ring);
//  - ROOF_ROWS_PER_WORKGROUP: evaluate.comp's stores, each workgroup of
//    ROOF_GROUP_SIZE invocations takes uRowsPerGroup whole ring rows and its
//    invocations stride along each row.
#include "bindings.h"

#ifndef ROOF_GROUP_SIZE
#define ROOF_GROUP_SIZE EVALUATE_GROUP_SIZE
#endif

layout(local_size_x = ROOF_GROUP_SIZE) in;

layout(std430, binding = BINDING_POSITIONS) writeonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) writeonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) writeonly buffer TangentsV { vec4 tangentsV[]; };

uniform ivec2 uRoofGrid;  // (ring rows, tube columns)
uniform int uRowsPerGroup;

void store(int vertex) {
    float value = float(vertex);
    positions[vertex] = vec4(value, value, value, 1.0);
    tangentsU[vertex] = vec4(value, 0.0, value, 0.0);
    tangentsV[vertex] = vec4(0.0, value, value, 0.0);
}

void main() {
#ifdef ROOF_ROWS_PER_WORKGROUP
    int first = int(gl_WorkGroupID.x) * uRowsPerGroup;
    int end = min(first + uRowsPerGroup, uRoofGrid.x);
    for (int ring = first; ring < end; ++ring)
        for (int tube = int(gl_LocalInvocationID.x); tube < uRoofGrid.y; tube += ROOF_GROUP_SIZE)
            store(ring * uRoofGrid.y + tube);
#else
    int tube = int(gl_GlobalInvocationID.x);
    if (tube < uRoofGrid.y) store(int(gl_GlobalInvocationID.y) * uRoofGrid.y + tube);
#endif
}
