#pragma once
// A tangent-space normal map baked from the bump height field, so that a
// viewer that shades with it (glTF's normalTexture, an .mtl's `norm`) shows
// the bumps of formula (4) (shading.h) at the same strength as donut does.
//
// The frame is glTF's: T = the analytic t_u, made a unit vector
// perpendicular to the outward normal N; B = cross(N, T) * w with the
// handedness w chosen so that B points where t decreases, which is "up" in
// the image (glTF puts texture coordinate (0, 0) at the first row, as donut's
// bump texture does, and its normal maps have +Y up). A texel stores the
// bumped normal n' as (n'.T, n'.B, n'.N) * 0.5 + 0.5, from the exact surface
// at the texel's centre: the map of a texel does not depend on the mesh.
//
// Any kind of net: texel (s, t) is the point of the knot domain the export's
// texture coordinates give it (patchDomainFractions: patch p covers
// [f[p], f[p+1]] of s), evaluated exactly (nurbs_evaluator.h: local
// derivatives, so T and B follow the file's tangents), and the bump's chain
// rule is ds/du = f[p+1] - f[p], as surface.vert and surface.frag have it.
// The seed's kind keeps its own path (s = (r + u) / rows), byte for byte.
#include "engine/io/image.h"
#include "engine/scene/bump_gradient.h"
#include "engine/surface/control_net.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace donut {

// (T, w) of a vertex for glTF's TANGENT: t_u without its part along the unit
// `normal`, normalised; where t_u has no such part (a singular point) the
// same from orientation * (t_v x normal), else any unit vector perpendicular
// to the normal. w = -orientation (`orientation` as SurfaceMesh's).
glm::vec4 vertexTangent(glm::vec3 tangentU, glm::vec3 tangentV, glm::vec3 normal, float orientation);

// The bumped unit normal at a point, as surface.frag computes it (oriented
// outward by `orientation`), from the tangents and the slope sample there.
struct BumpedFrame {
    glm::vec3 normal{0.0f};  // unbumped, outward
    glm::vec3 bumped{0.0f};
};
BumpedFrame bumpedFrame(glm::vec3 tangentU, glm::vec3 tangentV, glm::vec2 gradient, float orientation);

// The normal map, slopes.width x slopes.height (texel centres as the bump
// texture's), opaque RGBA.
Image bakeNormalMap(const ControlNet& net, const BumpSlopes& slopes, float strength, float orientation);

// Decodes a texel back to a unit vector in the tangent frame (tests, checks).
glm::vec3 decodeNormalTexel(const std::uint8_t* rgb);

}  // namespace donut
