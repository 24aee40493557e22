#pragma once
// `donut check --curvature` (issue 37 item 5): the GPU's Gaussian and mean
// curvature (passes/analysis_pass.h, per vertex of the production grid)
// against the independent NURBS reference's (reference/nurbs_reference.h:
// its own exact second derivatives, and the K and H formulas below, written
// apart from engine/surface/curvature.h), and Gauss-Bonnet on a closed
// surface:
//   curvature.gaussian, curvature.mean: the worst |GPU - reference| over the
//     grid's vertices at a sine of at least comparedSine, relative to the
//     largest |K| (|H|) there, and where (patch, u, v); pass within
//     curvatureRelativeLimit;
//   curvature.gauss_bonnet: the integral of K dA by Gauss-Legendre quadrature
//     of the reference over every non-empty span, against 2 pi chi on a
//     closed surface without a crease, within a tolerance derived from the
//     quadrature itself (curvatureIntegral); an open surface's is reported
//     and not judged (Gauss-Bonnet needs its boundary's geodesic curvature).
// Signs as curvature.h's: n = t_u x t_v / |t_u x t_v|, L = S_uu . n, ...
#include "reference/mesh_checks.h"
#include "reference/nurbs_reference.h"

#include "engine/surface/control_net.h"

#include <glm/vec4.hpp>

#include <functional>
#include <ostream>
#include <vector>

namespace donut::reference {

// Issue 37's bound on K and H, relative to the largest |K|, |H| on the surface.
inline constexpr double curvatureRelativeLimit = 1e-4;
// The reference has no K, H where sin(t_u, t_v) = |t_u x t_v| / max(|t_u|,
// |t_v|)^2 is below referenceSingularSine (a vanishing tangent, a pole: double
// resolves the rest).
inline constexpr double referenceSingularSine = 1e-12;
// The GPU's are compared only where that sine is at least comparedSine: float's
// K and H are good to about 5e-7 / sine (a random rational net: 5e-4 at a
// sine of 1e-3, where |H| was 1.6e6), so issue 37's 1e-4 holds from about
// here. The points below it, and those the GPU calls singular, are counted.
inline constexpr double comparedSine = 1e-2;
// The GPU calls a point singular at a sine of 1e-5 (curvature.glsl): at 100
// times that the point is regular, and calling it singular fails the check.
inline constexpr double wronglySingularSine = 1e-3;

struct ReferenceCurvature {
    bool singular = true;  // sine below referenceSingularSine: no K, H (0)
    double sine = 0.0;     // |t_u x t_v| / max(|t_u|, |t_v|)^2
    double gaussian = 0.0, mean = 0.0;
};

// K and H from the reference's derivatives by the determinant form of the
// second fundamental form: with D = |t_u x t_v|, L' = det(S_uu, t_u, t_v) =
// L D (and M', N'), K = (L'N' - M'^2) / D^4, H = (E N' - 2 F M' + G L') / (2 D^3).
ReferenceCurvature referenceCurvature(const NurbsPoint& p);

// Per grid vertex (K, H, k1, 1 where singular else 0), in netGrid's layout:
// AnalysisPass::readBack(), or any other evaluator.
using CurvatureSource = std::function<std::vector<glm::vec4>(const ControlNet&, int level)>;

// curvature.gaussian and curvature.mean of `values` (the net's grid at `level`).
std::vector<CheckResult> checkCurvaturePointwise(const ControlNet& net, int level, const std::vector<glm::vec4>& values);

struct CurvatureIntegral {
    double value = 0.0;      // with nodesPerSpan nodes each way on every span
    double finer = 0.0;      // with 2 nodesPerSpan
    double tolerance = 0.0;  // |value - finer| + the rounding bound of the sum
    double absolute = 0.0;   // the integral of |K| dA
    int nodesPerSpan = 0;
};

// The integral of K dA over every non-empty span by Gauss-Legendre quadrature
// (nurbs_checks.h's gaussLegendre). The tolerance: the integrand
// K |t_u x t_v| is analytic on each span away from singular points, so the
// rule's error falls geometrically with the nodes and |I_2n - I| is far below
// |I_n - I|; then |I_n - I| <= |I_n - I_2n| + |I_2n - I| is bounded by
// |I_n - I_2n| plus the rounding of the double sums, m eps sum |K| dA for m
// terms. Never float: both sums are double.
CurvatureIntegral curvatureIntegral(const NurbsNet& net, int nodesPerSpan = 16);

// The largest angle (degrees) between the reference's normals on the two
// sides of an interior knot line or welded seam, 0 when the surface is G1
// everywhere (a crease otherwise).
double largestCreaseDegrees(const ControlNet& net);

// curvature.gauss_bonnet.
CheckResult checkGaussBonnet(const ControlNet& net);

// The curvature report of `net` at `level` with `source`'s values, printed as
// the check's table or JSON; 0 when it passed, else 1.
int runCurvatureCheck(const ControlNet& net, int level, const CurvatureSource& source, bool json, std::ostream& out);

}  // namespace donut::reference
