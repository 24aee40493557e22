#pragma once
// Surfaces as vtkPolyData: the reference tessellation (double precision,
// built here from the Cox-de Boor evaluation) and the conversion of an
// evaluated donut::SurfaceMesh (GPU or CPU) for the VTK filters and writers.
// Point data: Normals (unit, outward), TangentU, TangentV; the reference also
// carries Patch (patch index r * cols + c) and PatchUV (u, v in that patch).
#include "engine/mesh/surface_mesh.h"
#include "engine/surface/control_net.h"
#include "engine/surface/surface_grid.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace donut::reference {

inline constexpr const char* tangentUArray = "TangentU";
inline constexpr const char* tangentVArray = "TangentV";
inline constexpr const char* patchArray = "Patch";
inline constexpr const char* patchUVArray = "PatchUV";
// From a SurfaceMesh that has them (mesh_curvature.h): K and H per point.
inline constexpr const char* gaussianCurvatureArray = "gaussian_curvature";
inline constexpr const char* meanCurvatureArray = "mean_curvature";

struct ReferenceTessellation {
    SurfaceGrid grid;
    double orientation = 1.0;  // +1 when t_u x t_v points outward
    vtkSmartPointer<vtkPolyData> polyData;
};

// One point per unique grid vertex (closed mesh), quads wound outward.
ReferenceTessellation tessellate(const ControlNet& net, int level);

vtkSmartPointer<vtkPolyData> toPolyData(const SurfaceMesh& mesh);

// The same surface split into triangles (vtkMassProperties and the Hausdorff
// point-to-cell distance want triangles; non-planar quads are ambiguous).
vtkSmartPointer<vtkPolyData> triangulated(vtkPolyData* surface);

}  // namespace donut::reference
