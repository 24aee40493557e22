#pragma once
// The Gaussian and mean curvature of the exact surface at every vertex of an
// exported mesh (issue 37 item 5: .ply and .vtp carry them as point data for
// ParaView), from the CPU's exact second derivatives (nurbs_evaluator.h) and
// curvature.h's formulas and signs, H taken about the mesh's own normals
// (outward on a closed surface: a convex part has H < 0, a sphere of radius a
// H = -1/a); a singular vertex (a pole) gets 0. No GPU needed.
#include "engine/mesh/adaptive_mesh.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/surface/control_net.h"
#include "engine/surface/surface_grid.h"

namespace donut {

// A mesh of the uniform grid `grid` (buildNetMesh / buildSurfaceMesh): each
// vertex at its grid vertex, on the patch that owns it (surface_grid.h); a
// crease copy (net_mesh.h) on the side whose normal it carries, the patch
// before the crease.
void addGridCurvature(SurfaceMesh& mesh, const ControlNet& net, const SurfaceGrid& grid);

// The adaptive mesh: each vertex at its (patch, u, v); a crease copy at the
// vertex it copies (the owner's side).
void addAdaptiveCurvature(AdaptiveTessellation& tessellation, const ControlNet& net);

}  // namespace donut
