#pragma once
// The curvature bounds of adaptive_levels.h for a patch of any net
// (non-uniform knots, clamped ends, weights), from its span bases
// (spanBasis, engine/surface/spline_direction.h) in the patch's local
// parameters. docs/adaptive.md derives them:
//
// - non-rational: each derivative of the patch is a tensor polynomial whose
//   Bernstein (Bezier) coefficients are combinations of the 4 x 4 control
//   points with the span basis's derivatives' Bernstein coefficients; the
//   Bernstein basis is non-negative and sums to 1, so |p_uu| and every other
//   derivative is at most its largest coefficient's length (the Bezier hull);
// - rational (S = A / W): the same hulls bound A's and W's derivatives and
//   W from below, and the quotient rule's terms
//   (S_uu = (A_uu - 2 W_u S_u - W_uu S) / W, ...) bound S's, with S measured
//   from the points' centroid (S lies in their hull). Sound for the whole
//   patch. The local squares take the exact quotient's second derivatives
//   at their centres plus half their side times the third derivatives'
//   bounds, from A = W S differentiated three times (Leibniz) the same way.
// The seed's kind keeps adaptive_levels.cpp's second differences.
#include "engine/adaptive/adaptive_levels.h"

namespace donut {

PatchCurvature spanPatchCurvature(const ControlNet& net, PatchId patch);
LocalCurvature spanLocalCurvature(const ControlNet& net, PatchId patch);

}  // namespace donut
