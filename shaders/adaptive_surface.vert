#version 430 core
// The adaptive mesh's draw: the index buffer written by adaptive_index.comp
// names packed vertices, pulled here from the storage buffers by gl_VertexID.
#include "bindings.h"

layout(std430, binding = BINDING_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) readonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) readonly buffer TangentsV { vec4 tangentsV[]; };

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vEyeNormal;

void main() {
    mat3 linear = mat3(uView);
    vEyeNormal = cross(linear * tangentsU[gl_VertexID].xyz, linear * tangentsV[gl_VertexID].xyz);
    gl_Position = uProjection * (uView * positions[gl_VertexID]);
}
