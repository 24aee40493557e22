#pragma once
// `donut check` for nets of any kind other than the seed's (open or closed
// directions, any knots, weights), judged by the independent NURBS reference
// (reference/nurbs_reference.h: Cox-de Boor with full knot vectors and
// weights, written apart from the engine):
//   pointwise.*: every grid vertex against the reference at its owning patch
//     and local parameter (tangents in local parameters: the reference's
//     global ones times the span's length); normals to 0.5 degrees;
//   mesh.closed (closed nets, as for the seed) or mesh.boundary (open ones:
//     as many boundary loops as the directions give, a tube 2, a sheet 1,
//     no non-manifold edge, Euler characteristic 0 or 1);
//   mesh.orientation: consistent, facing out when closed, t_u x t_v when open;
//   mesh.hausdorff: against a fine tessellation made by the reference;
//   torus.distance: for the exact torus preset, every vertex on the analytic
//     torus to 1e-6 of the extent.
#include "reference/mesh_checks.h"
#include "reference/nurbs_reference.h"

#include "engine/mesh/surface_mesh.h"
#include "engine/surface/control_net.h"
#include "engine/surface/surface_samples.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <utility>
#include <vector>

namespace donut::reference {

// The normal limit for these nets: float evaluation of a rational net at the
// full weight spread turns the normal by up to 0.3 degrees (docs/nets.md).
inline constexpr double nurbsNormalDegrees = 0.5;
// torus.distance's limit, relative to the extent (issue 36).
inline constexpr double torusDistanceLimit = 1e-6;

// The non-empty spans of a direction (the engine's patches, in order) and
// their lengths, from the reference's own breakpoints.
struct Spans {
    std::vector<int> index;
    std::vector<double> length;
};
Spans nonEmptySpans(const NurbsDirection& d, int points);
// The patch owning grid line `line` of a direction of `patches` patches of
// `span` cells and the local parameter there (the last line of an open
// direction is the last patch at local 1).
std::pair<int, double> gridLineOwner(int line, int patches, int span);

NurbsNet toNurbsNet(const ControlNet& net);

// pointwise.position, pointwise.tangent, pointwise.normal.
std::vector<CheckResult> checkNurbsPointwise(const ControlNet& net, const SurfaceSamples& samples,
                                             const Tolerances& tolerances);

// mesh.normals: every face corner of the mesh (buildNetMesh's, quads cell by
// cell) against the reference on that face's own patch: its position, and its
// normal within tolerances.normalDegrees (at a crease each side by its patch;
// at a welded seam both ends' patches).
CheckResult checkMeshNormals(const ControlNet& net, const SurfaceMesh& mesh, int level, const Tolerances& tolerances);

// The mesh with coincident points merged (vtkCleanPolyData, tolerance 0):
// crease copies join their neighbours, as in a printed or welded part.
vtkSmartPointer<vtkPolyData> mergedPoints(vtkPolyData* mesh);

// mesh.boundary, of a merged mesh.
CheckResult checkBoundaryLoops(vtkPolyData* merged, int expectedLoops, long long expectedEuler);

// Every patch at `level` by the reference, quads patch by patch (points on
// patch edges repeated).
vtkSmartPointer<vtkPolyData> tessellateNurbs(const ControlNet& net, int level);

// mesh.hausdorff against tessellateNurbs at a finer level, as checkHausdorff.
CheckResult checkNurbsHausdorff(const ControlNet& net, vtkPolyData* mesh, int level, const Tolerances& tolerances);

// The area of the surface and, for a closed one, the volume it encloses (0
// for an open one), by Gauss-Legendre quadrature of the reference over every
// non-empty span (16 x 16 nodes a span; the exact torus is within 1e-12).
SurfaceIntegrals integrateNurbs(const ControlNet& net);
// The same of a reference net, the volume |(1/3) sum p . (t_u x t_v) dA| as
// if it were closed; `nodesPerSpan` each way.
SurfaceIntegrals integrateNurbs(const NurbsNet& net, int nodesPerSpan = 16);
// The n Gauss-Legendre nodes and weights on [0, 1] (exact to degree 2n - 1),
// the one quadrature of these checks (reference/curvature_checks.h too).
std::vector<std::pair<double, double>> gaussLegendre(int n);

// convergence: checkConvergence's table and rule (convergenceOf) with
// integrateNurbs's values and buildNetMesh's meshes; an open surface's
// volume is not compared.
Convergence checkNurbsConvergence(const ControlNet& net, const SampleSource& source, const Tolerances& tolerances = {},
                                  std::vector<int> levels = {});

// torus.distance: the largest torusDistance of a mesh vertex over the extent.
CheckResult checkTorusDistance(const SurfaceMesh& mesh, double majorRadius, double minorRadius, double extent);

}  // namespace donut::reference
