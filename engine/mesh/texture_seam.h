#pragma once
// The donut-wide texture coordinate (s, t) of every mesh vertex (bump_image.h:
// s = (r + u) / rows around the ring, t = (c + v) / cols around the tube) and
// the vertices the texture seam needs twice. The mesh shares its vertices
// across the seam (it is closed); a file format with one texture coordinate
// per vertex (glTF) must repeat the seam's vertices with s = 1 or t = 1, and
// only those: each face that crosses the seam uses the repeated ones.
#include "engine/adaptive/adaptive_topology.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/surface/surface_grid.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace donut {

struct TextureSeam {
    std::size_t meshVertices = 0;
    // One per written vertex: the mesh's vertices in order, then the repeats.
    std::vector<glm::vec2> texCoords;
    // The mesh vertex each repeat (written vertex meshVertices + k) stands for.
    std::vector<std::uint32_t> repeatOf;
    // The mesh's faces (quads, then triangles, in its order) with their
    // corners as written vertices.
    std::vector<std::array<std::uint32_t, 4>> quads;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    std::size_t vertexCount() const { return texCoords.size(); }
    std::size_t repeats() const { return repeatOf.size(); }
    std::uint32_t meshVertex(std::uint32_t written) const {
        return written < meshVertices ? written : repeatOf[written - meshVertices];
    }
};

// Which texture directions go around a closed surface and so have a seam; an
// open (clamped) direction runs from 0 to 1 and has none.
struct TextureWrap {
    bool s = true;
    bool t = true;
};

// `wrapped` is each mesh vertex's (s, t) in [0, 1). A face whose corners span
// more than a half in s (or t) crosses the seam: its corners below the half
// take s + 1 (t + 1), one repeated vertex per (vertex, shift) for all faces.
// A direction `wrap` leaves open is never split.
TextureSeam splitTextureSeam(const SurfaceMesh& mesh, const std::vector<glm::vec2>& wrapped, TextureWrap wrap = {});

// (s, t) in [0, 1) of the uniform grid's vertices (buildSurfaceMesh's order).
std::vector<glm::vec2> gridTexCoords(const SurfaceGrid& grid);
// (s, t) in [0, 1) of the adaptive mesh's vertices (the (patch, u, v) of each).
std::vector<glm::vec2> adaptiveTexCoords(const std::vector<AdaptiveVertex>& vertices, int rows, int cols);

}  // namespace donut
