#version 430 core
// Every vertex of the adaptive mesh, packed patch by patch
// (engine/adaptive/adaptive_topology.h): each patch's uPatchLanes invocations
// (adaptive_packing.glsl) striding over the vertices it owns (its corner, the inner vertices of its
// u = 0 and v = 0 edges, its interior grid of nu x nv). A shared edge's vertices are
// evaluated here once, by their owner, so both patches draw the same ones.
// The tangents' w carry the bump texture's coordinates (s around the ring, t
// around the tube, as surface.vert's), the owner's: in [0, 1), so the
// triangles that close the torus jump from near 1 to 0 (surface.frag picks
// the continuous one of two coordinates there).
#include "bindings.h"
#include "adaptive_params.glsl"
#include "bspline_basis.glsl"

layout(local_size_x = ADAPTIVE_GROUP_SIZE) in;  // from the pass (passes/device_tuning.h)

#include "adaptive_layout.glsl"
#include "adaptive_packing.glsl"

layout(std430, binding = BINDING_CONTROL_POINTS) readonly buffer Points { vec4 points[]; };
layout(std430, binding = BINDING_ADAPTIVE_OFFSETS) readonly buffer Offsets { uvec4 offsets[]; };
layout(std430, binding = BINDING_ADAPTIVE_CHANGED) readonly buffer Changed { uint changed; };
layout(std430, binding = BINDING_POSITIONS) writeonly buffer Positions { vec4 positions[]; };
layout(std430, binding = BINDING_TANGENTS_U) writeonly buffer TangentsU { vec4 tangentsU[]; };
layout(std430, binding = BINDING_TANGENTS_V) writeonly buffer TangentsV { vec4 tangentsV[]; };

// (u, v) of the patch's k-th owned vertex; `own` is its levels[p].
vec2 ownedParameter(ivec4 own, int k) {
    int mu = own.y, mv = own.z, nu = own.x, nv = own.w;
    if (k == 0) return vec2(0.0);
    k -= 1;
    if (k < mu - 2) return vec2(0.0, float(k + 1) / float(mu - 1));
    k -= mu - 2;
    if (k < mv - 2) return vec2(float(k + 1) / float(mv - 1), 0.0);
    k -= mv - 2;
    ivec2 ij = divMod(k, nv - 2);
    return vec2(float(ij.x + 1) / float(nu - 1), float(ij.y + 1) / float(nv - 1));
}

// Vertices lane, lane + lanes, ... of those patch (r, c) owns. Its 16
// control points and levels are read once (each storage read runs one lane
// at a time on llvmpipe), not once a vertex.
void evaluatePatch(int p, int r, int c, int lane, int lanes) {
    uint first = offsets[p].x, count = offsets[p].z;
    ivec4 own = levels[p];
    vec3 control[16];
    for (int i = 0; i < 4; ++i) {
        int rowStart = wrapOnce(r + i, uGrid.x) * uGrid.y;
        for (int j = 0; j < 4; ++j) control[i * 4 + j] = points[rowStart + wrapOnce(c + j, uGrid.y)].xyz;
    }
    for (uint k = uint(lane); k < count; k += uint(lanes)) {
        vec2 uv = ownedParameter(own, int(k));
        vec4 bu = bsplineBasis(uv.x), du = bsplineDerivative(uv.x);
        vec4 bv = bsplineBasis(uv.y), dv = bsplineDerivative(uv.y);
        vec3 position = vec3(0.0), tu = vec3(0.0), tv = vec3(0.0);
        for (int i = 0; i < 4; ++i) {
            vec3 row = vec3(0.0), rowDv = vec3(0.0);
            for (int j = 0; j < 4; ++j) {
                vec3 point = control[i * 4 + j];
                row += bv[j] * point;
                rowDv += dv[j] * point;
            }
            position += bu[i] * row;
            tu += du[i] * row;
            tv += bu[i] * rowDv;
        }
        positions[first + k] = vec4(position, 1.0);
        vec2 st = (vec2(r, c) + uv) / vec2(uGrid);
        tangentsU[first + k] = vec4(tu, st.x);
        tangentsV[first + k] = vec4(tv, st.y);
    }
}

#ifdef ADAPTIVE_GENERAL_NET
// Any net (points homogeneous: (w P, w)): each patch row's and column's span
// basis as the matrix turning its four B-spline coefficients into its
// cubic's Bezier points (evaluate_nurbs.comp's form, the same arithmetic:
// non-negative sums keep float's precision under weights), the offsets of
// its four point rows (times the points per row) or columns, and where it
// lies in the knot domain (the first fraction and the width: the texture
// coordinates, engine/mesh/adaptive_mesh.h's adaptiveNetTexCoords).
struct PatchLine {
    mat4 basis;
    ivec4 points;
    vec4 domain;
};
layout(std430, binding = BINDING_ADAPTIVE_NURBS) readonly buffer NurbsLines { PatchLine lines[]; };  // rows, then cols

vec4 bernstein(float t) {
    float s = 1.0 - t;
    return vec4(s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t);
}
vec4 bernsteinDerivative(float t) {
    float s = 1.0 - t;
    return vec4(-3.0 * s * s, 3.0 * s * (s - 2.0 * t), 3.0 * t * (2.0 * s - t), 3.0 * t * t);
}

// Along the knot domain: [0, 1) around a closed direction (1 wraps to 0), [0, 1] along an open one.
float domainCoordinate(vec4 domain, float local, int open) {
    float x = domain.x + domain.y * local;
    float wrapped = x - floor(x);
    return open != 0 ? x : (wrapped < 1.0 ? wrapped : 0.0);
}

// Vertices lane, lane + lanes, ... of entry q (a patch or a closing block,
// adaptive_layout.glsl). A closing block's node lies past the last patch
// row or col: that patch evaluates it at local parameter 1.
void evaluateEntry(int q, int lane, int lanes) {
    uint first = offsets[q].x, count = offsets[q].z;
    ivec4 own = levels[q];
    ivec2 node = entryNode(q);
    int r = min(node.x, uGrid.x - 1), c = min(node.y, uGrid.y - 1);
    vec2 shift = vec2(node.x > r ? 1.0 : 0.0, node.y > c ? 1.0 : 0.0);
    PatchLine row = lines[r], col = lines[uGrid.x + c];
    vec4 control[16];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) control[i * 4 + j] = points[row.points[i] + col.points[j]];
    for (uint k = uint(lane); k < count; k += uint(lanes)) {
        vec2 uv = ownedParameter(own, int(k)) + shift;
        vec4 bu = row.basis * bernstein(uv.x), du = row.basis * bernsteinDerivative(uv.x);
        mat4 along = mat4(0.0), alongU = mat4(0.0);  // column j: the points of column j contracted in u
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                along[j] += bu[i] * control[i * 4 + j];
                alongU[j] += du[i] * control[i * 4 + j];
            }
        mat4 bezier = along * col.basis, bezierU = alongU * col.basis;
        vec4 bv = bernstein(uv.y);
        vec4 a = bezier * bv, au = bezierU * bv, av = bezier * bernsteinDerivative(uv.y);
        vec3 position = a.xyz / a.w;
        positions[first + k] = vec4(position, 1.0);
        tangentsU[first + k] = vec4((au.xyz - au.w * position) / a.w, domainCoordinate(row.domain, uv.x, uOpen.x));
        tangentsV[first + k] = vec4((av.xyz - av.w * position) / a.w, domainCoordinate(col.domain, uv.y, uOpen.y));
    }
}

void main() {
    if (changed == 0u) return;  // the levels and the net are as last time
    PatchSlot slot = patchSlot();  // over entryCount() entries (AdaptivePass::dispatchPatches)
    if (slot.p < entryCount()) evaluateEntry(slot.p, slot.lane, uPatchLanes);
}
#else
void main() {
    if (changed == 0u) return;  // the levels and the net are as last time (adaptive_levels.comp)
    PatchSlot slot = patchSlot();
    if (slot.valid) evaluatePatch(slot.p, slot.r, slot.c, slot.lane, uPatchLanes);
}
#endif
