#version 430 core
// The seed's draw: one grid, one instance per patch. Each vertex is fetched
// from the compute pass's storage buffers (shared seam vertices, so no
// cracks) by gl_InstanceID (the patch) and gl_VertexID (k * drawn + l). On a
// big net an instance may draw several consecutive patches' grids
// (engine/scene/draw_level.h's patchesPerInstance): gl_VertexID
// (p * drawn + k) * drawn + l, patch gl_InstanceID * uDraw.y + p. The
// drawn grid may be a sub-grid of the evaluated one (engine/scene/draw_level.h):
// drawn vertex k is evaluated vertex round(k (N - 1) / (drawn - 1)), the same
// for every patch, corners included, so seam vertices are still shared.
// In an open (clamped) direction nothing wraps: the last patch's last vertex
// is the grid's extra row (column), surface_grid.glsl.
#include "bindings.h"
#include "shading.glsl"
#include "surface_grid.glsl"
#include "surface_block.glsl"

layout(std430, binding = BINDING_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) readonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) readonly buffer TangentsV { vec4 tangentsV[]; };
// Where each patch starts in the knot domain, as fractions of it
// (engine/surface/spline_direction.h's patchDomainFractions): rows + 1 for u,
// then cols + 1 for v. Read only when uDraw.z != 0 (knots not evenly spaced).
layout(std430, binding = BINDING_SURFACE_DOMAIN) readonly buffer SurfaceDomain { float domainFractions[]; };
#ifdef SURFACE_ANALYSIS
// The analysis modes (SurfacePass defines it): per vertex (K, H, k1, 1 where
// singular) from passes/analysis_pass.h, interpolated across each triangle.
layout(std430, binding = BINDING_SURFACE_CURVATURE) readonly buffer SurfaceCurvature { vec4 curvature[]; };
out vec4 vCurvature;
#endif

#ifdef SURFACE_CREASE_SIDES
// A net with a crease (SurfacePass defines it): the patches before a crease
// line take their own tangents (and curvature) there, from the crease sides
// (engine/surface/crease_sides.h); the position stays the grid's, so the
// triangles still share it bit for bit.
layout(std430, binding = BINDING_CREASE_FIRSTS) readonly buffer CreaseFirsts { int creaseFirsts[]; };
layout(std430, binding = BINDING_CREASE_TANGENTS) readonly buffer CreaseTangents { vec4 creaseTangents[]; };
// The side vertex of patch (r, c) at local (i, j), or -1 where the grid's serves.
int creaseSide(int r, int c, int i, int j) {
    int span = gridSpan();
    if (i == span && creaseFirsts[r] >= 0) return creaseFirsts[r] + c * (span + 1) + j;
    if (j == span && creaseFirsts[uGrid.x + c] >= 0) return creaseFirsts[uGrid.x + c] + r * (span + 1) + i;
    return -1;
}
#endif

out vec3 vEyePosition;
out vec3 vTangentU;
out vec3 vTangentV;
out vec2 vTexCoord;
flat out int vPatch;
// Patches per unit of texture coordinate (ds/du = 1 / x in the patch's own
// parameter): the bump's chain rule, surface.frag.
flat out vec2 vTexDensity;

void main() {
    int drawn = uDraw.x, span = gridSpan();
    int patchId = gl_InstanceID * uDraw.y + gl_VertexID / (drawn * drawn);  // uDraw.y patches an instance
    int vertex = gl_VertexID % (drawn * drawn);
    int i = ((vertex / drawn) * span + (drawn - 1) / 2) / (drawn - 1);
    int j = ((vertex % drawn) * span + (drawn - 1) / 2) / (drawn - 1);
    int patchRow = patchId / uGrid.y, patchCol = patchId % uGrid.y;
    int index = gridGlobalIndex(patchRow * span + i, patchCol * span + j);

    vec4 eye = uView * positions[index];
    // Tangents are differences of positions, so they take the linear part of
    // the transform (no inverse transpose: that is for normals). The fragment
    // shader builds the normal from them.
    mat3 linear = mat3(uView);
#ifdef SURFACE_CREASE_SIDES
    int side = creaseSide(patchRow, patchCol, i, j);
    vec3 tangentU = side >= 0 ? creaseTangents[2 * side].xyz : tangentsU[index].xyz;
    vec3 tangentV = side >= 0 ? creaseTangents[2 * side + 1].xyz : tangentsV[index].xyz;
    vTangentU = linear * tangentU;
    vTangentV = linear * tangentV;
#else
    vTangentU = linear * tangentsU[index].xyz;
    vTangentV = linear * tangentsV[index].xyz;
#endif
    vEyePosition = eye.xyz;
    // The bump texture wraps the whole donut once: s around the ring, t
    // around the tube; each patch gets its share of the knot domain.
    if (uDraw.z != 0) {
        vec2 first = vec2(domainFractions[patchRow], domainFractions[uGrid.x + 1 + patchCol]);
        vec2 last = vec2(domainFractions[patchRow + 1], domainFractions[uGrid.x + 2 + patchCol]);
        vTexCoord = first + vec2(float(i), float(j)) / float(span) * (last - first);
        vTexDensity = 1.0 / (last - first);
    } else {
        // Evenly spaced knots: the seed's formula, bit for bit.
        vTexCoord = vec2((float(patchRow) + float(i) / float(span)) / float(uGrid.x),
                         (float(patchCol) + float(j) / float(span)) / float(uGrid.y));
        vTexDensity = vec2(uGrid.xy);
    }
    vPatch = patchId;
#ifdef SURFACE_ANALYSIS
#ifdef SURFACE_CREASE_SIDES
    // The analysis pass writes the sides' values after the grid's.
    vCurvature = curvature[side >= 0 ? gridRingCount() * gridTubeCount() + side : index];
#else
    vCurvature = curvature[index];
#endif
#endif
    gl_Position = uProjection * eye;
}
