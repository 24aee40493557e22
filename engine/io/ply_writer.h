#pragma once
// Binary PLY of a SurfaceMesh, streamed (no copy of the mesh in memory).
#include "engine/mesh/surface_mesh.h"

#include <functional>
#include <string_view>

namespace donut {

// Binary little-endian PLY, streamed the same way: x y z, nx ny nz (read by
// vtkPLYReader, MeshLab, Blender), then tux tuy tuz tvx tvy tvz when the mesh
// has its tangents, then gaussian_curvature mean_curvature when it has them
// (mesh_curvature.h); faces as lists of 4 (quads) or 3 (triangles) indices.
void writePly(const SurfaceMesh& mesh, const std::function<void(std::string_view)>& write,
              const std::function<void(double)>& onProgress = {});

}  // namespace donut
