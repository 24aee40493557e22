#version 430 core
// The benchmarks' store-bandwidth roof: writes the three surface arrays
// (vec4 per vertex, the bytes an evaluation writes) with no arithmetic and
// no loads. gl_GlobalInvocationID = (tube, block of ROOF_RUN ring rows):
// neighbouring invocations write neighbouring vec4s, and each sweeps down
// its column like evaluate.comp; ROOF_RUN = 1 is one vertex per invocation.
// The benchmark reports the faster of the two.
#include "bindings.h"

layout(local_size_x = EVALUATE_GROUP_SIZE) in;

layout(std430, binding = BINDING_POSITIONS) writeonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) writeonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) writeonly buffer TangentsV { vec4 tangentsV[]; };

uniform ivec2 uRoofGrid;  // (ring rows, tube columns)

void main() {
    int tube = int(gl_GlobalInvocationID.x);
    if (tube >= uRoofGrid.y) return;
    int first = int(gl_GlobalInvocationID.y) * ROOF_RUN;
    int end = min(first + ROOF_RUN, uRoofGrid.x);
    for (int ring = first; ring < end; ++ring) {
        int vertex = ring * uRoofGrid.y + tube;
        float value = float(vertex);
        positions[vertex] = vec4(value, value, value, 1.0);
        tangentsU[vertex] = vec4(value, 0.0, value, 0.0);
        tangentsV[vertex] = vec4(0.0, value, value, 0.0);
    }
}
