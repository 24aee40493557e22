#include "reference/mesh_checks.h"

#include "reference/angles.h"
#include "reference/poly_data.h"

#include "engine/base/error.h"
#include "engine/base/worst_error.h"
#include "engine/mesh/surface_mesh.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkFeatureEdges.h>
#include <vtkHausdorffDistancePointSetFilter.h>
#include <vtkIdList.h>
#include <vtkMassProperties.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPolyDataNormals.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <utility>

namespace donut::reference {

double CheckResult::figure(std::string_view figureName) const {
    for (const auto& f : figures)
        if (f.name == figureName) return f.value;
    throw Error(fmt::format("check {} has no figure '{}'", name, figureName));
}

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

glm::dvec3 point(vtkPoints* points, vtkIdType id) {
    double p[3];
    points->GetPoint(id, p);
    return {p[0], p[1], p[2]};
}

glm::dvec3 tuple3(vtkDataArray* array, vtkIdType id) {
    double t[3];
    array->GetTuple(id, t);
    return {t[0], t[1], t[2]};
}

// Newell's normal of a polygon: its winding's direction, also for non-planar quads.
glm::dvec3 newellNormal(vtkPoints* points, vtkIdType count, const vtkIdType* ids) {
    glm::dvec3 n(0.0);
    for (vtkIdType k = 0; k < count; ++k) {
        const glm::dvec3 a = point(points, ids[k]), b = point(points, ids[(k + 1) % count]);
        n += glm::cross(a, b);
    }
    return n;
}

vtkIdType countFeatureEdges(vtkPolyData* mesh, bool boundary) {
    auto edges = vtkSmartPointer<vtkFeatureEdges>::New();
    edges->SetInputData(mesh);
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->SetBoundaryEdges(boundary);
    edges->SetNonManifoldEdges(!boundary);
    edges->Update();
    return edges->GetOutput()->GetNumberOfLines();
}

vtkIdType countUniqueEdges(vtkPolyData* mesh) {
    std::set<std::pair<vtkIdType, vtkIdType>> edges;
    vtkCellArray* polys = mesh->GetPolys();
    auto ids = vtkSmartPointer<vtkIdList>::New();
    for (polys->InitTraversal(); polys->GetNextCell(ids);) {
        const vtkIdType n = ids->GetNumberOfIds();
        for (vtkIdType k = 0; k < n; ++k) {
            const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % n);
            edges.emplace(std::min(a, b), std::max(a, b));
        }
    }
    return vtkIdType(edges.size());
}

}  // namespace

std::vector<CheckResult> checkPointwise(const ControlNet& net, const SurfaceSamples& samples,
                                        const Tolerances& tolerances) {
    const SurfaceGrid& grid = samples.grid;
    const bool layoutOk = grid.rows == net.rows() && grid.cols == net.cols() && grid.level >= 2 &&
                          samples.positions.size() == grid.vertexCount() &&
                          samples.tangentsU.size() == grid.vertexCount() &&
                          samples.tangentsV.size() == grid.vertexCount();
    if (!layoutOk) {
        const std::string why =
            fmt::format("the samples ({} x {} patches, level {}, {} positions) do not match the {} x {} net's grid",
                        grid.rows, grid.cols, grid.level, samples.positions.size(), net.rows(), net.cols());
        return {{"pointwise.position", false, why, {}},
                {"pointwise.tangent", false, why, {}},
                {"pointwise.normal", false, why, {}}};
    }

    const double extent = net.extent();
    double maxPosition = 0.0, sumSquares = 0.0, maxTangent = 0.0, maxAngle = 0.0, maxNormalLength = 0.0;
    std::vector<std::pair<glm::dvec3, glm::dvec3>> normals;  // (sampled, exact) cross products
    normals.reserve(grid.vertexCount());
    std::vector<CubicWeights> weights;  // one per distinct parameter k / span
    for (int k = 0; k < grid.span(); ++k) weights.push_back(patchWeights(double(k) / grid.span()));
    for (int ring = 0; ring < grid.ringCount(); ++ring)
        for (int tube = 0; tube < grid.tubeCount(); ++tube) {
            const GridParameter at = gridParameter(grid, ring, tube);
            const ReferencePoint exact = evaluate(net, at.patch, weights[std::size_t(ring % grid.span())],
                                                  weights[std::size_t(tube % grid.span())]);
            const std::size_t i = grid.globalIndex(ring, tube);
            const glm::dvec3 p(samples.positions[i]), tu(samples.tangentsU[i]), tv(samples.tangentsV[i]);
            const double e = glm::length(p - exact.position) / extent;
            maxPosition = worseError(maxPosition, e);
            sumSquares += e * e;
            maxTangent = worseError(maxTangent,
                               worseError(glm::length(tu - exact.tangentU), glm::length(tv - exact.tangentV)) / extent);
            normals.emplace_back(glm::cross(tu, tv), glm::cross(exact.tangentU, exact.tangentV));
            maxNormalLength = std::max(maxNormalLength, glm::length(normals.back().second));
        }
    // Where the exact surface is (nearly) singular its normal direction is
    // undefined to float precision: those points are counted, not compared.
    int skipped = 0;
    for (const auto& [sampled, exact] : normals) {
        if (glm::length(exact) < singularRelativeCross * maxNormalLength) {
            ++skipped;
            continue;
        }
        maxAngle = worseError(maxAngle, angleDegrees(sampled, exact));
    }
    const double rms = std::sqrt(sumSquares / double(grid.vertexCount()));
    const double n = double(grid.vertexCount());

    CheckResult position{"pointwise.position",
                         maxPosition <= tolerances.position,
                         fmt::format("max position error {:.3g} (rms {:.3g}) of the net's extent {:.4g}, limit {:.3g}",
                                     maxPosition, rms, extent, tolerances.position),
                         {{"max_relative_error", maxPosition},
                          {"rms_relative_error", std::isfinite(rms) ? rms : infinity},
                          {"limit", tolerances.position},
                          {"vertices", n}}};
    CheckResult tangent{
        "pointwise.tangent",
        maxTangent <= tolerances.tangent,
        fmt::format("max tangent error {:.3g} of the extent, limit {:.3g}", maxTangent, tolerances.tangent),
        {{"max_relative_error", maxTangent}, {"limit", tolerances.tangent}}};
    CheckResult normal{"pointwise.normal",
                       maxAngle <= tolerances.normalDegrees,
                       fmt::format("max normal angle {:.3g} deg, limit {:.3g} deg ({} singular points not compared)",
                                   maxAngle, tolerances.normalDegrees, skipped),
                       {{"max_angle_degrees", maxAngle},
                        {"limit_degrees", tolerances.normalDegrees},
                        {"singular_points", double(skipped)}}};
    return {position, tangent, normal};
}

MeshTopology meshTopology(vtkPolyData* mesh) {
    return {countFeatureEdges(mesh, true), countFeatureEdges(mesh, false),
            mesh->GetNumberOfPoints() - countUniqueEdges(mesh) + mesh->GetNumberOfPolys()};
}

CheckResult checkClosedManifold(vtkPolyData* mesh, long long expectedEuler) {
    auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
    clean->SetInputData(mesh);
    clean->PointMergingOn();
    clean->SetTolerance(0.0);
    // Degenerate faces are dropped, not turned into lines, so that they open a hole.
    clean->ConvertPolysToLinesOff();
    clean->ConvertLinesToPointsOff();
    clean->ConvertStripsToPolysOff();
    clean->Update();
    vtkPolyData* cleaned = clean->GetOutput();

    const auto [boundary, nonManifold, euler] = meshTopology(cleaned);
    const vtkIdType faces = cleaned->GetNumberOfPolys();
    const vtkIdType merged = mesh->GetNumberOfPoints() - cleaned->GetNumberOfPoints();
    const vtkIdType dropped = mesh->GetNumberOfPolys() - faces;
    const bool passed = faces > 0 && boundary == 0 && nonManifold == 0 && euler == expectedEuler;
    return {"mesh.closed",
            passed,
            fmt::format("{} boundary and {} non-manifold edges, Euler characteristic {} ({}); cleaning merged {} "
                        "points and dropped {} faces",
                        boundary, nonManifold, euler, expectedEuler == 0 ? "torus: 0" : fmt::format("expected {}", expectedEuler),
                        merged, dropped),
            {{"boundary_edges", double(boundary)},
             {"non_manifold_edges", double(nonManifold)},
             {"euler_characteristic", double(euler)},
             {"merged_points", double(merged)},
             {"dropped_faces", double(dropped)}}};
}

CheckResult checkOrientation(vtkPolyData* mesh, bool closed) {
    vtkDataArray* analytic = mesh->GetPointData()->GetNormals();
    if (analytic == nullptr || analytic->GetNumberOfTuples() != mesh->GetNumberOfPoints())
        return {"mesh.orientation", false, "the mesh has no per-point Normals", {}};

    // VTK orients from the geometry alone: give it points and faces only.
    auto geometry = vtkSmartPointer<vtkPolyData>::New();
    geometry->SetPoints(mesh->GetPoints());
    geometry->SetPolys(mesh->GetPolys());
    auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
    normals->SetInputData(geometry);
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOn();
    normals->SplittingOff();  // keeps the point ids
    normals->ConsistencyOn();
    normals->SetAutoOrientNormals(closed);
    normals->Update();
    vtkPolyData* oriented = normals->GetOutput();
    vtkDataArray* pointNormals = oriented->GetPointData()->GetNormals();
    vtkDataArray* cellNormals = oriented->GetCellData()->GetNormals();
    if (pointNormals == nullptr || cellNormals == nullptr ||
        pointNormals->GetNumberOfTuples() != mesh->GetNumberOfPoints())
        return {"mesh.orientation", false, "vtkPolyDataNormals produced no normals for this mesh", {}};

    std::vector<std::size_t> inward;
    double maxAngle = 0.0;
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) {
        const glm::dvec3 a = tuple3(analytic, i), b = tuple3(pointNormals, i);
        const double angle = angleDegrees(a, b);
        if (!(angle < 90.0)) inward.push_back(std::size_t(i));  // NaN counts as wrong
        maxAngle = worseError(maxAngle, angle);
    }
    const auto inwardPoints = inward.size();
    vtkIdType flippedFaces = 0;
    vtkCellArray* polys = mesh->GetPolys();
    auto ids = vtkSmartPointer<vtkIdList>::New();
    vtkIdType cell = 0;
    for (polys->InitTraversal(); polys->GetNextCell(ids); ++cell) {
        const glm::dvec3 winding = newellNormal(mesh->GetPoints(), ids->GetNumberOfIds(), ids->GetPointer(0));
        if (!(glm::dot(winding, tuple3(cellNormals, cell)) > 0.0)) ++flippedFaces;
    }
    return {"mesh.orientation",
            inwardPoints == 0 && flippedFaces == 0,
            fmt::format("{} vertex normals and {} faces disagree with the {} orientation; max angle of the "
                        "vertex normals to VTK's {:.3g} deg",
                        inwardPoints, flippedFaces, closed ? "outward" : "first face's (consistent)", maxAngle),
            {{"inward_vertex_normals", double(inwardPoints)},
             {"inward_faces", double(flippedFaces)},
             {"max_angle_to_vtk_normals_degrees", maxAngle}},
            std::move(inward)};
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

// A finer level for the Hausdorff reference: 4x the span, or as fine as a
// vertex budget allows, and never coarser than the mesh itself.
int fineLevel(const ControlNet& net, int level) {
    constexpr double budget = 400000.0;
    const int affordable = int(std::sqrt(budget / double(net.patchCount())));
    return std::max(std::min(4 * (level - 1), affordable), level - 1) + 1;
}

}  // namespace

CheckResult checkHausdorff(const ControlNet& net, vtkPolyData* mesh, int level, const Tolerances& tolerances) {
    const int fine = fineLevel(net, level);
    auto finer = triangulated(tessellate(net, fine).polyData);
    const double extent = net.extent();
    const double distance = hausdorff(triangulated(mesh), finer) / extent;
    const double baseline = hausdorff(triangulated(tessellate(net, level).polyData), finer) / extent;
    const double limit = tolerances.hausdorffRatio * baseline + tolerances.hausdorffSlack;
    return {"mesh.hausdorff",
            distance <= limit,
            fmt::format("Hausdorff distance to the level-{} reference {:.3g} of the extent; the exact-vertex "
                        "tessellation's is {:.3g}, limit {:.3g}",
                        fine, distance, baseline, limit),
            {{"relative_distance", distance},
             {"reference_relative_distance", baseline},
             {"limit", limit},
             {"fine_level", double(fine)}}};
}

namespace {

// Relative to the exact value, or to the net's size (extent^2 for an area,
// extent^3 for a volume) where the exact value is 0: a flat or collapsed
// surface encloses no volume, and the error must still be a number.
double relativeError(double value, double exact, double scale) {
    return std::abs(value - exact) / (exact > 0.0 ? exact : scale);
}

// 0 where an error is already 0 (no order can be seen; the check accepts
// errors at rounding level anyway).
double observedOrder(double previousError, double error, double refinement) {
    return previousError > 0.0 && error > 0.0 ? std::log(previousError / error) / refinement : 0.0;
}

}  // namespace

std::vector<int> convergenceLevels(const ControlNet& net) {
    constexpr double budget = 1.1e6;
    std::vector<int> levels;
    for (int span = 2; span <= 32; span *= 2)
        if (double(net.patchCount()) * span * span <= budget) levels.push_back(span + 1);
    return levels;
}

Convergence convergenceOf(const ControlNet& net, const SurfaceIntegrals& exact, bool closed, const MeshAtLevel& meshAt,
                          const Tolerances& tolerances, std::vector<int> levels) {
    if (levels.empty()) levels = convergenceLevels(net);
    std::sort(levels.begin(), levels.end());
    Convergence out;
    out.exact = exact;
    out.closed = closed;
    const double extent = net.extent();
    for (const int level : levels) {
        auto mass = vtkSmartPointer<vtkMassProperties>::New();
        mass->SetInputData(triangulated(meshAt(level)));
        mass->Update();
        ConvergenceRow row;
        row.level = level;
        row.area = mass->GetSurfaceArea();
        row.areaError = relativeError(row.area, out.exact.area, extent * extent);
        if (closed) {
            row.volume = std::abs(mass->GetVolume());
            row.volumeError = relativeError(row.volume, out.exact.volume, extent * extent * extent);
        }
        if (!out.rows.empty()) {
            const ConvergenceRow& previous = out.rows.back();
            const double refinement = std::log(double(level - 1) / double(previous.level - 1));
            row.areaOrder = observedOrder(previous.areaError, row.areaError, refinement);
            row.volumeOrder = observedOrder(previous.volumeError, row.volumeError, refinement);
        }
        out.rows.push_back(row);
    }

    CheckResult& check = out.check;
    check.name = "convergence";
    if (out.rows.size() < 3) {
        check.passed = true;
        check.summary = fmt::format("not checked: only {} levels fit the vertex budget for a {} x {} net",
                                    out.rows.size(), net.rows(), net.cols());
        return out;
    }
    // Judged on the finest pair, where the leading h^2 term dominates; an error
    // already at rounding level cannot show an order and passes.
    const ConvergenceRow& last = out.rows.back();
    const int previousLevel = out.rows[out.rows.size() - 2].level;
    const auto ok = [&](double order, double error) {
        return (order >= tolerances.minOrder && order <= tolerances.maxOrder) || error < 1e-7;
    };
    check.passed = ok(last.areaOrder, last.areaError) && (!closed || ok(last.volumeOrder, last.volumeError));
    check.summary =
        closed ? fmt::format("observed order {:.3f} (area) and {:.3f} (volume) from level {} to {}, expected {}..{}",
                             last.areaOrder, last.volumeOrder, previousLevel, last.level, tolerances.minOrder,
                             tolerances.maxOrder)
               : fmt::format("observed order {:.3f} (area; an open surface encloses no volume) from level {} to {}, "
                             "expected {}..{}",
                             last.areaOrder, previousLevel, last.level, tolerances.minOrder, tolerances.maxOrder);
    check.figures = {{"area_order", last.areaOrder},        {"volume_order", last.volumeOrder},
                     {"finest_area_error", last.areaError}, {"finest_volume_error", last.volumeError},
                     {"exact_area", out.exact.area},        {"exact_volume", out.exact.volume}};
    return out;
}

Convergence checkConvergence(const ControlNet& net, const SampleSource& source, const Tolerances& tolerances,
                             std::vector<int> levels) {
    const auto meshAt = [&](int level) { return toPolyData(buildSurfaceMesh(source(net, level))); };
    return convergenceOf(net, integrate(net), true, meshAt, tolerances, std::move(levels));
}

}  // namespace donut::reference
