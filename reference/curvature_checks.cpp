#include "reference/curvature_checks.h"

#include "reference/angles.h"
#include "reference/check_report.h"
#include "reference/nurbs_checks.h"

#include "engine/base/worst_error.h"
#include "engine/mesh/net_mesh.h"
#include "engine/surface/nurbs_grid.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace donut::reference {

namespace {

double det(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) { return glm::dot(a, glm::cross(b, c)); }

// The worst relative error of one quantity and where it was.
struct Worst {
    double error = 0.0, gpu = 0.0, reference = 0.0;
    int patchRow = 0, patchCol = 0;
    double u = 0.0, v = 0.0, sine = 0.0;
    void add(double e, double g, double r, int pr, int pc, double lu, double lv, double s) {
        if (!isWorseError(e, error)) return;
        *this = {e, g, r, pr, pc, lu, lv, s};
    }
};

CheckResult pointwiseResult(const char* name, const char* symbol, const Worst& w, double scale, int excluded,
                            int wronglySingular) {
    const bool passed = w.error <= curvatureRelativeLimit && wronglySingular == 0;
    return {name,
            passed,
            fmt::format("max |{0}_gpu - {0}_ref| {1:.3g} of the largest |{0}| {2:.4g} at patch ({3}, {4}) u {5:.4g} v "
                        "{6:.4g} (gpu {7:.6g}, reference {8:.6g}, sin(t_u, t_v) {9:.3g}), limit {10:.3g}; {11} points singular "
                        "or with a sine below {12:.3g} not compared, {13} called singular by the GPU where the reference is regular",
                        symbol, w.error, scale, w.patchRow, w.patchCol, w.u, w.v, w.gpu, w.reference, w.sine,
                        curvatureRelativeLimit, excluded, comparedSine, wronglySingular),
            {{"max_relative_error", w.error},
             {"scale", scale},
             {"limit", curvatureRelativeLimit},
             {"worst_patch_row", double(w.patchRow)},
             {"worst_patch_col", double(w.patchCol)},
             {"worst_u", w.u},
             {"worst_v", w.v},
             {"worst_sine", w.sine},
             {"not_compared", double(excluded)},
             {"wrongly_singular", double(wronglySingular)}}};
}

}  // namespace

ReferenceCurvature referenceCurvature(const NurbsPoint& p) {
    ReferenceCurvature c;
    const glm::dvec3 cross = glm::cross(p.du, p.dv);
    const double d = glm::length(cross);
    const double scale = std::max(glm::dot(p.du, p.du), glm::dot(p.dv, p.dv));
    c.sine = scale > 0.0 ? d / scale : 0.0;
    if (!std::isfinite(c.sine) || !(c.sine >= referenceSingularSine)) return c;
    c.singular = false;
    const double e = glm::dot(p.du, p.du), f = glm::dot(p.du, p.dv), g = glm::dot(p.dv, p.dv);
    const double l = det(p.duu, p.du, p.dv), m = det(p.duv, p.du, p.dv), n = det(p.dvv, p.du, p.dv);
    const double d2 = d * d;
    c.gaussian = (l * n - m * m) / (d2 * d2);
    c.mean = (e * n - 2.0 * f * m + g * l) / (2.0 * d2 * d);
    return c;
}

std::vector<CheckResult> checkCurvaturePointwise(const ControlNet& net, int level, const std::vector<glm::vec4>& values) {
    const NurbsNet ref = toNurbsNet(net);
    const Spans u = nonEmptySpans(ref.u, ref.rows), v = nonEmptySpans(ref.v, ref.cols);
    const SurfaceGrid g = netGrid(net, level);
    if (values.size() != g.vertexCount() || g.rows != int(u.index.size()) || g.cols != int(v.index.size())) {
        const std::string why = fmt::format("{} values for the net's {} grid vertices at N = {}", values.size(),
                                            g.vertexCount(), level);
        return {{"curvature.gaussian", false, why, {}}, {"curvature.mean", false, why, {}}};
    }
    struct Point {
        ReferenceCurvature exact;
        int r, c;
        double lu, lv;
    };
    std::vector<Point> points;
    points.reserve(values.size());
    double largestK = 0.0, largestH = 0.0, largestKappa = 0.0;
    for (int a = 0; a < g.ringCount(); ++a) {
        const auto [r, lu] = gridLineOwner(a, g.rows, g.span());
        for (int b = 0; b < g.tubeCount(); ++b) {
            const auto [c, lv] = gridLineOwner(b, g.cols, g.span());
            const ReferenceCurvature k =
                referenceCurvature(evaluateNurbsSpan(ref, u.index[std::size_t(r)], v.index[std::size_t(c)], lu, lv));
            points.push_back({k, r, c, lu, lv});
            if (!(k.sine >= comparedSine)) continue;
            largestK = std::max(largestK, std::abs(k.gaussian));
            largestH = std::max(largestH, std::abs(k.mean));
            // The larger principal curvature's size, |H| + sqrt(H^2 - K).
            largestKappa = std::max(largestKappa, std::abs(k.mean) + std::sqrt(std::max(0.0, k.mean * k.mean - k.gaussian)));
        }
    }
    // A developable surface (K = 0: a cylinder) takes the largest k^2 as K's
    // scale, a plane 1 / extent: both curvatures of size 1 / length.
    const double flat = 1.0 / net.extent();
    const double scaleK = std::max({largestK, largestKappa * largestKappa, flat * flat});
    const double scaleH = std::max({largestH, flat});
    Worst k, h;
    int excluded = 0, wronglySingular = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const Point& p = points[i];
        const bool gpuSingular = values[i].w != 0.0f;
        if (gpuSingular && p.exact.sine > wronglySingularSine) ++wronglySingular;
        if (gpuSingular || !(p.exact.sine >= comparedSine)) {
            ++excluded;
            continue;
        }
        const double gk = values[i].x, gh = values[i].y;
        k.add(std::abs(gk - p.exact.gaussian) / scaleK, gk, p.exact.gaussian, p.r, p.c, p.lu, p.lv, p.exact.sine);
        h.add(std::abs(gh - p.exact.mean) / scaleH, gh, p.exact.mean, p.r, p.c, p.lu, p.lv, p.exact.sine);
    }
    return {pointwiseResult("curvature.gaussian", "K", k, scaleK, excluded, wronglySingular),
            pointwiseResult("curvature.mean", "H", h, scaleH, excluded, wronglySingular)};
}

namespace {

// Sum of K dA (and |K| dA) over every span with `n` x `n` nodes.
struct Sums {
    double value = 0.0, absolute = 0.0;
    long long terms = 0;
};
Sums integrateK(const NurbsNet& net, int n) {
    const Spans u = nonEmptySpans(net.u, net.rows), v = nonEmptySpans(net.v, net.cols);
    const auto nodes = gaussLegendre(n);
    Sums s;
    for (std::size_t r = 0; r < u.index.size(); ++r)
        for (std::size_t c = 0; c < v.index.size(); ++c)
            for (const auto& [x, wx] : nodes)
                for (const auto& [y, wy] : nodes) {
                    const NurbsPoint p = evaluateNurbsSpan(net, u.index[r], v.index[c], x, y);
                    const ReferenceCurvature k = referenceCurvature(p);
                    if (k.singular) continue;  // a node on a singular point: K dA is bounded there, its share ~0
                    const double dA = wx * wy * glm::length(glm::cross(p.du, p.dv)) * u.length[r] * v.length[c];
                    s.value += k.gaussian * dA;
                    s.absolute += std::abs(k.gaussian) * dA;
                    ++s.terms;
                }
    return s;
}

}  // namespace

CurvatureIntegral curvatureIntegral(const NurbsNet& net, int nodesPerSpan) {
    const Sums coarse = integrateK(net, nodesPerSpan), fine = integrateK(net, 2 * nodesPerSpan);
    const double eps = std::numeric_limits<double>::epsilon();
    // m eps sum |t| for each sum (the terms' own rounding, a few hundred eps, inside it).
    const double rounding = double(coarse.terms + fine.terms + 1000) * eps * fine.absolute;
    return {coarse.value, fine.value, std::abs(coarse.value - fine.value) + rounding, fine.absolute, nodesPerSpan};
}

namespace {

// The two sides of a knot line: (span, local) before and after it.
struct Join {
    int before, after;
};

// Consecutive non-empty spans of a direction, the wrap of a periodic one and
// a welded seam (the first and last spans' ends at the same points) included.
std::vector<Join> joins(const Spans& s, bool periodic, bool welded) {
    std::vector<Join> out;
    for (std::size_t k = 1; k < s.index.size(); ++k) out.push_back({s.index[k - 1], s.index[k]});
    if (periodic || welded) out.push_back({s.index.back(), s.index.front()});
    return out;
}

// The largest normal angle across the joins of one direction (u when
// `alongU`), at 17 points of every span of the other, and the bound of the
// omitted crease term of Gauss-Bonnet: sum over the lines of the integral of
// |S_ss| |n_before - n_after| / |S_s| ds (s along the line).
struct CreaseFigures {
    double degrees = 0.0, bound = 0.0;
};
CreaseFigures creases(const ControlNet& net, const NurbsNet& ref, bool alongU) {
    const Spans u = nonEmptySpans(ref.u, ref.rows), v = nonEmptySpans(ref.v, ref.cols);
    const Spans& across = alongU ? v : u;
    const bool periodic = alongU ? ref.u.periodic : ref.v.periodic;
    const bool welded = alongU ? weldedU(net) : weldedV(net);
    const auto nodes = gaussLegendre(17);
    CreaseFigures f;
    for (const Join j : joins(alongU ? u : v, periodic, welded))
        for (std::size_t k = 0; k < across.index.size(); ++k)
            for (const auto& [t, w] : nodes) {
                const int other = across.index[k];
                const NurbsPoint a = alongU ? evaluateNurbsSpan(ref, j.before, other, 1.0, t)
                                            : evaluateNurbsSpan(ref, other, j.before, t, 1.0);
                const NurbsPoint b = alongU ? evaluateNurbsSpan(ref, j.after, other, 0.0, t)
                                            : evaluateNurbsSpan(ref, other, j.after, t, 0.0);
                const glm::dvec3 na = glm::cross(a.du, a.dv), nb = glm::cross(b.du, b.dv);
                if (referenceCurvature(a).singular || referenceCurvature(b).singular) continue;
                f.degrees = worseError(f.degrees, angleDegrees(na, nb));
                const glm::dvec3 ds = alongU ? a.dv : a.du, dss = alongU ? a.dvv : a.duu;
                const double jump = glm::length(glm::normalize(na) - glm::normalize(nb));
                f.bound += w * across.length[k] * glm::length(dss) * jump / glm::length(ds);
            }
    return f;
}

}  // namespace

double largestCreaseDegrees(const ControlNet& net) {
    const NurbsNet ref = toNurbsNet(net);
    return std::max(creases(net, ref, true).degrees, creases(net, ref, false).degrees);
}

CheckResult checkGaussBonnet(const ControlNet& net) {
    const NurbsNet ref = toNurbsNet(net);
    const CurvatureIntegral k = curvatureIntegral(ref);
    const std::vector<Figure> figures = {{"integral", k.value},
                                         {"finer_integral", k.finer},
                                         {"integral_of_abs", k.absolute},
                                         {"nodes_per_span", double(k.nodesPerSpan)}};
    const std::string integral = fmt::format("integral of K dA {:.6g} ({} x {} Gauss-Legendre nodes a span; {} with "
                                             "twice as many)",
                                             k.value, k.nodesPerSpan, k.nodesPerSpan, k.finer);
    if (!closedSurface(net))
        return {"curvature.gauss_bonnet", true,
                integral + ": an open surface, not judged (Gauss-Bonnet needs its boundary's geodesic curvature)",
                figures};
    const CreaseFigures cu = creases(net, ref, true), cv = creases(net, ref, false);
    const double creaseBound = cu.bound + cv.bound, creaseDegrees = std::max(cu.degrees, cv.degrees);
    std::vector<Figure> all = figures;
    all.push_back({"crease_degrees", creaseDegrees});
    all.push_back({"crease_bound", creaseBound});
    // A real crease turns the normal by a finite angle: its term is not small.
    if (!(creaseBound <= 1e-3))
        return {"curvature.gauss_bonnet", true,
                integral + fmt::format(": a crease (normals {:.3g} deg apart across a knot line), not judged (its "
                                       "turning is not in the integral of K)",
                                       creaseDegrees),
                all};
    const int chi = expectedEulerCharacteristic(net);
    const double expected = 2.0 * std::numbers::pi * chi, tolerance = k.tolerance + creaseBound;
    const double error = std::abs(k.value - expected);
    all.push_back({"expected", expected});
    all.push_back({"error", error});
    all.push_back({"tolerance", tolerance});
    return {"curvature.gauss_bonnet", error <= tolerance,
            integral + fmt::format(", 2 pi chi = {:.6g} (chi {}): off by {:.3g}, tolerance {:.3g} (quadrature "
                                   "|I_n - I_2n| + rounding {:.3g}, crease bound {:.3g})",
                                   expected, chi, error, tolerance, k.tolerance, creaseBound),
            all};
}

int runCurvatureCheck(const ControlNet& net, int level, const CurvatureSource& source, bool json, std::ostream& out) {
    Report report;
    report.rows = net.rows();
    report.cols = net.cols();
    report.level = level;
    report.extent = net.extent();
    report.checks = checkCurvaturePointwise(net, level, source(net, level));
    report.checks.push_back(checkGaussBonnet(net));
    out << (json ? formatJson(report) : formatTable(report));
    return finishReport(report.failedChecks(), json, out);
}

}  // namespace donut::reference
