#include "engine/adaptive/adaptive_levels.h"

#include "engine/adaptive/span_curvature.h"
#include "engine/base/error.h"
#include "engine/surface/basis.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace donut {

namespace {

glm::dvec3 point(const ControlNet& net, PatchId patch, int i, int j) {
    return glm::dvec3(net.at(patch.row + i, patch.col + j));
}

// (a + c) - 2 b: the same bits when a and c swap.
double secondDifference(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return glm::length((a + c) - 2.0 * b);
}

}  // namespace

PatchCurvature patchCurvature(const ControlNet& net, PatchId patch) {
    if (!net.uniformPeriodic()) return spanPatchCurvature(net, patch);  // any knots, ends, weights
    PatchCurvature m;
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 2; ++b) {
            m.uu = std::max(m.uu, secondDifference(point(net, patch, b, a), point(net, patch, b + 1, a),
                                                   point(net, patch, b + 2, a)));
            m.vv = std::max(m.vv, secondDifference(point(net, patch, a, b), point(net, patch, a, b + 1),
                                                   point(net, patch, a, b + 2)));
        }
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            // (c00 + c11) - (c10 + c01): mirrored patches negate it exactly.
            const glm::dvec3 mixed = (point(net, patch, i, j) + point(net, patch, i + 1, j + 1)) -
                                     (point(net, patch, i + 1, j) + point(net, patch, i, j + 1));
            m.uv = std::max(m.uv, glm::length(mixed));
        }
    return m;
}

namespace {

// Bounds of the third derivatives: p_uuu is a convex combination of the
// third differences along u, p_uuv of the second differences along u of the
// first along v, and so on.
struct ThirdDerivatives {
    double uuu = 0.0, uuv = 0.0, uvv = 0.0, vvv = 0.0;
};

ThirdDerivatives thirdDerivatives(const ControlNet& net, PatchId patch) {
    ThirdDerivatives t;
    const auto c = [&](int i, int j) { return point(net, patch, i, j); };
    for (int a = 0; a < 4; ++a) {
        t.uuu = std::max(t.uuu, glm::length((c(3, a) - c(0, a)) - 3.0 * (c(2, a) - c(1, a))));
        t.vvv = std::max(t.vvv, glm::length((c(a, 3) - c(a, 0)) - 3.0 * (c(a, 2) - c(a, 1))));
    }
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) {
            const auto uu = [&](int col) { return (c(i, col) + c(i + 2, col)) - 2.0 * c(i + 1, col); };
            const auto vv = [&](int row) { return (c(row, i) + c(row, i + 2)) - 2.0 * c(row, i + 1); };
            t.uuv = std::max(t.uuv, glm::length(uu(j + 1) - uu(j)));
            t.uvv = std::max(t.uvv, glm::length(vv(j + 1) - vv(j)));
        }
    return t;
}

}  // namespace

LocalCurvature localCurvature(const ControlNet& net, PatchId patch) {
    if (!net.uniformPeriodic()) return spanLocalCurvature(net, patch);
    LocalCurvature out;
    out.patch = patchCurvature(net, patch);
    const ThirdDerivatives t = thirdDerivatives(net, patch);
    std::array<std::array<glm::dvec3, 4>, 4> c;  // gathered once: the cells below read them 64 times
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) c[std::size_t(i)][std::size_t(j)] = point(net, patch, i, j);
    const double half = 0.5 / localCells;
    for (int a = 0; a < localCells; ++a) {
        const double u = (a + 0.5) / localCells;
        const auto bu = cubicBSplineBasis(u), du = cubicBSplineDerivative(u), ddu = cubicBSplineSecondDerivative(u);
        for (int b = 0; b < localCells; ++b) {
            const double v = (b + 0.5) / localCells;
            const auto bv = cubicBSplineBasis(v), dv = cubicBSplineDerivative(v), ddv = cubicBSplineSecondDerivative(v);
            glm::dvec3 uu(0.0), uv(0.0), vv(0.0);
            for (std::size_t i = 0; i < 4; ++i)
                for (std::size_t j = 0; j < 4; ++j) {
                    uu += ddu[i] * bv[j] * c[i][j];
                    uv += du[i] * dv[j] * c[i][j];
                    vv += bu[i] * ddv[j] * c[i][j];
                }
            out.cells.push_back({std::min(out.patch.uu, glm::length(uu) + half * (t.uuu + t.uuv)),
                                 std::min(out.patch.uv, glm::length(uv) + half * (t.uuv + t.uvv)),
                                 std::min(out.patch.vv, glm::length(vv) + half * (t.uvv + t.vvv))});
        }
    }
    return out;
}

double LocalCurvature::squareBound(int a, int b) const {
    const PatchCurvature& m = cells[std::size_t(a * localCells + b)];
    return m.uu + 2.0 * m.uv + m.vv;
}

PatchCurvature LocalCurvature::largestTerms() const {
    PatchCurvature largest;
    for (const PatchCurvature& m : cells)
        largest = {std::max(largest.uu, m.uu), std::max(largest.uv, m.uv), std::max(largest.vv, m.vv)};
    return largest;
}

int AdaptiveLevels::sideLevel(int patch, int side) const {
    const int r = patch / cols, c = patch % cols;
    switch (side) {
        case 0: return edgeU[std::size_t(patch)];
        case 1: return openU && r + 1 == rows ? closingU[std::size_t(c)] : edgeU[std::size_t(patchIndex(r + 1, c))];
        case 2: return edgeV[std::size_t(patch)];
        default: return openV && c + 1 == cols ? closingV[std::size_t(r)] : edgeV[std::size_t(patchIndex(r, c + 1))];
    }
}

int AdaptiveLevels::alongSide(int patch, int side) const {
    return (side <= 1 ? interiorV : interiorU)[std::size_t(patch)];
}

int AdaptiveLevels::minLevel() const {
    int level = interiorU.empty() ? 0 : interiorU.front();
    for (const auto* values : {&interiorU, &interiorV, &edgeU, &edgeV, &closingU, &closingV})
        for (const int n : *values) level = std::min(level, n);
    return level;
}

int AdaptiveLevels::maxLevel() const {
    int level = 0;
    for (const auto* values : {&interiorU, &interiorV, &edgeU, &edgeV, &closingU, &closingV})
        for (const int n : *values) level = std::max(level, n);
    return level;
}

AdaptiveLevels levelsFromRequests(int rows, int cols, const std::vector<LevelRequest>& requested) {
    return levelsFromRequests(rows, cols, requested, false, false);
}

AdaptiveLevels levelsFromRequests(const ControlNet& net, const std::vector<LevelRequest>& requested) {
    return levelsFromRequests(net.patchRows(), net.patchCols(), requested,
                              net.uDirection().closure == Closure::clamped, net.vDirection().closure == Closure::clamped);
}

AdaptiveLevels levelsFromRequests(int rows, int cols, const std::vector<LevelRequest>& requested, bool openU,
                                  bool openV) {
    if (rows < 1 || cols < 1 || requested.size() != std::size_t(rows) * std::size_t(cols))
        throw Error(fmt::format("adaptive levels: {} requests for a {} x {} net", requested.size(), rows, cols));
    for (std::size_t p = 0; p < requested.size(); ++p)
        if (requested[p].u < 2 || requested[p].v < 2)
            throw Error(fmt::format("adaptive levels: patch {} requests levels {} x {} (minimum 2)", p,
                                    requested[p].u, requested[p].v));
    AdaptiveLevels levels{rows, cols, {}, {}, {}, {}, openU, openV, {}, {}};
    const std::size_t count = requested.size();
    levels.interiorU.resize(count);
    levels.interiorV.resize(count);
    levels.edgeU.resize(count);
    levels.edgeV.resize(count);
    const auto at = [&](int r, int c) { return requested[std::size_t(levels.patchIndex(r, c))]; };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::size_t p = std::size_t(levels.patchIndex(r, c));
            // The edge u = 0 runs along v: the finer of the two patches' v levels; v = 0 likewise in u.
            // An open direction's first edge is a boundary: the patch's own.
            levels.edgeU[p] = openU && r == 0 ? requested[p].v : std::max(requested[p].v, at(r - 1, c).v);
            levels.edgeV[p] = openV && c == 0 ? requested[p].u : std::max(requested[p].u, at(r, c - 1).u);
        }
    // The last patch's far edge of an open direction: a boundary, the patch's own.
    if (openU)
        for (int c = 0; c < cols; ++c) levels.closingU.push_back(at(rows - 1, c).v);
    if (openV)
        for (int r = 0; r < rows; ++r) levels.closingV.push_back(at(r, cols - 1).u);
    // The interior is the request: a request of 2 is one cell that way, a band
    // whatever its ends (adaptive_topology.h).
    for (int p = 0; p < levels.patchCount(); ++p) {
        levels.interiorU[std::size_t(p)] = requested[std::size_t(p)].u;
        levels.interiorV[std::size_t(p)] = requested[std::size_t(p)].v;
    }
    return levels;
}

AdaptiveLevels levelsFromRequests(int rows, int cols, const std::vector<int>& requested) {
    std::vector<LevelRequest> both;
    for (const int n : requested) both.push_back({n, n});
    return levelsFromRequests(rows, cols, both);
}

namespace {

// The widest h_v with h_u^2 Muu + 2 h_u h_v Muv + h_v^2 Mvv <= budget (infinite when unbounded, 0 when none).
double widestCellV(const PatchCurvature& m, double hu, double budget) {
    const double rest = budget - m.uu * hu * hu;
    if (rest < 0.0) return 0.0;
    if (m.vv > 0.0) return (std::sqrt(m.uv * m.uv * hu * hu + m.vv * rest) - m.uv * hu) / m.vv;
    if (m.uv > 0.0) return rest / (2.0 * m.uv * hu);
    return std::numeric_limits<double>::infinity();
}

// Squares an interval of a `spans`-th of the patch can touch (ceil(8 / spans) + 1), at most all of them.
int squaresTouched(int spans) { return std::min(localCells, (localCells + spans - 1) / spans + 1); }

// Each term at its largest over every w_u x w_v window of a patch's squares, computed once per window size.
class WindowBounds {
public:
    explicit WindowBounds(const LocalCurvature& curvature) : curvature_(curvature) {}

    const std::vector<PatchCurvature>& of(int wu, int wv) {
        std::vector<PatchCurvature>& windows = cache_[std::size_t((wu - 1) * localCells + wv - 1)];
        if (!windows.empty()) return windows;
        for (int a = 0; a + wu <= localCells; ++a)
            for (int b = 0; b + wv <= localCells; ++b) {
                PatchCurvature m;
                for (int x = a; x < a + wu; ++x)
                    for (int y = b; y < b + wv; ++y) {
                        const PatchCurvature& square = curvature_.cells[std::size_t(x * localCells + y)];
                        m = {std::max(m.uu, square.uu), std::max(m.uv, square.uv), std::max(m.vv, square.vv)};
                    }
                windows.push_back(m);
            }
        return windows;
    }

private:
    const LocalCurvature& curvature_;
    std::array<std::vector<PatchCurvature>, std::size_t(localCells * localCells)> cache_;
};

bool meetsEvery(const std::vector<PatchCurvature>& bounds, double hu, double hv, double budget) {
    for (const PatchCurvature& m : bounds)
        if (m.uu * hu * hu + 2.0 * m.uv * hu * hv + m.vv * hv * hv > budget) return false;
    return true;
}

// The search both overloads run: spans in u from 1 up; for each the fewest
// spans in v that every bound allows on its own (a quadratic), raised while
// `enough(spansU, spansV, budget)` says no. The v spans only fall as the u spans
// grow, so the search stops once more u spans cannot pay.
template <class Enough>
LevelRequest fewestCells(const std::vector<PatchCurvature>& bounds, double tolerance, int maxLevel, const Enough& enough) {
    const double budget = 8.0 * tolerance;
    LevelRequest best{0, 0};
    double bestCells = std::numeric_limits<double>::infinity();
    for (int spansU = 1; spansU < maxLevel; ++spansU) {
        const double hu = 1.0 / spansU;
        double hv = std::numeric_limits<double>::infinity();
        for (const PatchCurvature& bound : bounds) hv = std::min(hv, widestCellV(bound, hu, budget));
        if (hv <= 0.0) continue;
        double spansV = std::max(1.0, std::ceil(1.0 / hv));
        while (spansV + 1.0 <= double(maxLevel) && !enough(spansU, int(spansV), budget)) ++spansV;
        if (spansV + 1.0 > double(maxLevel)) continue;
        const double cells = double(spansU) * spansV;
        if (cells < bestCells) bestCells = cells, best = {spansU + 1, int(spansV) + 1};
        if (spansV == 1.0 || double(spansU) >= bestCells) break;
    }
    return best;
}

}  // namespace

LevelRequest tightestBoundedRequest(const LocalCurvature& curvature, double tolerance, int maxLevel) {
    // Each square on its own gives the fewest spans in v that could do (a window's terms are at least its
    // squares'); then more while a window of squares that a face of h_u x h_v can touch fails with each
    // term its largest there (a face may take Muu from one square and Mvv from another).
    WindowBounds windows(curvature);
    return fewestCells(curvature.cells, tolerance, maxLevel, [&](int spansU, int spansV, double budget) {
        return meetsEvery(windows.of(squaresTouched(spansU), squaresTouched(spansV)), 1.0 / spansU, 1.0 / spansV, budget);
    });
}

LevelRequest tightestBoundedRequest(const std::vector<PatchCurvature>& bounds, double tolerance, int maxLevel) {
    return fewestCells(bounds, tolerance, maxLevel, [](int, int, double) { return true; });
}

std::vector<LevelRequest> boundedRequests(const ControlNet& net, double tolerance, int maxLevel) {
    if (!std::isfinite(tolerance) || tolerance <= 0.0)
        throw Error(fmt::format("deflection {} is not a positive number", tolerance));
    std::vector<LevelRequest> requested;
    for (int p = 0; p < net.patchCount(); ++p) {
        // Every square's bound at once: the largest sum over the squares, not the sum of the largest
        // (on a torus p_uv peaks where p_uu and p_vv do not).
        const LevelRequest n = tightestBoundedRequest(localCurvature(net, net.patch(p)), tolerance, maxLevel);
        if (n.u == 0)
            throw Error(fmt::format("deflection {}: patch {} (row {}, col {}) needs a level above {}", tolerance, p,
                                    net.patch(p).row, net.patch(p).col, maxLevel));
        requested.push_back(n);
    }
    return requested;
}

}  // namespace donut
