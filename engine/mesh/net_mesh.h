#pragma once
// The mesh of any net's grid samples (engine/surface/nurbs_grid.h's layout):
// buildSurfaceMesh's, plus what only the net can say.
// - Creases: where a direction has an interior knot of multiplicity 3 the
//   surface is only C0 and its normal may jump. The faces before such a
//   vertex row (column) get vertices of their own there, at the same
//   position bit for bit, with the normal and tangents of the patch before,
//   at local parameter 1 (evaluated on the CPU in double); only vertices
//   whose two normals differ by more than creaseDegrees are split, so a
//   smooth triple knot (the exact torus's quarter arcs) stays shared.
// - Welded seams: a clamped direction whose first and last rows (columns) of
//   points and weights coincide bit for bit is closed: its last vertex row is
//   dropped and the faces there use the first row (one vertex, watertight),
//   whose normal is the normalised sum of both ends'.
// - Poles: an open end whose points are all equal (a sphere's) is one vertex,
//   with the normalised sum of its row's normals; the faces around it are
//   quads with two equal corners.
// - Orientation: a closed mesh (periodic or welded both ways) faces out, as
//   today; an open one faces t_u x t_v, the net's own front.
// Nets of the seed's kind take buildSurfaceMesh unchanged.
#include "engine/mesh/surface_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/surface/control_net.h"
#include "engine/surface/surface_samples.h"

#include <glm/vec2.hpp>

#include <string>
#include <vector>

namespace donut {

// Two sides' normals closer than this share one vertex at a crease.
inline constexpr double creaseDegrees = 0.1;

// Whether a clamped direction's first and last rows (u) or columns (v) of
// points and weights are the same bit for bit (false for a periodic one).
bool weldedU(const ControlNet& net);
bool weldedV(const ControlNet& net);

// The boundary loops the surface has: 0 when both directions are periodic or
// welded (a torus); when one is open, its ends that are not poles (an end
// row of points all equal): a tube's two end circles, a bowl's one rim, none
// for a sphere; 1 when both are open (a sheet's rim).
int expectedBoundaryLoops(const ControlNet& net);
// The surface has no boundary: expectedBoundaryLoops() is 0.
bool closedSurface(const ControlNet& net);
// V - E + F of its mesh: 0 torus or tube, 1 disc (sheet, bowl), 2 sphere.
int expectedEulerCharacteristic(const ControlNet& net);

// Which directions are open, for a message: "u (along the rows)", "u and v", "".
std::string openDirections(const ControlNet& net);

SurfaceMesh buildNetMesh(const ControlNet& net, const SurfaceSamples& samples,
                         MeshTangents tangents = MeshTangents::kept);

// (s, t) of every mesh vertex, following the knot domain (patchDomainFractions):
// in [0, 1) around a periodic or welded direction, [0, 1] along an open one.
// The seed's kind gives gridTexCoords(grid) exactly.
std::vector<glm::vec2> netTexCoords(const ControlNet& net, const SurfaceGrid& grid, const SurfaceMesh& mesh);
// The texture directions with a seam: those around a periodic or welded direction.
TextureWrap netTextureWrap(const ControlNet& net);

}  // namespace donut
