#include "reference/adaptive_check.h"

#include "reference/bspline_reference.h"
#include "reference/check_report.h"
#include "reference/nurbs_checks.h"
#include "reference/nurbs_reference.h"
#include "reference/poly_data.h"

#include "engine/base/worst_error.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>
#include <utility>

namespace donut::reference {

ExactSurface referenceSurface(const ControlNet& net) {
    if (net.uniformPeriodic())
        return [&net](PatchId patch, double u, double v) { return evaluatePosition(net, patch, u, v); };
    // Patch (r, c) is span (patchRowSpan(r), patchColSpan(c)), at the same local parameters (a barycentric
    // sample's may round a few 1e-18 outside [0, 1]).
    const auto nurbs = std::make_shared<const NurbsNet>(toNurbsNet(net));
    validateNurbsNet(*nurbs);  // the reference's own checks
    return [&net, nurbs](PatchId patch, double u, double v) {
        return evaluateNurbsSpan(*nurbs, net.patchRowSpan(patch.row), net.patchColSpan(patch.col),
                                 std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0))
            .position;
    };
}

void addTriangleDeviation(const std::array<glm::dvec3, 3>& p, const std::array<glm::dvec2, 3>& uv,
                          const LocateParameter& locate, const ExactSurface& exact, int patchCols, Deviation& out) {
    constexpr int n = checkSampleDensity;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
            const int k = n - i - j;
            if (i == n || j == n || k == n) continue;  // a corner: a vertex, which every sampler sees
            const double a = double(i) / n, b = double(j) / n, c = double(k) / n;
            const auto [patch, at] = locate(a * uv[0] + b * uv[1] + c * uv[2]);
            const double d = glm::length(a * p[0] + b * p[1] + c * p[2] - exact(patch, at.x, at.y));
            ++out.samples;
            double& patchWorst = out.perPatch[std::size_t(patch.row * patchCols + patch.col)];
            patchWorst = worseError(patchWorst, d);
            if (isWorseError(d, out.worst)) out.worst = d, out.patch = patch, out.u = at.x, out.v = at.y;
        }
}

Deviation checkDeviation(const ControlNet& net, const AdaptiveTessellation& t) {
    const ExactSurface exact = referenceSurface(net);
    Deviation out;
    out.perPatch.assign(std::size_t(t.levels.patchCount()), 0.0);
    for (int p = 0; p < t.levels.patchCount(); ++p) {
        const PatchId patch{p / t.levels.cols, p % t.levels.cols};
        const LocateParameter inPatch = [patch](glm::dvec2 at) { return std::pair{patch, at}; };
        forEachPatchFace(t.levels, t.offsets, p, [&](const AdaptiveFace& f) {
            const auto corner = [&](int k) { return glm::dvec3(t.mesh.positions[f.index[std::size_t(k)]]); };
            // A triangle as it is; a quad on both diagonals, since a reader may split it either way.
            static constexpr std::array<std::array<int, 3>, 4> triangles{{{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}}};
            for (std::size_t k = 0; k < (f.corners == 3 ? 1u : 4u); ++k) {
                const auto& [a, b, c] = triangles[k];
                addTriangleDeviation({corner(a), corner(b), corner(c)},
                                     {f.uv[std::size_t(a)], f.uv[std::size_t(b)], f.uv[std::size_t(c)]}, inPatch, exact,
                                     t.levels.cols, out);
            }
        });
    }
    return out;
}

namespace {

// Each undirected edge of the mesh's faces, a crease's copies as the vertex they copy (one point): how
// often it is wound each way (first < second).
struct EdgeUse {
    int forward = 0, backward = 0;
};
std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeUse> edgeUses(const AdaptiveTessellation& t) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeUse> edges;
    const SurfaceMesh& mesh = t.mesh;
    const auto add = [&](std::uint32_t a, std::uint32_t b) {
        a = t.layoutVertex(a), b = t.layoutVertex(b);
        EdgeUse& use = edges[{std::min(a, b), std::max(a, b)}];
        ++(a < b ? use.forward : use.backward);
    };
    for (const auto& q : mesh.quads)
        for (std::size_t k = 0; k < 4; ++k) add(q[k], q[(k + 1) % 4]);
    for (const auto& f : mesh.triangles)
        for (std::size_t k = 0; k < 3; ++k) add(f[k], f[(k + 1) % 3]);
    return edges;
}

// Components of the graph of boundary edges (union-find): the boundary loops.
std::size_t loopCount(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
    std::map<std::uint32_t, std::uint32_t> parent;
    const auto find = [&](std::uint32_t x) {
        while (parent.at(x) != x) x = parent[x] = parent.at(parent.at(x));
        return x;
    };
    for (const auto& [a, b] : edges) parent.try_emplace(a, a), parent.try_emplace(b, b);
    for (const auto& [a, b] : edges) parent[find(a)] = find(b);
    std::size_t roots = 0;
    for (const auto& [x, up] : parent) roots += x == up ? 1u : 0u;
    return roots;
}

// Whether vertex (patch, u, v) lies on the domain's boundary: an open direction's first or last parameter.
bool onDomainBoundary(const AdaptiveLevels& levels, const AdaptiveVertex& v) {
    const int r = v.patch / levels.cols, c = v.patch % levels.cols;
    return (levels.openU && ((r == 0 && v.u == 0.0) || (r == levels.rows - 1 && v.u == 1.0))) ||
           (levels.openV && ((c == 0 && v.v == 0.0) || (c == levels.cols - 1 && v.v == 1.0)));
}

}  // namespace

CheckResult checkOpenBoundary(const ControlNet& net, const AdaptiveTessellation& t) {
    const auto edges = edgeUses(t);
    std::size_t overused = 0, sameWay = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary;
    for (const auto& [edge, use] : edges) {
        if (use.forward + use.backward > 2) ++overused;
        if (use.forward > 1 || use.backward > 1) ++sameWay;
        if (use.forward + use.backward == 1) boundary.push_back(edge);
    }
    const long long faces = static_cast<long long>(t.mesh.quads.size() + t.mesh.triangles.size());
    const long long points = static_cast<long long>(t.mesh.positions.size() - t.creaseCopyOf.size());
    const long long euler = points - static_cast<long long>(edges.size()) + faces;
    const std::size_t loops = loopCount(boundary);
    const bool disc = t.levels.openU && t.levels.openV;
    const long long wantEuler = disc ? 1 : 0;
    const std::size_t wantLoops = disc ? 1 : 2;
    // Every boundary vertex at a boundary parameter, and there within 1e-6 of the extent of the reference.
    const ExactSurface exact = referenceSurface(net);
    std::size_t offDomain = 0;
    double offCurve = 0.0;
    std::vector<std::size_t> failed;
    for (const auto& [a, b] : boundary)
        for (const std::uint32_t i : {a, b}) {
            const AdaptiveVertex& v = t.vertices[i];
            if (!onDomainBoundary(t.levels, v)) {
                ++offDomain;
                failed.push_back(i);
                continue;
            }
            const PatchId patch{v.patch / t.levels.cols, v.patch % t.levels.cols};
            offCurve = worseError(offCurve, glm::length(glm::dvec3(t.mesh.positions[i]) - exact(patch, v.u, v.v)));
        }
    const double relative = offCurve / net.extent();
    const bool passed = overused == 0 && sameWay == 0 && euler == wantEuler && loops == wantLoops && offDomain == 0 &&
                        relative <= 1e-6;
    return {"mesh.boundary",
            passed,
            fmt::format("{} boundary loops (expected {}), V - E + F = {} (expected {}), {} edges in more than two "
                        "faces, {} wound twice the same way, {} boundary edges, {} vertices off the domain's "
                        "boundary, the rest within {:.3g} of the extent of the boundary curve",
                        loops, wantLoops, euler, wantEuler, overused, sameWay, boundary.size(), offDomain, relative),
            {{"boundary_loops", double(loops)},
             {"euler", double(euler)},
             {"boundary_edges", double(boundary.size())},
             {"boundary_distance_relative", relative}},
            failed};
}

CheckResult checkOpenOrientation(const AdaptiveTessellation& t) {
    const SurfaceMesh& mesh = t.mesh;
    std::vector<glm::dvec3> around(mesh.positions.size(), glm::dvec3(0.0));
    const auto at = [&](std::uint32_t i) { return glm::dvec3(mesh.positions[i]); };
    for (const auto& q : mesh.quads) {
        const glm::dvec3 n = glm::cross(at(q[2]) - at(q[0]), at(q[3]) - at(q[1]));
        for (const std::uint32_t i : q) around[i] += n;
    }
    for (const auto& f : mesh.triangles) {
        const glm::dvec3 n = glm::cross(at(f[1]) - at(f[0]), at(f[2]) - at(f[0]));
        for (const std::uint32_t i : f) around[i] += n;
    }
    std::vector<std::size_t> against;
    for (std::size_t i = 0; i < around.size(); ++i)
        if (!(glm::dot(around[i], glm::dvec3(mesh.normals[i])) > 0.0)) against.push_back(i);  // NaN counts
    return {"mesh.orientation",
            against.empty(),
            fmt::format("{} of {} vertex normals against the winding of the faces around them (open surface: its "
                        "front is t_u x t_v)",
                        against.size(), around.size()),
            {{"against", double(against.size())}},
            against};
}

bool AdaptiveReport::passed() const {
    for (const auto& c : checks)
        if (!c.passed) return false;
    return true;
}

namespace {

CheckResult deviationCheck(const AdaptiveReport& r) {
    const Deviation& d = r.deviation;
    return {"adaptive.deviation",
            d.worst <= r.tolerance,  // false for a NaN sample
            fmt::format("{} samples, worst {:.4g} (tolerance {:.4g}) at patch ({}, {}), u = {:.4f}, v = {:.4f}",
                        d.samples, d.worst, r.tolerance, d.patch.row, d.patch.col, d.u, d.v),
            {{"max_deviation", d.worst}, {"tolerance", r.tolerance}, {"samples", double(d.samples)}}};
}

}  // namespace

AdaptiveReport buildAdaptiveReport(const ControlNet& net, double tolerance) {
    AdaptiveReport report;
    report.rows = net.rows();
    report.cols = net.cols();
    report.tolerance = tolerance;
    const ExactSurface exact = referenceSurface(net);
    const AdaptiveChoice choice = chooseAdaptive(net, tolerance);
    const AdaptiveTessellation& t = choice.tessellation;
    report.minLevel = t.levels.minLevel();
    report.maxLevel = t.levels.maxLevel();
    report.triangles = t.triangleCount();
    report.vertices = t.mesh.positions.size();
    report.raisedBySampling = choice.raisedBySampling;
    report.boundedTriangles = choice.boundedTriangles;
    report.guarantee = sampledGuarantee(tolerance);
    report.deviation = checkDeviation(net, t);
    report.uniformLevel = coarsestUniformLevel(net, tolerance, exact);
    const auto triangles = [&](LevelRequest n) {
        return std::size_t(net.patchCount()) * 2 * std::size_t(std::max(n.u - 1, 0)) * std::size_t(std::max(n.v - 1, 0));
    };
    report.uniformTriangles = triangles({report.uniformLevel, report.uniformLevel});
    report.uniformGrid = coarsestUniformGrid(net, tolerance, exact, report.uniformLevel);
    report.uniformGridTriangles = triangles(report.uniformGrid);
    report.checks.push_back(deviationCheck(report));
    if (t.levels.openU || t.levels.openV) {
        report.checks.push_back(checkOpenBoundary(net, t));
        report.checks.push_back(checkOpenOrientation(t));
        return report;
    }
    const auto polyData = toPolyData(t.mesh);
    report.checks.push_back(checkClosedManifold(polyData));
    report.checks.push_back(checkOrientation(polyData));
    return report;
}

std::string formatAdaptiveTable(const AdaptiveReport& r) {
    fmt::memory_buffer out;
    const auto line = [&out](const std::string& s) { fmt::format_to(std::back_inserter(out), "{}\n", s); };
    line(fmt::format("donut check: {} x {} net, adaptive for deflection {:.4g}", r.rows, r.cols, r.tolerance));
    line(fmt::format("levels {} .. {}, {} vertices, {} triangles ({} at the bound's levels; {} patch raises after "
                     "the lowering)",
                     r.minLevel, r.maxLevel, r.vertices, r.triangles, r.boundedTriangles, r.raisedBySampling));
    line(fmt::format("levels {}", r.guarantee));
    if (r.uniformLevel > 0) {
        line(fmt::format("coarsest uniform level meeting it: N = {}, {} triangles (adaptive / uniform = {:.3f})",
                         r.uniformLevel, r.uniformTriangles, double(r.triangles) / double(r.uniformTriangles)));
        line(fmt::format("coarsest uniform grid meeting it: N_u x N_v = {} x {}, {} triangles (adaptive / uniform = "
                         "{:.3f})",
                         r.uniformGrid.u, r.uniformGrid.v, r.uniformGridTriangles,
                         double(r.triangles) / double(r.uniformGridTriangles)));
    } else
        line(fmt::format("no uniform level up to {} meets it", maxAdaptiveLevel));
    line(fmt::format("{:<20} {:<6} {}", "check", "result", "details"));
    for (const auto& c : r.checks) line(fmt::format("{:<20} {:<6} {}", c.name, c.passed ? "pass" : "FAIL", c.summary));
    return fmt::to_string(out);
}

std::string formatAdaptiveJson(const AdaptiveReport& r) {
    nlohmann::json doc;
    doc["rows"] = r.rows;
    doc["cols"] = r.cols;
    doc["deflection"] = r.tolerance;
    doc["passed"] = r.passed();
    doc["levels"] = {{"min", r.minLevel}, {"max", r.maxLevel}};
    doc["triangles"] = r.triangles;
    doc["vertices"] = r.vertices;
    doc["raised_by_sampling"] = r.raisedBySampling;
    doc["bounded_triangles"] = r.boundedTriangles;
    doc["guarantee"] = r.guarantee;
    doc["max_deviation"] = r.deviation.worst;
    doc["samples"] = r.deviation.samples;
    doc["uniform"] = {{"level", r.uniformLevel}, {"triangles", r.uniformTriangles}};
    doc["uniform_grid"] = {{"level_u", r.uniformGrid.u},
                           {"level_v", r.uniformGrid.v},
                           {"triangles", r.uniformGridTriangles}};
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& c : r.checks) checks.push_back({{"name", c.name}, {"passed", c.passed}, {"summary", c.summary}});
    doc["checks"] = checks;
    return doc.dump(2) + "\n";
}

int runAdaptiveCheck(const ControlNet& net, double tolerance, bool json, std::ostream& out) {
    const AdaptiveReport report = buildAdaptiveReport(net, tolerance);
    out << (json ? formatAdaptiveJson(report) : formatAdaptiveTable(report));
    std::vector<std::string> failed;
    for (const auto& c : report.checks)
        if (!c.passed) failed.push_back(c.name);
    return finishReport(failed, json, out);
}

}  // namespace donut::reference
