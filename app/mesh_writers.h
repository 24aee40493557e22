#pragma once
// Writes an exported mesh in the format its file extension names, with the
// files beside it that the format refers to (docs/formats.md).
#include "engine/gltf_writer.h"
#include "engine/shading.h"
#include "engine/surface_mesh.h"

#include <glm/vec2.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace donut::app {

// What the formats with texture coordinates and a material need beyond the
// mesh: glTF always, OBJ unless `objMaterial` is off.
struct MeshLook {
    std::vector<glm::vec2> texCoords;  // each mesh vertex's (s, t) in [0, 1) (texture_seam.h)
    Material material;                 // the seed's Phong gold
    std::string normalMapPng;          // the baked normal map's PNG; empty: bump off
    std::string bumpPng;               // the bump texture's PNG file (OBJ's map_Bump); empty: bump off
    float bumpStrength = 0.0f;
    std::optional<GltfCamera> camera;  // glTF: the view `donut render` shows
    bool objMaterial = true;           // --no-material: today's plain OBJ
    double stlMillimetresPerUnit = 1.0;  // --scale
};

struct WrittenMesh {
    std::vector<std::string> files;  // all of them, the mesh file first
    std::size_t vertices = 0;        // as written (with the texture seam's repeats)
    std::size_t seamRepeats = 0;     // vertices (OBJ: texture coordinates) written twice for the seam
    bool repeatsTexCoordsOnly = false;  // OBJ: positions stay shared, only `vt` repeats
};

// Throws donut::Error for an unknown extension or a failed write; the write
// is atomic, for all the files together, so a failure never leaves a partial
// file. The mesh file is streamed, with `onProgress(fraction written)` now
// and then.
WrittenMesh writeMeshFile(const std::string& path, const SurfaceMesh& mesh, const MeshLook& look = {},
                          const std::function<void(double)>& onProgress = {});

// Throws the same error writeMeshFile would for an unknown extension, so a
// command can refuse before doing any work.
void checkMeshFormat(const std::string& path);

// Whether the format of `path` stores t_u and t_v (.vtp, .ply, glTF's
// tangents) or not (.obj, .stl).
bool meshFormatStoresTangents(const std::string& path);
// Whether it writes texture coordinates and a material from a MeshLook.
bool meshFormatHasLook(const std::string& path, bool objMaterial);
bool isStlPath(const std::string& path);
bool isObjPath(const std::string& path);

// The extensions writeMeshFile understands in this build, e.g. ".obj, .vtp".
std::string supportedMeshExtensions();

}  // namespace donut::app
