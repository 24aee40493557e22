#include "benchmarks/occt_peer.h"

#include "cad/occt_surface.h"
#include "engine/base/error.h"
#include "engine/base/worst_error.h"
#include "engine/surface/nurbs_grid.h"
#include "reference/adaptive_check.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Version.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>

namespace donut::bench {

// Named, not anonymous: OcctSurface::Impl holds these (a unity build would warn, -Wsubobject-linkage).
namespace occt_peer_detail {

// One direction's non-empty spans as [start, end] of the knot domain.
struct DirectionSpans {
    std::vector<double> start, end;

    DirectionSpans(const SplineDirection& direction, int points) {
        const std::vector<double> t = breakpoints(direction, points);
        for (const int s : nonEmptySpans(direction, points)) start.push_back(t[std::size_t(s)]), end.push_back(t[std::size_t(s) + 1]);
    }
    // The patch holding x (the first whose end reaches it; clamped to the domain) and x's local parameter.
    std::pair<int, double> locate(double x) const {
        x = std::clamp(x, start.front(), end.back());
        const auto it = std::lower_bound(end.begin(), end.end(), x);
        const int p = int(std::min<std::ptrdiff_t>(it - end.begin(), std::ptrdiff_t(end.size()) - 1));
        const std::size_t i = std::size_t(p);
        return {p, std::clamp((x - start[i]) / (end[i] - start[i]), 0.0, 1.0)};
    }
    double at(int patch, double local) const {
        const std::size_t i = std::size_t(patch);
        return start[i] + local * (end[i] - start[i]);
    }
    double length(int patch) const { return end[std::size_t(patch)] - start[std::size_t(patch)]; }
};

int hardwareThreads() { return std::max(1, int(std::thread::hardware_concurrency())); }

}  // namespace occt_peer_detail

using occt_peer_detail::DirectionSpans;
using occt_peer_detail::hardwareThreads;

std::pair<PatchId, glm::dvec2> locateInPatch(const ControlNet& net, glm::dvec2 x) {
    const auto [row, u] = DirectionSpans(net.uDirection(), net.rows()).locate(x.x);
    const auto [col, v] = DirectionSpans(net.vDirection(), net.cols()).locate(x.y);
    return {PatchId{row, col}, {u, v}};
}

KnotParameter knotParameter(const ControlNet& net, PatchId patch, double u, double v) {
    const DirectionSpans rows(net.uDirection(), net.rows()), cols(net.vDirection(), net.cols());
    return {{rows.at(patch.row, u), cols.at(patch.col, v)}, {rows.length(patch.row), cols.length(patch.col)}};
}

namespace {

// OCCT's index of the distinct knot each patch's span starts at (LocalD1's FromK1).
std::vector<int> firstKnots(const TColStd_Array1OfReal& knots, const DirectionSpans& spans) {
    std::vector<int> first;
    for (const double start : spans.start) {
        int k = knots.Lower();
        while (k < knots.Upper() - 1 && knots(k + 1) <= start) ++k;
        first.push_back(k);
    }
    return first;
}

OcctPoint donutTerms(const gp_Pnt& p, const gp_Vec& dx, const gp_Vec& dy, double lu, double lv) {
    return {{p.X(), p.Y(), p.Z()}, {dx.X() * lu, dx.Y() * lu, dx.Z() * lu}, {dy.X() * lv, dy.Y() * lv, dy.Z() * lv}};
}

}  // namespace

struct OcctSurface::Impl {
    Handle(Geom_BSplineSurface) surface;
    DirectionSpans rows, cols;
    std::vector<int> rowKnots, colKnots;
};

OcctSurface::OcctSurface(const ControlNet& net)
    : impl_(new Impl{toOcctSurface(net), {net.uDirection(), net.rows()}, {net.vDirection(), net.cols()}, {}, {}}) {
    impl_->rowKnots = firstKnots(impl_->surface->UKnots(), impl_->rows);
    impl_->colKnots = firstKnots(impl_->surface->VKnots(), impl_->cols);
}
OcctSurface::~OcctSurface() = default;

// LocalD1 on the patch's own span: at a crease (a triple knot) D1 would take the span after it.
OcctPoint OcctSurface::at(PatchId patch, double u, double v) const {
    gp_Pnt p;
    gp_Vec dx, dy;
    const int ku = impl_->rowKnots[std::size_t(patch.row)], kv = impl_->colKnots[std::size_t(patch.col)];
    impl_->surface->LocalD1(impl_->rows.at(patch.row, u), impl_->cols.at(patch.col, v), ku, ku + 1, kv, kv + 1, p, dx, dy);
    return donutTerms(p, dx, dy, impl_->rows.length(patch.row), impl_->cols.length(patch.col));
}

OcctPoint OcctSurface::atOwner(PatchId patch, double u, double v) const {
    gp_Pnt p;
    gp_Vec dx, dy;
    impl_->surface->D1(impl_->rows.at(patch.row, u), impl_->cols.at(patch.col, v), p, dx, dy);
    return donutTerms(p, dx, dy, impl_->rows.length(patch.row), impl_->cols.length(patch.col));
}

namespace {

// D1 at every vertex of netGrid, the ring rows split over `threads` (one thread: no std::thread).
class OcctD1Evaluator final : public SurfaceEvaluator {
public:
    explicit OcctD1Evaluator(int threads) : threads_(threads > 0 ? threads : hardwareThreads()) {}

    void prepare(const ControlNet& net, int level) override {
        surface_.emplace(net);
        samples_.resize(netGrid(net, level));
        run();
    }
    void run() override {
        const int rings = samples_.grid.ringCount();
        if (threads_ == 1) return evaluateRings(0, rings);
        std::vector<std::jthread> workers;
        for (int t = 0; t < threads_; ++t)
            workers.emplace_back([this, t, rings] { evaluateRings(rings * t / threads_, rings * (t + 1) / threads_); });
    }
    SurfaceSamples result() override { return samples_; }
    std::size_t bytesWritten() const override { return samples_.grid.vertexCount() * bytesPerSurfaceVertex; }

private:
    // The patch owning grid line `line` and the local parameter there (evaluateNetGrid's rule).
    static std::pair<int, double> owner(int line, int patches, int span) {
        const int patch = std::min(line / span, patches - 1);
        return {patch, double(line - patch * span) / double(span)};
    }
    void evaluateRings(int first, int last) {
        const SurfaceGrid& g = samples_.grid;
        for (int a = first; a < last; ++a) {
            const auto [row, u] = owner(a, g.rows, g.span());
            for (int b = 0; b < g.tubeCount(); ++b) {
                const auto [col, v] = owner(b, g.cols, g.span());
                const OcctPoint s = surface_->atOwner({row, col}, u, v);
                const std::size_t i = g.globalIndex(a, b);
                samples_.positions[i] = glm::vec4(glm::vec3(s.position), 1.0f);
                samples_.tangentsU[i] = glm::vec4(glm::vec3(s.du), 0.0f);
                samples_.tangentsV[i] = glm::vec4(glm::vec3(s.dv), 0.0f);
            }
        }
    }

    int threads_;
    std::optional<OcctSurface> surface_;
    SurfaceSamples samples_;
};

}  // namespace

std::unique_ptr<SurfaceEvaluator> createOcctD1Evaluator(int threads) { return std::make_unique<OcctD1Evaluator>(threads); }

void addOcctEvaluators(std::vector<EvaluatorEntry>& entries) {
    // OCCT's D1 costs about what the exact reference does: the largest sizes would take minutes a repetition.
    constexpr std::size_t maxVertices = 4'300'000;
    entries.push_back({"occt_d1", fmt::format("{}: Geom_BSplineSurface::D1 per vertex (toOcctSurface), one thread",
                                              occtVersion()),
                       EvaluatorKind::cpu, maxVertices, [](const std::string&) { return createOcctD1Evaluator(1); }});
    entries.push_back({"occt_d1_parallel", "the same, the ring rows split over every hardware thread", EvaluatorKind::cpu,
                       maxVertices, [](const std::string&) { return createOcctD1Evaluator(0); }});
}

ParameterMesh occtBRepMesh(const ControlNet& net, double deflection) {
    const Handle(Geom_BSplineSurface) surface = toOcctSurface(net);
    BRepBuilderAPI_MakeFace make(surface, 1e-7);
    if (!make.IsDone()) throw Error("OpenCASCADE could not make a face of the net's surface");
    const TopoDS_Face face = make.Face();
    BRepMesh_IncrementalMesh mesher(face, deflection, Standard_False, 0.5, Standard_True);
    TopLoc_Location location;
    const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
    if (triangulation.IsNull() || !triangulation->HasUVNodes())
        throw Error(fmt::format("BRepMesh made no triangulation with parameters at deflection {}", deflection));
    ParameterMesh mesh;
    for (int i = 1; i <= triangulation->NbNodes(); ++i) {
        const gp_Pnt p = triangulation->Node(i).Transformed(location.Transformation());
        const gp_Pnt2d uv = triangulation->UVNode(i);
        mesh.positions.push_back({p.X(), p.Y(), p.Z()});
        mesh.parameters.push_back({uv.X(), uv.Y()});
    }
    for (int i = 1; i <= triangulation->NbTriangles(); ++i) {
        int a = 0, b = 0, c = 0;
        triangulation->Triangle(i).Get(a, b, c);
        mesh.triangles.push_back({std::uint32_t(a - 1), std::uint32_t(b - 1), std::uint32_t(c - 1)});
    }
    return mesh;
}

namespace {

// The distance from p to the surface near knot parameter x: Gauss-Newton on |S(x) - p|, 12 steps at most.
double closestDistance(const Geom_BSplineSurface& surface, const gp_Pnt& p, glm::dvec2 x) {
    double u1 = 0, u2 = 0, v1 = 0, v2 = 0;
    surface.Bounds(u1, u2, v1, v2);
    gp_Pnt s;
    gp_Vec su, sv;
    for (int step = 0; step < 12; ++step) {
        surface.D1(x.x, x.y, s, su, sv);
        const gp_Vec r(s, p);
        const double a = su.Dot(su), b = su.Dot(sv), c = sv.Dot(sv), det = a * c - b * b;
        if (!(det > 0)) break;
        const double du = (c * su.Dot(r) - b * sv.Dot(r)) / det, dv = (a * sv.Dot(r) - b * su.Dot(r)) / det;
        x = {std::clamp(x.x + du, u1, u2), std::clamp(x.y + dv, v1, v2)};
        if (std::abs(du) + std::abs(dv) < 1e-14 * (u2 - u1 + v2 - v1)) break;
    }
    return s.Distance(p);
}

// The largest closest-point distance of the triangle's samples (the sampler's barycentric points).
double worstClosestDistance(const Geom_BSplineSurface& surface, const ParameterMesh& mesh,
                            const std::array<std::uint32_t, 3>& t) {
    constexpr int n = reference::checkSampleDensity;
    WorstError worst;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
            const int k = n - i - j;
            if (i == n || j == n || k == n) continue;
            const double a = double(i) / n, b = double(j) / n, c = double(k) / n;
            const glm::dvec3 q = a * mesh.positions[t[0]] + b * mesh.positions[t[1]] + c * mesh.positions[t[2]];
            const glm::dvec2 x = a * mesh.parameters[t[0]] + b * mesh.parameters[t[1]] + c * mesh.parameters[t[2]];
            worst.add(closestDistance(surface, gp_Pnt(q.x, q.y, q.z), x));
        }
    return worst.value();
}

}  // namespace

MeshDeviation meshDeviation(const ControlNet& net, const ParameterMesh& mesh, double tolerance) {
    const ExactSurface exact = reference::referenceSurface(net);
    const reference::LocateParameter locate = [&net](glm::dvec2 x) { return locateInPatch(net, x); };
    const Handle(Geom_BSplineSurface) surface = toOcctSurface(net);
    MeshDeviation out;
    Deviation& all = out.deviation;
    all.perPatch.assign(std::size_t(net.patchCount()), 0.0);
    for (const auto& [a, b, c] : mesh.triangles) {
        Deviation one;  // this triangle's worst; the per-patch worst carried through it
        one.perPatch = std::move(all.perPatch);
        reference::addTriangleDeviation({mesh.positions[a], mesh.positions[b], mesh.positions[c]},
                                        {mesh.parameters[a], mesh.parameters[b], mesh.parameters[c]}, locate, exact,
                                        net.patchCols(), one);
        all.perPatch = std::move(one.perPatch);
        all.samples += one.samples;
        if (!(one.worst <= tolerance)) {
            ++out.trianglesOver;
            const double closest = worstClosestDistance(*surface, mesh, {a, b, c});
            out.trianglesOverClosest += closest <= tolerance ? 0u : 1u;
            out.worstClosest = worseError(out.worstClosest, closest);
        }
        if (isWorseError(one.worst, all.worst)) all.worst = one.worst, all.patch = one.patch, all.u = one.u, all.v = one.v;
    }
    return out;
}

Deviation adaptiveDeviation(const ControlNet& net, const AdaptiveTessellation& tessellation) {
    return reference::checkDeviation(net, tessellation);
}

std::string occtVersion() { return "OpenCASCADE " OCC_VERSION_COMPLETE; }

}  // namespace donut::bench
