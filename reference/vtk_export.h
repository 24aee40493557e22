#pragma once
// Export of the evaluated surface: .vtp (vtkXMLPolyDataWriter, for ParaView)
// and binary .ply (written here, since vtkPLYWriter drops normals; the tests
// read it back with vtkPLYReader), with normals and tangents as point data.
// The bytes are made in memory and then written to disk atomically
// (engine/atomic_file.h), so a failure never leaves a partial file.
#include "engine/atomic_file.h"
#include "engine/surface_mesh.h"
#include "engine/surface_samples.h"

#include <string>

namespace donut::reference {

enum class MeshFormat { vtp, ply };

// By the path's extension (case-insensitive); throws donut::Error naming the
// path and the formats there are.
MeshFormat meshFormatFor(const std::string& path);

// True for the extensions this file writes (.vtp, .ply).
bool isVtkMeshPath(const std::string& path);

void writeMesh(const std::string& path, const SurfaceMesh& mesh, const AtomicWriteHooks& hooks = {});
void writeMesh(const std::string& path, const SurfaceSamples& samples, const AtomicWriteHooks& hooks = {});

}  // namespace donut::reference
