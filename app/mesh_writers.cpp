#include "app/mesh_writers.h"

#include "engine/atomic_file.h"
#include "engine/error.h"

#include <fmt/format.h>

#if DONUT_WITH_REFERENCE
#include "reference/vtk_export.h"
#endif

#include <algorithm>
#include <filesystem>

namespace donut::app {

namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace

std::string supportedMeshExtensions() { return DONUT_WITH_REFERENCE ? ".obj, .ply, .vtp" : ".obj, .ply"; }

bool meshFormatStoresTangents(const std::string& path) { return lowerExtension(path) != ".obj"; }

void checkMeshFormat(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".obj" || ext == ".ply") return;
#if DONUT_WITH_REFERENCE
    if (reference::isVtkMeshPath(path)) return;
#endif
    throw Error(fmt::format("'{}': unknown mesh format '{}' (this build writes {})", path,
                            ext.empty() ? std::string("(no extension)") : ext, supportedMeshExtensions()));
}

void writeMeshFile(const std::string& path, const SurfaceMesh& mesh, const std::function<void(double)>& onProgress) {
    checkMeshFormat(path);
    const std::string ext = lowerExtension(path);
#if DONUT_WITH_REFERENCE
    if (ext != ".obj" && ext != ".ply") return reference::writeMesh(path, mesh);  // .vtp through VTK
#endif
    try {
        requireFinite(mesh);
    } catch (const Error& e) {
        throw Error(fmt::format("cannot write '{}': {}", path, e.what()));
    }
    // Both streamed: the file never exists as a whole in memory.
    streamFileAtomically(path, [&](const ByteSink& write) {
        if (ext == ".ply") writePly(mesh, write, onProgress);
        else writeObj(mesh, write, onProgress);
    });
}

}  // namespace donut::app
