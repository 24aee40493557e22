#include "engine/surface/net_refine.h"

#include "engine/base/error.h"
#include "engine/base/worst_error.h"
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/knot_insertion.h"
#include "engine/surface/nurbs_evaluator.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace donut {

namespace {

// One periodic curve of R points -> 2R points (the formulas in the header).
void refineCurve(const std::vector<glm::dvec3>& p, std::vector<glm::dvec3>& q) {
    const std::size_t n = p.size();
    q.resize(2 * n);
    for (std::size_t j = 0; j < n; ++j) {
        const glm::dvec3 &a = p[j], &b = p[(j + 1) % n], &c = p[(j + 2) % n];
        q[2 * j] = (a + b) * 0.5;
        q[2 * j + 1] = (a + 6.0 * b + c) * 0.125;
    }
}

// The parameter of a refined patch for one of the coarse net: the patch
// index and its fraction, doubled.
std::pair<int, double> refinedParameter(int patch, double t) {
    const double s = 2.0 * t;
    const int half = s < 1.0 ? 0 : 1;
    return {2 * patch + half, s - half};
}

bool alongRows(RefineDirection direction) { return direction == RefineDirection::rows; }
const SplineDirection& along(const ControlNet& net, RefineDirection direction) {
    return alongRows(direction) ? net.uDirection() : net.vDirection();
}
int countAlong(const ControlNet& net, RefineDirection direction) {
    return alongRows(direction) ? net.rows() : net.cols();
}

// The non-empty span insertKnot puts `parameter` in (its own rule: wrapped
// into [t_0, t_S) when periodic, the last span starting at or below it).
int insertionSpan(const std::vector<double>& t, Closure closure, double parameter) {
    const double lo = t.front(), hi = t.back();
    double at = parameter;
    if (closure == Closure::periodic) {
        at = lo + std::fmod(std::fmod(parameter - lo, hi - lo) + (hi - lo), hi - lo);
        if (at >= hi) at = lo;
    }
    return int(std::upper_bound(t.begin(), t.end(), at) - t.begin()) - 1;
}

// Where old point k of n went when a knot went into span s (knot_insertion.cpp's
// layout): new point i is window point j (i + n + 1 for i <= s when periodic,
// else i); window j <= s copies old j, j >= s + 4 copies old j - 1, and
// s+1 .. s+3 blend old j - 1 and j. Old s+1 and s+2 (replaced) go to the
// blends at s+1 and s+3, the ones nearest them.
std::vector<int> insertionIndexMap(Closure closure, int n, int s) {
    std::vector<int> result(std::size_t(n), -1);
    const auto window = [&](int i) { return closure == Closure::periodic && i <= s ? i + n + 1 : i; };
    const auto wrap = [n](int k) { return ((k % n) + n) % n; };
    for (int i = 0; i <= n; ++i) {
        const int j = window(i);
        if (j <= s) result[std::size_t(wrap(j))] = i;
        else if (j >= s + 4) result[std::size_t(wrap(j - 1))] = i;
    }
    for (int i = 0; i <= n; ++i) {
        const int j = window(i);
        if (j == s + 1 && result[std::size_t(wrap(s + 1))] < 0) result[std::size_t(wrap(s + 1))] = i;
        if (j == s + 3 && result[std::size_t(wrap(s + 2))] < 0) result[std::size_t(wrap(s + 2))] = i;
    }
    return result;
}

// Every non-empty span of a net other than the seed's kind halved, one
// insertKnot each, the map composed along.
TrackedNet refineGeneral(const ControlNet& net, RefineDirection direction) {
    const SplineDirection& d = along(net, direction);
    const std::vector<double> t = breakpoints(d, countAlong(net, direction));
    TrackedNet result{net, {}};
    for (int k = 0; k < countAlong(net, direction); ++k) result.newIndex.push_back(k);
    for (int span : nonEmptySpans(d, countAlong(net, direction))) {
        TrackedNet step = insertKnotTracked(result.net, direction, 0.5 * (t[std::size_t(span)] + t[std::size_t(span + 1)]));
        for (int& k : result.newIndex) k = step.newIndex[std::size_t(k)];
        result.net = std::move(step.net);
    }
    return result;
}

// The surface at a global parameter pair (the general path's difference).
glm::dvec3 surfaceAtParameters(const ControlNet& net, const NetBases& bases, double tu, double tv) {
    const auto [row, u] = patchAtParameter(net, RefineDirection::rows, tu);
    const auto [col, v] = patchAtParameter(net, RefineDirection::cols, tv);
    return evaluateNurbs(net, bases, {row, col}, u, v).position;
}

double generalDifference(const ControlNet& coarse, const ControlNet& fine, int n) {
    const NetBases coarseBases(coarse), fineBases(fine);
    WorstError largest;
    for (int patch = 0; patch < coarse.patchCount(); ++patch) {
        const PatchId id = coarse.patch(patch);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const double u = double(i) / n, v = double(j) / n;
                const glm::dvec3 a = evaluateNurbs(coarse, coarseBases, id, u, v).position;
                const double tu = globalParameter(coarse, RefineDirection::rows, id.row, u);
                const double tv = globalParameter(coarse, RefineDirection::cols, id.col, v);
                largest.add(glm::length(a - surfaceAtParameters(fine, fineBases, tu, tv)));
            }
    }
    return largest.value();
}

}  // namespace

const char* toString(RefineDirection direction) { return direction == RefineDirection::rows ? "rows" : "columns"; }

std::string refinementRefusal(const ControlNet& net, RefineDirection direction) {
    const int count = countAlong(net, direction);
    if (net.uniformPeriodic()) {
        if (2 * count <= ControlNet::maxSize) return {};
        return fmt::format("refining the {} would make {} x 2 = {} of them, past the largest net size, {}",
                           toString(direction), count, 2 * count, ControlNet::maxSize);
    }
    // Midpoints of non-empty spans are new knots: only the size can refuse.
    const int spans = int(nonEmptySpans(along(net, direction), count).size());
    if (count + spans <= ControlNet::maxSize) return {};
    return fmt::format("refining the {} would make {} + {} (one a span) = {} of them, past the largest net size, {}",
                       toString(direction), count, spans, count + spans, ControlNet::maxSize);
}

ControlNet refineNet(const ControlNet& net, RefineDirection direction) {
    if (auto why = refinementRefusal(net, direction); !why.empty()) throw Error("refine: " + why);
    if (!net.uniformPeriodic()) return refineGeneral(net, direction).net;
    const bool rows = direction == RefineDirection::rows;
    const int outer = rows ? net.cols() : net.rows(), inner = rows ? net.rows() : net.cols();
    const int newRows = rows ? 2 * net.rows() : net.rows(), newCols = rows ? net.cols() : 2 * net.cols();
    std::vector<glm::vec3> points(std::size_t(newRows) * std::size_t(newCols));
    std::vector<glm::dvec3> curve(static_cast<std::size_t>(inner)), refined;
    for (int o = 0; o < outer; ++o) {
        for (int k = 0; k < inner; ++k) curve[std::size_t(k)] = glm::dvec3(rows ? net.at(k, o) : net.at(o, k));
        refineCurve(curve, refined);
        for (int k = 0; k < 2 * inner; ++k) {
            const int r = rows ? k : o, c = rows ? o : k;
            points[std::size_t(r) * std::size_t(newCols) + std::size_t(c)] = glm::vec3(refined[std::size_t(k)]);
        }
    }
    return ControlNet(newRows, newCols, std::move(points));
}

TrackedNet refineNetTracked(const ControlNet& net, RefineDirection direction) {
    if (!net.uniformPeriodic()) {
        if (auto why = refinementRefusal(net, direction); !why.empty()) throw Error("refine: " + why);
        return refineGeneral(net, direction);
    }
    TrackedNet result{refineNet(net, direction), {}};
    const int count = countAlong(net, direction);
    for (int k = 0; k < count; ++k) result.newIndex.push_back((2 * k - 1 + 2 * count) % (2 * count));
    return result;
}

TrackedNet insertKnotTracked(const ControlNet& net, RefineDirection direction, double parameter) {
    TrackedNet result{insertKnot(net, direction, parameter), {}};
    const SplineDirection& d = along(net, direction);
    const int n = countAlong(net, direction);
    result.newIndex = insertionIndexMap(d.closure, n, insertionSpan(breakpoints(d, n), d.closure, parameter));
    return result;
}

double globalParameter(const ControlNet& net, RefineDirection direction, int patch, double local) {
    const std::vector<double> t = breakpoints(along(net, direction), countAlong(net, direction));
    const int span = alongRows(direction) ? net.patchRowSpan(patch) : net.patchColSpan(patch);
    return t[std::size_t(span)] + local * (t[std::size_t(span + 1)] - t[std::size_t(span)]);
}

std::pair<int, double> patchAtParameter(const ControlNet& net, RefineDirection direction, double t) {
    const SplineDirection& d = along(net, direction);
    const std::vector<double> knots = breakpoints(d, countAlong(net, direction));
    const double lo = knots.front(), hi = knots.back();
    if (d.closure == Closure::periodic) t = lo + std::fmod(std::fmod(t - lo, hi - lo) + (hi - lo), hi - lo);
    t = std::clamp(t, lo, hi);
    const int patches = alongRows(direction) ? net.patchRows() : net.patchCols();
    // The last patch whose span starts at or below t (the last one at t_S).
    int patch = 0;
    for (int p = 0; p < patches; ++p) {
        const int span = alongRows(direction) ? net.patchRowSpan(p) : net.patchColSpan(p);
        if (knots[std::size_t(span)] <= t) patch = p;
    }
    const int span = alongRows(direction) ? net.patchRowSpan(patch) : net.patchColSpan(patch);
    const double a = knots[std::size_t(span)], b = knots[std::size_t(span + 1)];
    return {patch, std::clamp((t - a) / (b - a), 0.0, 1.0)};
}

double refinementDifference(const ControlNet& coarse, const ControlNet& fine, RefineDirection direction,
                            int samplesPerPatch) {
    const int n = std::max(samplesPerPatch, 1);
    if (!coarse.uniformPeriodic() || !fine.uniformPeriodic()) return generalDifference(coarse, fine, n);
    const bool rows = direction == RefineDirection::rows;
    WorstError largest;
    for (int patch = 0; patch < coarse.patchCount(); ++patch) {
        const PatchId id = coarse.patch(patch);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const double u = double(i) / n, v = double(j) / n;
                const auto [fr, fu] = rows ? refinedParameter(id.row, u) : std::pair{id.row, u};
                const auto [fc, fv] = rows ? std::pair{id.col, v} : refinedParameter(id.col, v);
                const glm::dvec3 a = evaluateSurface(coarse, id, u, v).position;
                const glm::dvec3 b = evaluateSurface(fine, {fr, fc}, fu, fv).position;
                largest.add(glm::length(a - b));
            }
    }
    return largest.value();
}

}  // namespace donut
