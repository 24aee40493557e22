#include "engine/surface/spline_direction.h"

#include "engine/base/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace donut {

int spanCount(Closure closure, int points) { return closure == Closure::periodic ? points : points - 3; }

std::vector<double> breakpoints(const SplineDirection& direction, int points) {
    if (!direction.knots.empty()) return direction.knots;
    std::vector<double> t(std::size_t(spanCount(direction.closure, points) + 1));
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = double(k);
    return t;
}

namespace {

const char* closureName(Closure closure) { return closure == Closure::periodic ? "periodic" : "clamped"; }

// The longest run of equal knots, and where it starts; in a periodic
// direction the runs at both ends are one (t_S is t_0 a period on).
struct Run {
    int length = 0;
    int start = 0;
};
Run longestInteriorRun(const std::vector<double>& t, Closure closure) {
    const int last = int(t.size()) - 1;
    Run longest;
    for (int i = 0; i <= last;) {
        int j = i;
        while (j < last && t[std::size_t(j + 1)] == t[std::size_t(i)]) ++j;
        int length = j - i + 1;
        if (closure == Closure::periodic && i == 0) {
            int end = last;
            while (end > j && t[std::size_t(end - 1)] == t[std::size_t(last)]) --end;
            if (end > j) length += last - end;  // t_end .. t_S, less t_S itself (it is t_0)
        }
        const bool endOfClamped = closure == Closure::clamped && (i == 0 || j == last);
        if (!endOfClamped && length > longest.length) longest = {length, i};
        i = j + 1;
    }
    return longest;
}

}  // namespace

std::string checkDirection(const SplineDirection& direction, int points) {
    const int spans = spanCount(direction.closure, points);
    if (spans < 1)
        return fmt::format("a {} direction needs at least 4 points, it has {}", closureName(direction.closure), points);
    const auto& t = direction.knots;
    if (t.empty()) return {};
    if (int(t.size()) != spans + 1)
        return fmt::format("has {} knots; a {} direction of {} points has {} spans, so it needs {} (one per span end)",
                           t.size(), closureName(direction.closure), points, spans, spans + 1);
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (!std::isfinite(t[k])) return fmt::format("knots[{}] is not a finite number", k);
        if (std::abs(t[k]) > maxKnotMagnitude)
            return fmt::format("knots[{}] = {:g} is beyond +-{:g}, the largest knot (docs/nets.md)", k, t[k],
                               maxKnotMagnitude);
        if (k > 0 && t[k] < t[k - 1])
            return fmt::format("knots[{}] = {:g} is below knots[{}] = {:g}: knots must not decrease", k, t[k], k - 1,
                               t[k - 1]);
    }
    if (t.back() == t.front())
        return fmt::format("all knots are {:g}: the domain is empty, so there is no surface", t.front());
    if (direction.closure == Closure::clamped && (t[0] == t[1] || t[t.size() - 1] == t[t.size() - 2]))
        return fmt::format("knots[{}] repeats the end knot {:g}: a clamped end already has multiplicity 4",
                           t[0] == t[1] ? 1 : t.size() - 2, t[0] == t[1] ? t[0] : t.back());
    if (const Run run = longestInteriorRun(t, direction.closure); run.length > maxKnotMultiplicity)
        return fmt::format("knot {:g} (knots[{}]) has multiplicity {}{}: at most {} (a crease); more would cut the "
                           "surface apart",
                           t[std::size_t(run.start)], run.start, run.length,
                           direction.closure == Closure::periodic && run.start == 0 ? ", counted across the seam" : "",
                           maxKnotMultiplicity);
    return {};
}

bool uniformlySpaced(const SplineDirection& direction, int points) {
    const auto& t = direction.knots;
    if (t.empty()) return true;
    const double h = (t.back() - t.front()) / double(spanCount(direction.closure, points));
    for (std::size_t k = 1; k < t.size(); ++k)
        if (std::abs((t[k] - t[k - 1]) - h) > 1e-12 * h) return false;
    return true;
}

std::vector<int> nonEmptySpans(const SplineDirection& direction, int points) {
    const std::vector<double> t = breakpoints(direction, points);
    std::vector<int> spans;
    for (int s = 0; s + 1 < int(t.size()); ++s)
        if (t[std::size_t(s + 1)] > t[std::size_t(s)]) spans.push_back(s);
    return spans;
}

std::vector<double> patchDomainFractions(const SplineDirection& direction, int points) {
    const std::vector<double> t = breakpoints(direction, points);
    const std::vector<int> spans = nonEmptySpans(direction, points);
    const double length = t.back() - t.front();
    std::vector<double> fractions;
    fractions.reserve(spans.size() + 1);
    for (int s : spans) fractions.push_back((t[std::size_t(s)] - t.front()) / length);
    fractions.push_back(1.0);
    return fractions;
}

namespace {

using Poly = std::array<double, 4>;  // coefficients of 1, t, t^2, t^3

Poly times(const Poly& p, double c0, double c1) {  // p * (c0 + c1 t), degree stays <= 3 here
    Poly r{};
    for (int m = 0; m < 4; ++m) {
        r[std::size_t(m)] += c0 * p[std::size_t(m)];
        if (m < 3) r[std::size_t(m + 1)] += c1 * p[std::size_t(m)];
    }
    return r;
}

Poly plus(const Poly& a, const Poly& b) {
    Poly r{};
    for (std::size_t m = 0; m < 4; ++m) r[m] = a[m] + b[m];
    return r;
}

}  // namespace

double extendedKnot(const std::vector<double>& t, Closure closure, int k) {
    const int spans = int(t.size()) - 1;
    if (closure == Closure::clamped) return t[std::size_t(std::clamp(k, 0, spans))];
    const int wraps = (k >= 0 ? k : k - spans + 1) / spans;  // floor(k / spans)
    return t[std::size_t(k - wraps * spans)] + double(wraps) * (t.back() - t.front());
}

SpanBasis spanBasis(const SplineDirection& direction, int points, int span) {
    const std::vector<double> t = breakpoints(direction, points);
    const auto knot = [&](int k) { return extendedKnot(t, direction.closure, k); };
    const double start = knot(span), length = knot(span + 1) - start;
    if (!(length > 0.0)) throw Error(fmt::format("span {} is empty: it has no basis", span));
    // The NURBS Book's BasisFuns (A2.2) with x = start + length * t: left[j] =
    // x - u_{k+1-j} and right[j] = u_{k+j} - x are linear in t, and the
    // denominators are knot differences that contain the span (never 0).
    std::array<Poly, 4> left{}, right{}, basis{};
    basis[0] = {1.0, 0.0, 0.0, 0.0};
    for (int j = 1; j <= 3; ++j) {
        left[std::size_t(j)] = {start - knot(span + 1 - j), length, 0.0, 0.0};
        right[std::size_t(j)] = {knot(span + j) - start, -length, 0.0, 0.0};
        Poly saved{};
        for (int r = 0; r < j; ++r) {
            const double denominator = knot(span + r + 1) - knot(span + 1 - j + r);
            const Poly term = times(basis[std::size_t(r)], 1.0 / denominator, 0.0);
            const Poly& rightLine = right[std::size_t(r + 1)];
            const Poly& leftLine = left[std::size_t(j - r)];
            basis[std::size_t(r)] = plus(saved, times(term, rightLine[0], rightLine[1]));
            saved = times(term, leftLine[0], leftLine[1]);
        }
        basis[std::size_t(j)] = saved;
    }
    SpanBasis result;
    for (std::size_t k = 0; k < 4; ++k) result.power[k] = basis[k];
    return result;
}

SpanWeights evaluateSpanBasis(const SpanBasis& basis, double t) {
    SpanWeights w;
    for (std::size_t k = 0; k < 4; ++k) {
        const auto& c = basis.power[k];
        w.value[k] = ((c[3] * t + c[2]) * t + c[1]) * t + c[0];
        w.first[k] = (3.0 * c[3] * t + 2.0 * c[2]) * t + c[1];
        w.second[k] = 6.0 * c[3] * t + 2.0 * c[2];
    }
    return w;
}

glm::mat4 bezierBasisMatrix(const SpanBasis& basis) {
    constexpr double toBezier[4][4] = {{1, 0, 0, 0}, {1, 1.0 / 3, 0, 0}, {1, 2.0 / 3, 1.0 / 3, 0}, {1, 1, 1, 1}};
    glm::mat4 m(0.0f);
    for (int bezier = 0; bezier < 4; ++bezier)
        for (int k = 0; k < 4; ++k) {
            double sum = 0.0;
            for (int p = 0; p < 4; ++p) sum += toBezier[bezier][p] * basis.power[std::size_t(k)][std::size_t(p)];
            m[bezier][k] = float(sum);
        }
    return m;
}

}  // namespace donut
