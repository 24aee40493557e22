#version 430 core
// Bump-mapped Phong shading of the seed, plus debug views. The uniform grid
// (surface.vert) and the adaptive mesh (adaptive_surface.vert, with
// ADAPTIVE_MESH defined) are shaded by this one file.
#include "bindings.h"
#include "shading.glsl"
#include "surface_block.glsl"

#include "shading_modes.h"
// One program per mode (SurfacePass defines SURFACE_MODE): llvmpipe runs
// every branch of a fragment shader, taken or not, so a debug view chosen by
// a uniform cost each gold pixel its work too (the adaptive mesh's patch id
// is a storage read per pixel: about 2 ms of a 64 x 64 net's frame).
#ifndef SURFACE_MODE
#define SURFACE_MODE MODE_SHADED
#endif
#if SURFACE_MODE >= MODE_FIRST_ANALYSIS
#include "analysis.glsl"
#ifdef ADAPTIVE_MESH
const vec4 vCurvature = vec4(0.0);  // analysis draws the grid only (SceneRenderer::drawAdaptive refuses)
#else
in vec4 vCurvature;  // surface.vert: the vertices' (K, H, k1, singular), interpolated
#endif
#endif

in vec3 vEyePosition;
in vec3 vTangentU;
in vec3 vTangentV;
in vec2 vTexCoord;
#ifdef ADAPTIVE_MESH
// The adaptive mesh shares each vertex between patches, so a vertex has one
// texture coordinate, in [0, 1): the triangles closing the torus interpolate
// from near 1 down to 0. Each coordinate also comes shifted by a half
// (fract(st + 0.5)), and each triangle uses the one that does not jump: the
// one that changes less across it (Tarini, "Cylindrical and toroidal
// parameterizations without vertex seams", 2012).
in vec2 vTexCoordShifted;
layout(std430, binding = BINDING_ADAPTIVE_TRIANGLE_PATCHES) readonly buffer TrianglePatches { uint trianglePatches[]; };
vec2 texCoord() {
    bvec2 jumps = greaterThan(fwidth(vTexCoord), fwidth(vTexCoordShifted));
    return mix(vTexCoord, vTexCoordShifted - 0.5, jumps);  // the texture repeats: -0.5 .. 0.5 is fine
}
int patchIndex() { return int(trianglePatches[gl_PrimitiveID]); }
#else
flat in int vPatch;
flat in vec2 vTexDensity;
vec2 texCoord() { return vTexCoord; }
int patchIndex() { return vPatch; }
#endif

uniform ivec3 uGrid;  // (rows, cols, N) as in surface_grid.glsl
#if defined(ADAPTIVE_MESH) && defined(ADAPTIVE_KNOT_SHARES)
// Knots not evenly spaced (SurfacePass builds this variant for such a mesh only): the triangle's patch's
// own patches per unit of s and t (AdaptivePass::bindForDraw), as surface.vert's vTexDensity.
layout(std430, binding = BINDING_ADAPTIVE_PATCH_DENSITY) readonly buffer PatchDensity { vec2 patchDensity[]; };
vec2 texDensity() { return patchDensity[patchIndex()]; }
#elif defined(ADAPTIVE_MESH)
vec2 texDensity() { return vec2(uGrid.xy); }
#else
vec2 texDensity() { return vTexDensity; }  // surface.vert: patches per unit of s and t
#endif
layout(binding = TEXTURE_UNIT_BUMP) uniform sampler2D uBumpSlopes;

out vec4 fragColour;

vec3 patchColour(int patchIndex) {
    // Neighbouring patches differ in hue; a checker in (row + col) helps too.
    float hue = fract(float(patchIndex) * 0.61803398875);
    vec3 rgb = clamp(abs(mod(hue * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    int row = patchIndex / uGrid.y, col = patchIndex % uGrid.y;
    return rgb * (((row + col) % 2) == 0 ? 0.9 : 0.6);
}

void main() {
#if SURFACE_MODE == MODE_FLAT_COLOUR
    fragColour = vec4(uFlatColour.xyz, 1.0);
#else
    vec2 st = texCoord();  // before any branch: it takes derivatives
    // An open surface has no inside: each side is lit where it faces the eye
    // (t_u x t_v is the front of the triangles, surface.vert), as CAD viewers do.
    float orientation = uShape.z != 0.0 ? (gl_FrontFacing ? 1.0 : -1.0) : uShape.x;
    vec3 unitU = unitOrZero(vTangentU), unitV = unitOrZero(vTangentV);
    vec3 regular = orientation * unitCrossDirection(unitU, unitV);
    // Where t_u x t_v has no direction: the plane of this triangle (which
    // faces the eye), else the eye's direction (robust_normal.glsl).
    vec3 plane = unitOrZero(cross(dFdx(vEyePosition), dFdy(vEyePosition)));
    vec3 normal = regular != vec3(0.0) ? regular : plane != vec3(0.0) ? plane : vec3(0.0, 0.0, 1.0);
    if (uShape.y != 0.0) {
        vec2 gradient = bumpGradient(uBumpSlopes, st, texDensity(), uShape.y);
        normal = bumpedNormal(orientation * cross(vTangentU, vTangentV), regular, normal, unitU, unitV, gradient.x,
                              gradient.y);
    }
#if SURFACE_MODE == MODE_NORMALS
    fragColour = vec4(normal * 0.5 + 0.5, 1.0);
#elif SURFACE_MODE == MODE_PATCH_ID
    fragColour = vec4(patchColour(patchIndex()) * (0.35 + 0.65 * max(normal.z, 0.0)), 1.0);
#elif SURFACE_MODE >= MODE_FIRST_ANALYSIS
    // Unlit, so a colour reads as the legend says (no bump: SurfacePass turns it off).
#if SURFACE_MODE == MODE_ZEBRA
    vec3 colour = zebraLight(normal, normalize(vEyePosition)) ? vec3(0.95) : vec3(0.05);
#elif SURFACE_MODE == MODE_ISOPHOTES
    vec3 colour = isophoteLight(normal) ? vec3(0.95) : vec3(0.05);
#elif SURFACE_MODE == MODE_DRAFT
    // The outward normal (uShape.x turns t_u x t_v outward), whichever side faces the eye.
    vec3 colour = analysisColour(draftDegrees(uShape.x * unitCrossDirection(unitU, unitV)));
#elif SURFACE_MODE == MODE_GAUSSIAN
    vec3 colour = analysisColour(vCurvature.x);
#else
    // The pass's values are for n = t_u x t_v; turned outward, H and the
    // principal curvatures change sign and k1, k2 swap (curvature.h).
    float o = uShape.x, h = o * vCurvature.y, k1 = vCurvature.z, k2 = 2.0 * vCurvature.y - k1;
#if SURFACE_MODE == MODE_MEAN
    vec3 colour = analysisColour(h);
#elif SURFACE_MODE == MODE_MIN_CURVATURE
    vec3 colour = analysisColour(o > 0.0 ? k2 : -k1);
#else
    vec3 colour = analysisColour(o > 0.0 ? k1 : -k2);
#endif
#endif
    // Singular points (t_u x t_v = 0) have no normal and no curvature: grey,
    // over the half of each triangle nearer a singular vertex.
    bool singular = vCurvature.w > 0.5 || regular == vec3(0.0);
    fragColour = vec4(singular ? analysisSingularGrey : colour, 1.0);
#else
    fragColour = vec4(phong(blockPhongTerms(), normal, normalize(-vEyePosition)), 1.0);
#endif
#endif
}
