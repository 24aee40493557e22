#include "reference/nurbs_checks.h"

#include "reference/angles.h"
#include "reference/poly_data.h"

#include "engine/base/worst_error.h"
#include "engine/mesh/net_mesh.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkFeatureEdges.h>
#include <vtkHausdorffDistancePointSetFilter.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>

namespace donut::reference {

namespace {

std::vector<CheckResult> layoutRefused(const std::string& why) {
    return {{"pointwise.position", false, why, {}},
            {"pointwise.tangent", false, why, {}},
            {"pointwise.normal", false, why, {}}};
}

}  // namespace

Spans nonEmptySpans(const NurbsDirection& d, int points) {
    const std::vector<double> t = nurbsBreakpoints(d, points);
    Spans spans;
    for (std::size_t s = 0; s + 1 < t.size(); ++s)
        if (t[s + 1] > t[s]) {
            spans.index.push_back(int(s));
            spans.length.push_back(t[s + 1] - t[s]);
        }
    return spans;
}

std::pair<int, double> gridLineOwner(int line, int patches, int span) {
    const int patch = std::min(line / span, patches - 1);
    return {patch, double(line - patch * span) / double(span)};
}

NurbsNet toNurbsNet(const ControlNet& net) {
    NurbsNet r;
    r.rows = net.rows();
    r.cols = net.cols();
    for (const auto& p : net.points()) r.points.emplace_back(p);
    for (const float w : net.weights()) r.weights.push_back(double(w));
    r.u = {net.uDirection().closure == Closure::periodic, net.uDirection().knots};
    r.v = {net.vDirection().closure == Closure::periodic, net.vDirection().knots};
    return r;
}

std::vector<CheckResult> checkNurbsPointwise(const ControlNet& net, const SurfaceSamples& samples,
                                             const Tolerances& tolerances) {
    const NurbsNet ref = toNurbsNet(net);
    const Spans u = nonEmptySpans(ref.u, ref.rows), v = nonEmptySpans(ref.v, ref.cols);
    const SurfaceGrid& g = samples.grid;
    if (g.rows != int(u.index.size()) || g.cols != int(v.index.size()) || g.level < 2 ||
        g.openRing != !ref.u.periodic || g.openTube != !ref.v.periodic || samples.positions.size() != g.vertexCount() ||
        samples.tangentsU.size() != g.vertexCount() || samples.tangentsV.size() != g.vertexCount())
        return layoutRefused(fmt::format("the samples ({} x {} patches, level {}, {} positions) do not match the net's "
                                         "{} x {} non-empty spans",
                                         g.rows, g.cols, g.level, samples.positions.size(), u.index.size(),
                                         v.index.size()));
    const double extent = net.extent();
    double maxPosition = 0.0, sumSquares = 0.0, maxTangent = 0.0, maxAngle = 0.0, largestCross = 0.0;
    std::vector<std::pair<glm::dvec3, glm::dvec3>> normals;  // (sampled, exact) cross products
    for (int a = 0; a < g.ringCount(); ++a) {
        const auto [r, lu] = gridLineOwner(a, g.rows, g.span());
        for (int b = 0; b < g.tubeCount(); ++b) {
            const auto [c, lv] = gridLineOwner(b, g.cols, g.span());
            const NurbsPoint p = evaluateNurbsSpan(ref, u.index[std::size_t(r)], v.index[std::size_t(c)], lu, lv);
            const glm::dvec3 du = p.du * u.length[std::size_t(r)], dv = p.dv * v.length[std::size_t(c)];
            const std::size_t i = g.globalIndex(a, b);
            const glm::dvec3 sp(samples.positions[i]), su(samples.tangentsU[i]), sv(samples.tangentsV[i]);
            const double e = glm::length(sp - p.position) / extent;
            maxPosition = worseError(maxPosition, e);
            sumSquares += e * e;
            maxTangent = worseError(maxTangent, worseError(glm::length(su - du), glm::length(sv - dv)) / extent);
            normals.emplace_back(glm::cross(su, sv), glm::cross(du, dv));
            largestCross = std::max(largestCross, glm::length(normals.back().second));
        }
    }
    int skipped = 0;
    for (const auto& [sampled, exact] : normals) {
        if (glm::length(exact) < singularRelativeCross * largestCross) {
            ++skipped;
            continue;
        }
        maxAngle = worseError(maxAngle, angleDegrees(sampled, exact));
    }
    const double rms = std::sqrt(sumSquares / double(g.vertexCount()));
    return {{"pointwise.position",
             maxPosition <= tolerances.position,
             fmt::format("max position error {:.3g} (rms {:.3g}) of the net's extent {:.4g}, limit {:.3g} (NURBS "
                         "reference)",
                         maxPosition, rms, extent, tolerances.position),
             {{"max_relative_error", maxPosition},
              {"rms_relative_error", std::isfinite(rms) ? rms : std::numeric_limits<double>::infinity()},
              {"limit", tolerances.position},
              {"vertices", double(g.vertexCount())}}},
            {"pointwise.tangent",
             maxTangent <= tolerances.tangent,
             fmt::format("max tangent error {:.3g} of the extent, limit {:.3g} (local parameters)", maxTangent,
                         tolerances.tangent),
             {{"max_relative_error", maxTangent}, {"limit", tolerances.tangent}}},
            {"pointwise.normal",
             maxAngle <= tolerances.normalDegrees,
             fmt::format("max normal angle {:.3g} deg, limit {:.3g} deg ({} singular points not compared)", maxAngle,
                         tolerances.normalDegrees, skipped),
             {{"max_angle_degrees", maxAngle},
              {"limit_degrees", tolerances.normalDegrees},
              {"singular_points", double(skipped)}}}};
}

CheckResult checkMeshNormals(const ControlNet& net, const SurfaceMesh& mesh, int level, const Tolerances& tolerances) {
    const NurbsNet ref = toNurbsNet(net);
    const Spans u = nonEmptySpans(ref.u, ref.rows), v = nonEmptySpans(ref.v, ref.cols);
    const int span = level - 1, uCells = int(u.index.size()) * span, vCells = int(v.index.size()) * span;
    if (mesh.quads.size() != std::size_t(uCells) * std::size_t(vCells) || mesh.normals.size() != mesh.positions.size())
        return {"mesh.normals", false,
                fmt::format("the mesh has {} quads, the net's grid {} x {} cells", mesh.quads.size(), uCells, vCells),
                {}};
    // Corner k of a quad as (da, db) in its cell, by the winding buildSurfaceMesh documents.
    const int front[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, back[4][2] = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    const auto& corners = mesh.orientation > 0 ? front : back;
    const double extent = net.extent();
    double worstAngle = 0.0, worstPosition = 0.0;
    std::vector<std::size_t> off;
    for (std::size_t f = 0; f < mesh.quads.size(); ++f) {
        const int a = int(f / std::size_t(vCells)), b = int(f % std::size_t(vCells)), r = a / span, c = b / span;
        for (int k = 0; k < 4; ++k) {
            const NurbsPoint p = evaluateNurbsSpan(ref, u.index[std::size_t(r)], v.index[std::size_t(c)],
                                                   double(a - r * span + corners[k][0]) / span,
                                                   double(b - c * span + corners[k][1]) / span);
            const std::uint32_t vertex = mesh.quads[f][std::size_t(k)];
            worstPosition =
                worseError(worstPosition, glm::length(glm::dvec3(mesh.positions[vertex]) - p.position) / extent);
            const glm::dvec3 cross = glm::cross(p.du, p.dv);
            // Singular (a pole, a collapsed edge: t_u or t_v zero, or parallel): no normal to compare.
            if (!(glm::length(cross) > singularRelativeCross * glm::length(p.du) * glm::length(p.dv))) continue;
            const double angle = angleDegrees(glm::dvec3(mesh.normals[vertex]), cross * double(mesh.orientation));
            if (!(angle <= tolerances.normalDegrees)) off.push_back(vertex);
            worstAngle = worseError(worstAngle, angle);
        }
    }
    std::sort(off.begin(), off.end());
    off.erase(std::unique(off.begin(), off.end()), off.end());
    return {"mesh.normals",
            worstAngle <= tolerances.normalDegrees && worstPosition <= tolerances.position,
            fmt::format("every face corner against its own patch: max normal angle {:.3g} deg (limit {:.3g}), max "
                        "position error {:.3g} of the extent (limit {:.3g}); {} vertices off",
                        worstAngle, tolerances.normalDegrees, worstPosition, tolerances.position, off.size()),
            {{"max_angle_degrees", worstAngle},
             {"max_relative_position_error", worstPosition},
             {"limit_degrees", tolerances.normalDegrees}},
            std::move(off)};
}

vtkSmartPointer<vtkPolyData> mergedPoints(vtkPolyData* mesh) {
    auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
    clean->SetInputData(mesh);
    clean->PointMergingOn();
    clean->SetTolerance(0.0);
    clean->ConvertPolysToLinesOff();
    clean->ConvertLinesToPointsOff();
    clean->ConvertStripsToPolysOff();
    clean->Update();
    return clean->GetOutput();
}

namespace {

// Connected pieces of the boundary edges (vtkFeatureEdges merges their points).
int countLoops(vtkPolyData* merged) {
    auto edges = vtkSmartPointer<vtkFeatureEdges>::New();
    edges->SetInputData(merged);
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->NonManifoldEdgesOff();
    edges->BoundaryEdgesOn();
    edges->Update();
    vtkPolyData* lines = edges->GetOutput();
    std::vector<vtkIdType> parent(std::size_t(lines->GetNumberOfPoints()));
    std::iota(parent.begin(), parent.end(), vtkIdType(0));
    const auto root = [&parent](vtkIdType x) {
        while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
        return x;
    };
    auto ids = vtkSmartPointer<vtkIdList>::New();
    vtkCellArray* cells = lines->GetLines();
    std::vector<bool> used(parent.size(), false);
    for (cells->InitTraversal(); cells->GetNextCell(ids);)
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
            used[std::size_t(ids->GetId(k))] = true;
            parent[std::size_t(root(ids->GetId(k)))] = root(ids->GetId(0));
        }
    int loops = 0;
    for (std::size_t p = 0; p < parent.size(); ++p)
        if (used[p] && root(vtkIdType(p)) == vtkIdType(p)) ++loops;
    return loops;
}

}  // namespace

CheckResult checkBoundaryLoops(vtkPolyData* merged, int expectedLoops, long long expectedEuler) {
    const MeshTopology t = meshTopology(merged);
    const int loops = countLoops(merged);
    const bool passed = merged->GetNumberOfPolys() > 0 && loops == expectedLoops && t.nonManifoldEdges == 0 &&
                        t.euler == expectedEuler;
    return {"mesh.boundary",
            passed,
            fmt::format("{} boundary loops ({} edges), expected {} (a direction open: its ends but poles, both: 1); {} "
                        "non-manifold edges, Euler characteristic {} (expected {})",
                        loops, t.boundaryEdges, expectedLoops, t.nonManifoldEdges, t.euler, expectedEuler),
            {{"boundary_loops", double(loops)},
             {"expected_boundary_loops", double(expectedLoops)},
             {"boundary_edges", double(t.boundaryEdges)},
             {"non_manifold_edges", double(t.nonManifoldEdges)},
             {"euler_characteristic", double(t.euler)}}};
}

vtkSmartPointer<vtkPolyData> tessellateNurbs(const ControlNet& net, int level) {
    const NurbsNet ref = toNurbsNet(net);
    const Spans u = nonEmptySpans(ref.u, ref.rows), v = nonEmptySpans(ref.v, ref.cols);
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    auto quads = vtkSmartPointer<vtkCellArray>::New();
    const int n = level;
    for (const int su : u.index)
        for (const int sv : v.index) {
            const vtkIdType first = points->GetNumberOfPoints();
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    const glm::dvec3 p = evaluateNurbsSpan(ref, su, sv, double(i) / (n - 1), double(j) / (n - 1)).position;
                    points->InsertNextPoint(p.x, p.y, p.z);
                }
            for (int i = 0; i + 1 < n; ++i)
                for (int j = 0; j + 1 < n; ++j) {
                    const vtkIdType k = first + vtkIdType(i * n + j);
                    const vtkIdType ids[4] = {k, k + n, k + n + 1, k + 1};
                    quads->InsertNextCell(4, ids);
                }
        }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(quads);
    return poly;
}

namespace {

double hausdorff(vtkPolyData* a, vtkPolyData* b) {
    auto filter = vtkSmartPointer<vtkHausdorffDistancePointSetFilter>::New();
    filter->SetInputData(0, a);
    filter->SetInputData(1, b);
    filter->SetTargetDistanceMethodToPointToCell();
    filter->Update();
    return filter->GetHausdorffDistance();
}

}  // namespace

CheckResult checkNurbsHausdorff(const ControlNet& net, vtkPolyData* mesh, int level, const Tolerances& tolerances) {
    constexpr double budget = 400000.0;
    const int affordable = int(std::sqrt(budget / double(net.patchCount())));
    const int fine = std::max(std::min(4 * (level - 1), affordable), level - 1) + 1;
    auto finer = triangulated(tessellateNurbs(net, fine));
    const double extent = net.extent();
    const double distance = hausdorff(triangulated(mesh), finer) / extent;
    const double baseline = hausdorff(triangulated(tessellateNurbs(net, level)), finer) / extent;
    const double limit = tolerances.hausdorffRatio * baseline + tolerances.hausdorffSlack;
    return {"mesh.hausdorff",
            distance <= limit,
            fmt::format("Hausdorff distance to the level-{} NURBS reference {:.3g} of the extent; the exact-vertex "
                        "tessellation's is {:.3g}, limit {:.3g}",
                        fine, distance, baseline, limit),
            {{"relative_distance", distance},
             {"reference_relative_distance", baseline},
             {"limit", limit},
             {"fine_level", double(fine)}}};
}

CheckResult checkTorusDistance(const SurfaceMesh& mesh, double majorRadius, double minorRadius, double extent) {
    double worst = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const double d = torusDistance(glm::dvec3(mesh.positions[i]), majorRadius, minorRadius) / extent;
        if (!(d <= worst)) {
            worst = worseError(worst, d);
            at = i;
        }
    }
    return {"torus.distance",
            worst <= torusDistanceLimit,
            fmt::format("max distance {:.3g} of the extent from the analytic torus R = {:g}, r = {:g} (vertex {}), "
                        "limit {:.3g}",
                        worst, majorRadius, minorRadius, at, torusDistanceLimit),
            {{"max_relative_distance", worst}, {"limit", torusDistanceLimit}}};
}

// Gauss-Legendre nodes and weights on [0, 1] (Newton on P_n from the Chebyshev guesses).
std::vector<std::pair<double, double>> gaussLegendre(int n) {
    std::vector<std::pair<double, double>> out;
    for (int i = 0; i < n; ++i) {
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), derivative = 0.0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double p0 = 1.0, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            derivative = n * (x * p1 - p0) / (x * x - 1.0);
            const double step = p1 / derivative;
            x -= step;
            if (std::abs(step) < 1e-16) break;
        }
        out.emplace_back(0.5 * (1.0 - x), 1.0 / ((1.0 - x * x) * derivative * derivative));
    }
    return out;
}

SurfaceIntegrals integrateNurbs(const NurbsNet& net, int nodesPerSpan) {
    const Spans u = nonEmptySpans(net.u, net.rows), v = nonEmptySpans(net.v, net.cols);
    const auto nodes = gaussLegendre(nodesPerSpan);
    double area = 0.0, volume = 0.0;
    for (std::size_t r = 0; r < u.index.size(); ++r)
        for (std::size_t c = 0; c < v.index.size(); ++c)
            for (const auto& [x, wx] : nodes)
                for (const auto& [y, wy] : nodes) {
                    const NurbsPoint p = evaluateNurbsSpan(net, u.index[r], v.index[c], x, y);
                    // Global derivatives times the spans' lengths: the local parameters' measure.
                    const glm::dvec3 n = glm::cross(p.du, p.dv) * (u.length[r] * v.length[c]);
                    area += wx * wy * glm::length(n);
                    volume += wx * wy * glm::dot(p.position, n) / 3.0;  // divergence theorem
                }
    return {area, std::abs(volume), volume >= 0.0 ? 1.0 : -1.0};
}

SurfaceIntegrals integrateNurbs(const ControlNet& net) {
    SurfaceIntegrals out = integrateNurbs(toNurbsNet(net));
    if (!closedSurface(net)) out.volume = 0.0;
    return out;
}

Convergence checkNurbsConvergence(const ControlNet& net, const SampleSource& source, const Tolerances& tolerances,
                                  std::vector<int> levels) {
    const auto meshAt = [&](int level) { return toPolyData(buildNetMesh(net, source(net, level))); };
    return convergenceOf(net, integrateNurbs(net), closedSurface(net), meshAt, tolerances, std::move(levels));
}

}  // namespace donut::reference
