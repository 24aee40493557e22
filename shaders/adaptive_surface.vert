#version 430 core
// The adaptive mesh's draw (SurfacePass::drawAdaptive): the index buffer
// adaptive_index.comp wrote names packed vertices, pulled here from the
// storage buffers by gl_VertexID, with the same outputs as surface.vert, so
// surface.frag (with ADAPTIVE_MESH) shades the adaptive mesh as the grid.
#include "bindings.h"
#include "shading.glsl"
#include "surface_block.glsl"

layout(std430, binding = BINDING_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) readonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) readonly buffer TangentsV { vec4 tangentsV[]; };
layout(std430, binding = BINDING_ADAPTIVE_OPEN) readonly buffer Open { ivec2 open; };  // AdaptivePass::bindForDraw

out vec3 vEyePosition;
out vec3 vTangentU;
out vec3 vTangentV;
out vec2 vTexCoord;         // adaptive_evaluate.comp put it in the tangents' w
out vec2 vTexCoordShifted;  // the same plus a half, wrapped (surface.frag)

void main() {
    vec4 eye = uView * vec4(positions[gl_VertexID].xyz, 1.0);
    mat3 linear = mat3(uView);  // tangents take the linear part (surface.vert)
    vec4 tu = tangentsU[gl_VertexID], tv = tangentsV[gl_VertexID];
    vTangentU = linear * tu.xyz;
    vTangentV = linear * tv.xyz;
    vEyePosition = eye.xyz;
    vTexCoord = vec2(tu.w, tv.w);
    // Along an open direction the coordinate runs 0 .. 1 and never wraps: the shifted one is the plain one
    // plus a half, unwrapped, so either choice of surface.frag samples the same texel (wrapped, a band of
    // one cell across half the domain ties and takes the mirrored one pixel by pixel).
    vec2 shifted = vTexCoord + 0.5;
    vTexCoordShifted = mix(fract(shifted), shifted, bvec2(open));
    gl_Position = uProjection * eye;
}
