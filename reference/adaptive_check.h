#pragma once
// `donut check --deflection D`: the adaptive mesh for tolerance D against the
// independent Cox-de Boor reference (bspline_reference.h): the deviation of
// sampled points from the surface, closed and manifold, oriented outward;
// with the level range, the triangle count and that of the coarsest uniform
// level meeting the same D (docs/adaptive.md).
#include "mesh_checks.h"

#include "engine/adaptive_mesh.h"

#include <ostream>
#include <string>

namespace donut::reference {

// Exact surface points from the reference, for the engine's samplers.
ExactSurface referenceSurface(const ControlNet& net);

struct AdaptiveReport {
    int rows = 0, cols = 0;
    double tolerance = 0.0;
    int minLevel = 0, maxLevel = 0;
    std::size_t triangles = 0, vertices = 0;
    int raisedBySampling = 0;
    std::size_t boundedTriangles = 0;  // at the bound's levels, before the sampled lowering
    std::string guarantee;             // what the levels guarantee (sampledGuarantee)
    Deviation deviation;         // against the reference, at the check's own density
    int uniformLevel = 0;        // coarsest uniform N meeting the tolerance (0: none up to the cap)
    std::size_t uniformTriangles = 0;
    LevelRequest uniformGrid;    // coarsest uniform N_u x N_v meeting it ({0, 0}: none)
    std::size_t uniformGridTriangles = 0;
    std::vector<CheckResult> checks;  // deviation, mesh.closed, mesh.orientation

    bool passed() const;
};

// Density of the check's samples per triangle edge (the choice samples at
// engine's sampledDensity, a multiple of it: these points are among those).
inline constexpr int checkSampleDensity = 6;

AdaptiveReport buildAdaptiveReport(const ControlNet& net, double tolerance);
std::string formatAdaptiveTable(const AdaptiveReport& report);
std::string formatAdaptiveJson(const AdaptiveReport& report);

// Prints the report; 0 when every check passed, else 1 after naming the failed ones.
int runAdaptiveCheck(const ControlNet& net, double tolerance, bool json, std::ostream& out);

}  // namespace donut::reference
