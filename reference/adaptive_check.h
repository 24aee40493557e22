#pragma once
// `donut check --deflection D`: the adaptive mesh for tolerance D against the
// independent Cox-de Boor reference (bspline_reference.h for the seed's kind,
// nurbs_reference.h for any other net): the deviation of sampled points from
// the surface; closed and manifold, oriented outward, where the net is closed
// both ways; where a direction is open, the boundary loops it makes (a tube
// 2, a sheet 1), every boundary vertex on the boundary curve, and one
// consistent winding; with the level range, the triangle count and that of
// the coarsest uniform level meeting the same D (docs/adaptive.md).
#include "reference/mesh_checks.h"

#include "engine/mesh/adaptive_mesh.h"

#include <array>
#include <functional>
#include <numeric>
#include <ostream>
#include <string>
#include <utility>

namespace donut::reference {

// Exact surface points from the reference, for the engine's samplers: the
// seed's Cox-de Boor for the seed's kind, else the NURBS reference on the
// patch's span at the same local parameters.
ExactSurface referenceSurface(const ControlNet& net);

// Open nets (a direction clamped): the mesh's boundary as its edges say.
// mesh.boundary: every edge used by one or two faces, never twice the same
// way (one consistent winding), V - E + F and the boundary loops those of an
// annulus (open one way: 0 and 2) or a disc (both: 1 and 1), and every
// vertex of a boundary edge at a parameter on the domain's boundary, within
// 1e-6 of the extent of the reference's point there. mesh.orientation: every
// vertex normal within 90 degrees of the winding of the faces around it.
CheckResult checkOpenBoundary(const ControlNet& net, const AdaptiveTessellation& tessellation);
CheckResult checkOpenOrientation(const AdaptiveTessellation& tessellation);

struct AdaptiveReport {
    int rows = 0, cols = 0;
    double tolerance = 0.0;
    int minLevel = 0, maxLevel = 0;
    std::size_t triangles = 0, vertices = 0;
    int raisedBySampling = 0;
    std::size_t boundedTriangles = 0;  // at the bound's levels, before the sampled lowering
    std::string guarantee;             // what the levels guarantee (sampledGuarantee)
    Deviation deviation;         // against the reference, at the check's own samples (checkDeviation)
    int uniformLevel = 0;        // coarsest uniform N meeting the tolerance (0: none up to the cap)
    std::size_t uniformTriangles = 0;
    LevelRequest uniformGrid;    // coarsest uniform N_u x N_v meeting it ({0, 0}: none)
    std::size_t uniformGridTriangles = 0;
    std::vector<CheckResult> checks;  // deviation, mesh.closed, mesh.orientation

    bool passed() const;
};

// The check's own samples, apart from the chooser's: each triangle of the
// mesh (a quad on both diagonals) at its barycentric points (i, j, k) / 13,
// corners left out (the vertices), against the reference's evaluatePosition.
// 13 is prime to the chooser's density 12 (engine's sampledDensity), so none
// of these 102 points a triangle is one the chooser measured (i / 13 = a / 12
// only at 0 and 1): on each triangle they lie between its 91, closer
// together, and a chooser
// that sampled too little, or measured against a wrong surface, is caught.
inline constexpr int checkSampleDensity = 13;
static_assert(std::gcd(checkSampleDensity, sampledDensity) == 1, "the check samples where the chooser did not");

// The adaptive mesh's largest deviation from the reference at the check's samples.
Deviation checkDeviation(const ControlNet& net, const AdaptiveTessellation& tessellation);

// The same samples on one triangle of any mesh (donut-bench's OpenCASCADE
// mesh too): corners p at parameters uv of some plane, each sample's
// parameter mapped by `locate` to its patch and local (u, v), where `exact`
// gives the surface. Adds to out's samples, worst (and where) and perPatch
// (sized for the net's patches, patch row * patchCols + col).
using LocateParameter = std::function<std::pair<PatchId, glm::dvec2>(glm::dvec2)>;
void addTriangleDeviation(const std::array<glm::dvec3, 3>& p, const std::array<glm::dvec2, 3>& uv,
                          const LocateParameter& locate, const ExactSurface& exact, int patchCols, Deviation& out);

AdaptiveReport buildAdaptiveReport(const ControlNet& net, double tolerance);
std::string formatAdaptiveTable(const AdaptiveReport& report);
std::string formatAdaptiveJson(const AdaptiveReport& report);

// Prints the report; 0 when every check passed, else 1 after naming the failed ones.
int runAdaptiveCheck(const ControlNet& net, double tolerance, bool json, std::ostream& out);

}  // namespace donut::reference
