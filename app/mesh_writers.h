#pragma once
// The export formats: one registry (meshFormats()), one row per format with
// what it carries and its writer. Everything else that depends on the format
// (the CLI's list and help text, its checks, which mesh to build, whether to
// bake a look, docs/formats.md's table, checked by a test) comes from the rows.
#include "engine/io/gltf_writer.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/scene/shading.h"
#include "engine/surface/control_net.h"

#include <glm/vec2.hpp>

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace donut::app {

// What the formats with texture coordinates and a material need beyond the
// mesh: glTF always, OBJ unless `objMaterial` is off.
struct MeshLook {
    std::vector<glm::vec2> texCoords;  // each mesh vertex's (s, t) in [0, 1) (texture_seam.h)
    TextureWrap wrap;                  // the directions with a texture seam (not an open one's)
    bool closed = true;                // a closed surface (glTF: else its material is doubleSided)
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

// What a row's writer is given: the mesh, already checked for non-finite
// numbers, and, for a format that carries the look, the look and its texture
// seam (null otherwise).
struct MeshToWrite {
    const std::string& path;
    const SurfaceMesh& mesh;
    const MeshLook& look;
    const TextureSeam* seam;
    const std::function<void(double)>& onProgress;
};

// What a row that writes the net itself (its exact surface, no mesh) is given.
struct NetToWrite {
    const std::string& path;
    const ControlNet& net;
    double millimetresPerUnit;  // --scale
};

// Texture coordinates and the material (they come together, in a MeshLook).
enum class MeshLookUse { none, always, unlessNoMaterial };

// One export format: everything donut knows about it.
struct MeshFormat {
    std::string_view extension;  // lower case, with its dot; matched case-insensitively
    std::string_view note;       // for --out's help, e.g. "binary", "+ .mtl and PNGs"; may be empty
    bool tangents;               // stores t_u and t_v (the mesh keeps them)
    MeshLookUse look;            // texture coordinates and the material
    bool bumpFile;               // writes the bump texture's own PNG beside it (OBJ's map_Bump)
    bool scale;                  // takes --scale (millimetres per unit)
    bool streams;                // the mesh file is streamed in pieces, with progress
    bool needsVtk;               // only in builds with VTK (reference/)
    bool curvature;              // K and H per vertex, gaussian_curvature and mean_curvature (mesh_curvature.h)
    // Writes the files, all or none; null where this build lacks the format.
    void (*write)(const MeshToWrite& in, WrittenMesh& written);
    // The exact surface, not a mesh (STEP, IGES): needs OpenCASCADE (cad/).
    bool exact;
    // Writes the net's file, atomically, and says in a few words what it
    // holds; null where this build lacks the format or for a mesh format.
    std::string (*writeNet)(const NetToWrite& in);

    bool inThisBuild() const { return write != nullptr || writeNet != nullptr; }
    bool carriesLook(bool objMaterial) const {
        return look == MeshLookUse::always || (look == MeshLookUse::unlessNoMaterial && objMaterial);
    }
};

// Every format the source knows, in this build or not, in the help's order.
std::span<const MeshFormat> meshFormats();

// The row of `path`'s extension (case-insensitive) in this build, or null.
const MeshFormat* findMeshFormat(const std::string& path);
// The same, but throws donut::Error for an extension this build does not
// write: "'x.3mf': unknown mesh format '.3mf' (this build writes .obj, ...)".
const MeshFormat& meshFormatOf(const std::string& path);

// Throws donut::Error for an unknown extension, for a mesh with a number that
// is not finite, or for a failed write; the write is atomic, for all the files
// together, so a failure never leaves a partial file. A streamed format's
// mesh file calls `onProgress(fraction written)` now and then.
WrittenMesh writeMeshFile(const std::string& path, const SurfaceMesh& mesh, const MeshLook& look = {},
                          const std::function<void(double)>& onProgress = {});

// The net itself, for an exact row: writes `path` and returns what it holds,
// e.g. "one B-spline face of 12 x 12 poles in a closed shell and a solid of
// volume 315.827 mm^3". Throws donut::Error for a mesh format or a failure.
std::string writeNetFile(const std::string& path, const ControlNet& net, double millimetresPerUnit = 1.0);

// Throws the same error writeMeshFile would for an unknown extension, so a
// command can refuse before doing any work.
void checkMeshFormat(const std::string& path);

// Whether the format of `path` stores t_u and t_v (.vtp, .ply, glTF's
// tangents) or not (.obj, .stl).
bool meshFormatStoresTangents(const std::string& path);
// Whether it writes texture coordinates and a material from a MeshLook.
bool meshFormatHasLook(const std::string& path, bool objMaterial);

// The extensions writeMeshFile understands in this build, e.g. ".obj, .vtp".
std::string supportedMeshExtensions();
// The formats for --out's help: ".obj (+ .mtl and PNGs), .ply (binary), ...
// (plus .vtp with VTK)".
std::string meshFormatsHelp();

}  // namespace donut::app
