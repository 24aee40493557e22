#pragma once
// The checks of an evaluated surface against the reference. Each returns
// pass/fail with its figures, so a report can print them as a table or JSON;
// each can fail (tests/reference/ breaks the samples on purpose to show it).
//   pointwise.*: the samples against the reference at the same (patch, u, v);
//   mesh.closed, mesh.orientation, mesh.hausdorff: whole-mesh, with VTK filters;
//   convergence: area and volume approach the exact values at second order.
#include "reference/bspline_reference.h"

#include "engine/surface/control_net.h"
#include "engine/surface/surface_samples.h"

#include <vtkPolyData.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace donut::reference {

struct Figure {
    std::string name;
    double value = 0.0;
};

struct CheckResult {
    std::string name;
    bool passed = false;
    std::string summary;  // one line a user can read
    std::vector<Figure> figures;
    std::vector<std::size_t> vertices{};  // the mesh vertices it failed at, where the check can say

    // The figure's value; throws donut::Error when it has none of that name.
    double figure(std::string_view figureName) const;
};

struct Tolerances {
    double position = 1e-5;                 // max position error / net extent
    double tangent = 1e-5;                  // max tangent error / net extent
    double normalDegrees = 0.05;            // max angle between sampled and exact t_u x t_v
    double hausdorffRatio = 1.25;           // allowed distance over the exact-vertex tessellation's own
    double hausdorffSlack = 1e-5;           // plus this, relative to the extent (float rounding)
    double minOrder = 1.6, maxOrder = 2.6;  // observed convergence order of area and volume
};

// A point is singular where the exact |t_u x t_v| is below this fraction of
// its largest value on the grid: its normal direction is undefined to float
// precision there (pointwise.normal does not compare it; the diagnosis lists it).
inline constexpr double singularRelativeCross = 1e-6;

// Samples of the surface at one level, from any evaluator (GPU read-back,
// CPU, the reference): the convergence check needs several levels.
using SampleSource = std::function<SurfaceSamples(const ControlNet&, int level)>;

// pointwise.position, pointwise.tangent, pointwise.normal.
std::vector<CheckResult> checkPointwise(const ControlNet& net, const SurfaceSamples& samples,
                                        const Tolerances& tolerances = {});

// A polygon mesh's topology as it is (no points merged): vtkFeatureEdges'
// boundary and non-manifold edges, and V - E + F.
struct MeshTopology {
    long long boundaryEdges = 0, nonManifoldEdges = 0, euler = 0;
};
MeshTopology meshTopology(vtkPolyData* mesh);

// mesh.closed: after vtkCleanPolyData, vtkFeatureEdges finds no boundary and no
// non-manifold edges, and the Euler characteristic is that of a torus (0).
// `expectedEuler` 2 for a sphere (a net with poles, reference/nurbs_checks.h).
CheckResult checkClosedManifold(vtkPolyData* mesh, long long expectedEuler = 0);

// mesh.orientation: vtkPolyDataNormals, auto-oriented outward, agrees with the
// mesh's "Normals" point data and with every face's winding. An open mesh
// (`closed` false) has no outside: VTK makes its faces consistent with the
// first one's, and every face and vertex normal must agree with that.
CheckResult checkOrientation(vtkPolyData* mesh, bool closed = true);

// mesh.hausdorff: the distance between the mesh and a much finer reference
// tessellation is no larger than that of the exact-vertex tessellation at the
// same level (vtkHausdorffDistancePointSetFilter, point to cell).
CheckResult checkHausdorff(const ControlNet& net, vtkPolyData* mesh, int level, const Tolerances& tolerances = {});

struct ConvergenceRow {
    int level = 0;
    double area = 0.0, volume = 0.0;            // vtkMassProperties of the sampled mesh
    double areaError = 0.0, volumeError = 0.0;  // relative to the exact integrals
    double areaOrder = 0.0, volumeOrder = 0.0;  // observed against the previous row (0 on the first)
};

struct Convergence {
    CheckResult check;
    SurfaceIntegrals exact;
    std::vector<ConvergenceRow> rows;
    bool closed = true;  // false: an open surface, whose volume is 0 and not compared
};

// The levels used when none are given: 3, 5, 9, 17, 33 (spans doubling),
// leaving out those above a vertex budget for large nets.
std::vector<int> convergenceLevels(const ControlNet& net);
Convergence checkConvergence(const ControlNet& net, const SampleSource& source, const Tolerances& tolerances = {},
                             std::vector<int> levels = {});

// The shared table and check: vtkMassProperties of meshAt(level) against
// `exact` at each level, the observed order between levels; passes when the
// finest pair's order is within the tolerances (or the error below 1e-7).
// `closed` false: only the area is compared (an open surface has no volume).
using MeshAtLevel = std::function<vtkSmartPointer<vtkPolyData>(int level)>;
Convergence convergenceOf(const ControlNet& net, const SurfaceIntegrals& exact, bool closed, const MeshAtLevel& meshAt,
                          const Tolerances& tolerances, std::vector<int> levels = {});

}  // namespace donut::reference
