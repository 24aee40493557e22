#pragma once
// Writes an exported mesh in the format its file extension names.
#include "engine/surface_mesh.h"

#include <string>

namespace donut::app {

// Throws donut::Error for an unknown extension or a failed write; the write
// is atomic, so a failure never leaves a partial file.
void writeMeshFile(const std::string& path, const SurfaceMesh& mesh);

// Throws the same error writeMeshFile would for an unknown extension, so a
// command can refuse before doing any work.
void checkMeshFormat(const std::string& path);

// The extensions writeMeshFile understands in this build, e.g. ".obj, .vtp".
std::string supportedMeshExtensions();

}  // namespace donut::app
