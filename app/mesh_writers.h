#pragma once
// Writes an exported mesh in the format its file extension names.
#include "engine/surface_mesh.h"

#include <functional>
#include <string>

namespace donut::app {

// Throws donut::Error for an unknown extension or a failed write; the write
// is atomic, so a failure never leaves a partial file. OBJ text is streamed
// to the file, with `onProgress(fraction written)` now and then.
void writeMeshFile(const std::string& path, const SurfaceMesh& mesh,
                   const std::function<void(double)>& onProgress = {});

// Throws the same error writeMeshFile would for an unknown extension, so a
// command can refuse before doing any work.
void checkMeshFormat(const std::string& path);

// Whether the format of `path` stores t_u and t_v (.vtp, .ply) or not (.obj).
bool meshFormatStoresTangents(const std::string& path);

// The extensions writeMeshFile understands in this build, e.g. ".obj, .vtp".
std::string supportedMeshExtensions();

}  // namespace donut::app
