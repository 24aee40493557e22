#include "app/mesh_writers.h"

#include "engine/atomic_file.h"
#include "engine/error.h"
#include "engine/gltf_writer.h"
#include "engine/mtl_writer.h"
#include "engine/pbr_material.h"
#include "engine/stl_writer.h"
#include "engine/texture_seam.h"
#include "engine/version.h"

#include <fmt/format.h>

#if DONUT_WITH_REFERENCE
#include "reference/vtk_export.h"
#endif

#include <algorithm>
#include <filesystem>

namespace donut::app {

namespace {

namespace fs = std::filesystem;
using Progress = std::function<void(double)>;

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// A file beside `path`: its stem and `suffix`, e.g. donut.gltf -> donut.bin.
std::string beside(const std::string& path, const std::string& suffix) {
    return (fs::path(path).parent_path() / (fs::path(path).stem().string() + suffix)).string();
}
std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

FileToStream bytesFile(const std::string& path, const std::string& bytes) {
    return {path, [&bytes](const ByteSink& write) { write(bytes); }};
}

void writeGltfFiles(const std::string& path, const SurfaceMesh& mesh, const MeshLook& look, const TextureSeam& seam,
                    const Progress& onProgress, WrittenMesh& written) {
    const GltfScene scene{mesh, seam, pbrFromPhong(look.material), look.normalMapPng, "donut " + versionString(),
                           look.camera};
    if (lowerExtension(path) == ".glb") {
        streamFilesAtomically({{path, [&](const ByteSink& write) { writeGlb(scene, write, onProgress); }}});
        written.files = {path};
        return;
    }
    const std::string bin = beside(path, ".bin"), png = beside(path, "_normal.png");
    const bool map = !look.normalMapPng.empty();
    const std::string json = gltfJson(scene, fileName(bin), map ? fileName(png) : "");
    std::vector<FileToStream> files = {
        bytesFile(path, json), {bin, [&](const ByteSink& write) { writeGltfBuffer(scene, write, onProgress); }}};
    if (map) files.push_back(bytesFile(png, look.normalMapPng));
    streamFilesAtomically(files);
    for (const auto& f : files) written.files.push_back(f.path);
}

void writeTexturedObj(const std::string& path, const SurfaceMesh& mesh, const MeshLook& look, const TextureSeam& seam,
                      const Progress& onProgress, WrittenMesh& written) {
    const std::string mtl = beside(path, ".mtl"), bump = beside(path, "_bump.png"), normal = beside(path, "_normal.png");
    const std::string material = "donut_gold";
    const bool maps = !look.normalMapPng.empty() && !look.bumpPng.empty();
    const std::string mtlText = formatMtl(look.material, material,
                                          maps ? MtlMaps{fileName(bump), fileName(normal), look.bumpStrength} : MtlMaps{});
    const ObjTextures textures{&seam, fileName(mtl), material};
    std::vector<FileToStream> files = {{path, [&](const ByteSink& write) { writeObj(mesh, write, onProgress, textures); }},
                                       bytesFile(mtl, mtlText)};
    if (maps) {
        files.push_back(bytesFile(bump, look.bumpPng));
        files.push_back(bytesFile(normal, look.normalMapPng));
    }
    streamFilesAtomically(files);
    for (const auto& f : files) written.files.push_back(f.path);
}

}  // namespace

std::string supportedMeshExtensions() {
    return DONUT_WITH_REFERENCE ? ".obj, .ply, .stl, .glb, .gltf, .vtp" : ".obj, .ply, .stl, .glb, .gltf";
}

bool isStlPath(const std::string& path) { return lowerExtension(path) == ".stl"; }
bool isObjPath(const std::string& path) { return lowerExtension(path) == ".obj"; }

bool meshFormatStoresTangents(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext != ".obj" && ext != ".stl";
}

bool meshFormatHasLook(const std::string& path, bool objMaterial) {
    const std::string ext = lowerExtension(path);
    return ext == ".glb" || ext == ".gltf" || (ext == ".obj" && objMaterial);
}

void checkMeshFormat(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".glb" || ext == ".gltf") return;
#if DONUT_WITH_REFERENCE
    if (reference::isVtkMeshPath(path)) return;
#endif
    throw Error(fmt::format("'{}': unknown mesh format '{}' (this build writes {})", path,
                            ext.empty() ? std::string("(no extension)") : ext, supportedMeshExtensions()));
}

WrittenMesh writeMeshFile(const std::string& path, const SurfaceMesh& mesh, const MeshLook& look,
                          const Progress& onProgress) {
    checkMeshFormat(path);
    const std::string ext = lowerExtension(path);
    WrittenMesh written;
    written.vertices = mesh.positions.size();
#if DONUT_WITH_REFERENCE
    if (reference::isVtkMeshPath(path)) {
        reference::writeMesh(path, mesh);  // .vtp through VTK
        written.files = {path};
        return written;
    }
#endif
    try {
        requireFinite(mesh);
    } catch (const Error& e) {
        throw Error(fmt::format("cannot write '{}': {}", path, e.what()));
    }
    if (meshFormatHasLook(path, look.objMaterial)) {
        if (look.texCoords.size() != mesh.positions.size())
            throw Error(fmt::format("cannot write '{}': {} texture coordinates for {} vertices", path,
                                    look.texCoords.size(), mesh.positions.size()));
        const TextureSeam seam = splitTextureSeam(mesh, look.texCoords);
        written.seamRepeats = seam.repeats();
        if (ext == ".obj") {
            written.repeatsTexCoordsOnly = true;
            writeTexturedObj(path, mesh, look, seam, onProgress, written);
        } else {
            written.vertices = seam.vertexCount();
            writeGltfFiles(path, mesh, look, seam, onProgress, written);
        }
        return written;
    }
    // Streamed: the file never exists as a whole in memory.
    streamFileAtomically(path, [&](const ByteSink& write) {
        if (ext == ".ply") writePly(mesh, write, onProgress);
        else if (ext == ".stl") writeStl(mesh, look.stlMillimetresPerUnit, write, onProgress);
        else writeObj(mesh, write, onProgress);
    });
    written.files = {path};
    return written;
}

}  // namespace donut::app
