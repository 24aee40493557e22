#pragma once
// The evaluated surface as a closed polygon mesh: one vertex per unique grid
// vertex, unit normals along +-(t_u x t_v) oriented out of the donut (at
// singular points the limit of the surface around them), and
// quads wound so that their geometric normals agree with the vertex normals.
#include "engine/surface/control_net.h"
#include "engine/surface/surface_samples.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace donut {

struct SurfaceMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec3> tangentsU;
    std::vector<glm::vec3> tangentsV;
    std::vector<std::array<std::uint32_t, 4>> quads;      // 0-based
    std::vector<std::array<std::uint32_t, 3>> triangles;  // 0-based; the adaptive mesh's transition strips
    float orientation = 1.0f;  // +1 when t_u x t_v points outward, else -1
    // The grid vertex each vertex stands at, where that is not its own index
    // (net_mesh.h: crease copies, welded seams); empty: vertex i is grid vertex i.
    std::vector<std::uint32_t> gridVertex;
    // Per vertex K and H of the exact surface (mesh_curvature.h; 0 where
    // singular), for the formats that carry them (.ply, .vtp); empty: none.
    std::vector<float> gaussianCurvature;
    std::vector<float> meanCurvature;
};

// +1 if t_u x t_v points out of the closed surface (positive enclosed volume
// with the (u, v) winding), -1 if it points in.
float outwardOrientation(const SurfaceSamples& samples);

// outwardOrientation() of the net's surface from its patch corners alone
// (N = 2): the sign of the enclosed volume needs no more, and the editor asks
// on every frame of a drag (64 x 64 net: 0.6 ms; at N = 3 it was 4.2 ms).
float netOrientation(const ControlNet& net);

// The unit direction of t_u x t_v at every grid vertex by robust_normal.h's
// rule (not yet oriented outward). At a singular vertex (a tangent that is
// rounding noise, or parallel tangents) the limit of the neighbouring surface:
// the normals of the nearest regular vertices on the grid. Never NaN or zero.
std::vector<glm::vec3> gridNormals(const SurfaceSamples& samples);

// Normals are gridNormals() oriented outward. Without tangents (OBJ has no
// place for them) a big mesh takes 40% less memory.
enum class MeshTangents { kept, dropped };
SurfaceMesh buildSurfaceMesh(const SurfaceSamples& samples, MeshTangents tangents = MeshTangents::kept);

// Signed volume enclosed by the mesh's quads (split into triangles) and triangles.
double enclosedVolume(const SurfaceMesh& mesh);

// The writers' last line of defence: the first number of the mesh that is
// not finite, e.g. "vertex 17: normal (nan, nan, nan)", or "" when all are.
std::string firstNonFinite(const SurfaceMesh& mesh);
// Throws donut::Error "the mesh holds a number that is not finite (...)" when
// firstNonFinite() finds one; every mesh writer calls it before writing.
void requireFinite(const SurfaceMesh& mesh);

}  // namespace donut
