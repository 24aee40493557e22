#pragma once
// One direction of a bicubic NURBS net: closed (periodic, the seed's kind) or
// clamped (open: the end rows are interpolated), and its knots.
//
// With n points in the direction, `knots` are the breakpoints
// t_0 <= t_1 <= ... <= t_S, S = n spans when periodic, n - 3 when clamped.
// Span s = [t_s, t_{s+1}] uses points s .. s+3 (mod n when periodic); a span
// of zero length (a repeated knot) has no surface and no patch. No knots
// means uniform (t_k = k): with both directions so and unit weights the net
// is the seed's uniform periodic B-spline. The textbook knot vector is
// u_j = t_{j-3}, extended with period t_n - t_0 (periodic) or by repeating
// the ends to multiplicity 4 (clamped). docs/nets.md gives the rules.
#include <glm/mat4x4.hpp>

#include <array>
#include <string>
#include <vector>

namespace donut {

enum class Closure { periodic, clamped };

struct SplineDirection {
    Closure closure = Closure::periodic;
    std::vector<double> knots;  // t_0 .. t_S; empty: uniform, t_k = k

    bool operator==(const SplineDirection&) const = default;
};

// A knot may repeat up to 3 times (a C0 crease); 4 would split the surface.
inline constexpr int maxKnotMultiplicity = 3;
// The largest |knot|: differences of knots stay exact enough in double to
// form the basis (docs/nets.md).
inline constexpr double maxKnotMagnitude = 1e12;

// S: n spans periodic, n - 3 clamped.
int spanCount(Closure closure, int points);
// t_0 .. t_S (the uniform ones when `knots` is empty). Assumes a direction
// checkDirection accepts.
std::vector<double> breakpoints(const SplineDirection& direction, int points);
// Why the direction cannot be one of a net with `points` points in it, e.g.
// "knots[3] = 1 is below knots[2] = 2: knots must not decrease" ("" when it
// can).
std::string checkDirection(const SplineDirection& direction, int points);

// Breakpoint t_k for any k, of breakpoints `t` (from breakpoints()): the
// periodic extension (t_{k+S} = t_k + period), or the clamped ends repeated.
double extendedKnot(const std::vector<double>& t, Closure closure, int k);

// Uniform spacing (no knots, or evenly spaced ones): the seed's basis serves.
bool uniformlySpaced(const SplineDirection& direction, int points);

// The spans of non-zero length, in order: the patches of this direction.
std::vector<int> nonEmptySpans(const SplineDirection& direction, int points);

// Where the patches of the direction lie in its knot domain [t_0, t_S], as
// fractions of it: patch p (the p-th non-empty span) covers fractions
// [f[p], f[p+1]]; f has one more entry than there are patches, f.front() = 0,
// f.back() = 1. Texture coordinates follow the knot domain with it (a patch of
// twice the knot length gets twice the texture); uniform knots give p / patches.
std::vector<double> patchDomainFractions(const SplineDirection& direction, int points);

// The four cubic B-splines that are non-zero on span s, as polynomials in the
// span's local parameter t in [0, 1] (t = (x - t_s) / (t_{s+1} - t_s)):
// N_k(t) = sum_m power[k][m] t^m, k = 0..3 for points s .. s+3. Derived by
// the Cox-de Boor recursion carried out on polynomials, so the seed's matrix
// comes out for uniform knots. Span s must be non-empty.
struct SpanBasis {
    std::array<std::array<double, 4>, 4> power{};
};
SpanBasis spanBasis(const SplineDirection& direction, int points, int span);

// The basis at t and its first and second derivatives in t.
struct SpanWeights {
    std::array<double, 4> value{};
    std::array<double, 4> first{};
    std::array<double, 4> second{};
};
SpanWeights evaluateSpanBasis(const SpanBasis& basis, double t);

// The span basis as the GPU kernels read it (evaluate_nurbs.comp,
// adaptive_evaluate.comp, analysis_evaluate.comp): column m is the cubic's
// Bezier point m in terms of the four B-spline coefficients,
// C[m][k] = sum_p T[m][p] power[k][p] with T the power-to-Bezier rows
// (b_0 = a_0, b_1 = a_0 + a_1/3, b_2 = a_0 + 2a_1/3 + a_2/3, b_3 = a_0 + ... + a_3),
// in double, then rounded. Non-negative: Bezier points of a span are convex
// combinations of its B-spline coefficients, so float keeps its relative precision.
glm::mat4 bezierBasisMatrix(const SpanBasis& basis);

}  // namespace donut
