// Adaptive meshing of every kind of net (issue 36 item 5): the presets and
// random nets of all 16 kinds, judged by the independent NURBS reference
// (reference/nurbs_reference.h, global-parameter Cox-de Boor): the chosen
// mesh within the tolerance at samples the chooser did not use, the boundary
// loops the closures give, no crack along patch edges, boundaries and creases,
// and the curvature bounds above the reference's second derivatives.
#include "engine/base/worst_error.h"
#include "engine/adaptive/adaptive_levels.h"
#include "engine/adaptive/adaptive_topology.h"
#include "engine/mesh/adaptive_mesh.h"
#include "engine/surface/control_net.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/spline_direction.h"
#include "reference/adaptive_check.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/reference/nurbs_test_support.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace donut;

namespace {

// The reference's surface at the engine's (patch, local u, local v): the span the patch is, its own polynomial
// (a barycentric sample's parameter may round a few 1e-18 outside [0, 1]).
ExactSurface independentSurface(const ControlNet& net) {
    return [&net, ref = test::asReference(net)](PatchId patch, double u, double v) {
        return reference::evaluateNurbsSpan(ref, net.patchRowSpan(patch.row), net.patchColSpan(patch.col),
                                            std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0))
            .position;
    };
}

bool openU(const ControlNet& net) { return net.uDirection().closure == Closure::clamped; }
bool openV(const ControlNet& net) { return net.vDirection().closure == Closure::clamped; }

std::string describe(const ControlNet& net) {
    return fmt::format("{} x {} net, u {}, v {}, {}", net.rows(), net.cols(), openU(net) ? "clamped" : "periodic",
                       openV(net) ? "clamped" : "periodic", net.rational() ? "rational" : "non-rational");
}

// The boundary loops the closures give: none closed, 2 open one way (a tube), 1 open both (a sheet).
std::size_t expectedLoops(const ControlNet& net) {
    return openU(net) && openV(net) ? 1u : openU(net) || openV(net) ? 2u : 0u;
}

struct Topology {
    std::size_t edges = 0, boundaryEdges = 0, overused = 0, sameWay = 0, loops = 0;
    long long euler = 0;
    std::vector<std::uint32_t> boundaryVertices;
};

// Counted here from the faces, apart from adaptive_check's: each undirected edge's uses each way (a crease's
// copies of a vertex as the vertex: one point).
Topology topologyOf(const AdaptiveTessellation& tessellation) {
    const SurfaceMesh& mesh = tessellation.mesh;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<int, int>> uses;
    const auto add = [&](std::uint32_t a, std::uint32_t b) {
        a = tessellation.layoutVertex(a), b = tessellation.layoutVertex(b);
        auto& use = uses[{std::min(a, b), std::max(a, b)}];
        ++(a < b ? use.first : use.second);
    };
    for (const auto& q : mesh.quads)
        for (std::size_t k = 0; k < 4; ++k) add(q[k], q[(k + 1) % 4]);
    for (const auto& f : mesh.triangles)
        for (std::size_t k = 0; k < 3; ++k) add(f[k], f[(k + 1) % 3]);
    Topology t;
    t.edges = uses.size();
    std::map<std::uint32_t, std::uint32_t> parent;  // union-find over boundary vertices: the loops
    const auto find = [&](std::uint32_t x) {
        while (parent.at(x) != x) x = parent.at(x);
        return x;
    };
    for (const auto& [edge, use] : uses) {
        if (use.first + use.second > 2) ++t.overused;
        if (use.first > 1 || use.second > 1) ++t.sameWay;
        if (use.first + use.second != 1) continue;
        ++t.boundaryEdges;
        for (const std::uint32_t v : {edge.first, edge.second})
            if (parent.try_emplace(v, v).second) t.boundaryVertices.push_back(v);
        parent[find(edge.first)] = find(edge.second);
    }
    for (const auto& [x, up] : parent) t.loops += x == up ? 1u : 0u;
    t.euler = static_cast<long long>(mesh.positions.size() - tessellation.creaseCopyOf.size()) -
              static_cast<long long>(t.edges) +
              static_cast<long long>(mesh.quads.size() + mesh.triangles.size());
    return t;
}

// Every face corner on the reference surface at its face's (patch, uv): a vertex two patches share (a patch
// edge, a crease) lies on both, so the mesh has no crack there. The worst distance over the extent.
double worstCornerOffSurface(const ControlNet& net, const AdaptiveTessellation& t) {
    const ExactSurface exact = independentSurface(net);
    double worst = 0.0;
    for (int p = 0; p < t.levels.patchCount(); ++p) {
        const PatchId patch{p / t.levels.cols, p % t.levels.cols};
        forEachPatchFace(t.levels, t.offsets, p, [&](const AdaptiveFace& f) {
            for (int k = 0; k < f.corners; ++k) {
                const glm::dvec2 uv = f.uv[std::size_t(k)];
                const glm::dvec3 vertex(t.mesh.positions[f.index[std::size_t(k)]]);
                worst = worseError(worst, glm::length(vertex - exact(patch, uv.x, uv.y)));
            }
        });
    }
    return worst / net.extent();
}

// Whether the vertex's parameter is on the domain's boundary (an open direction's first or last).
bool onDomainBoundary(const ControlNet& net, const AdaptiveVertex& v) {
    const PatchId patch = net.patch(v.patch);
    return (openU(net) && ((patch.row == 0 && v.u == 0.0) || (patch.row == net.patchRows() - 1 && v.u == 1.0))) ||
           (openV(net) && ((patch.col == 0 && v.v == 0.0) || (patch.col == net.patchCols() - 1 && v.v == 1.0)));
}

// The packed layout's vertices, then the crease copies, each at its vertex's position bit for bit.
void checkCreaseCopies(const AdaptiveTessellation& t) {
    const std::uint32_t layout = adaptiveVertexOffsets(t.levels).back();
    REQUIRE(t.mesh.positions.size() == std::size_t(layout) + t.creaseCopyOf.size());
    REQUIRE(t.vertices.size() == t.mesh.positions.size());
    for (std::size_t k = 0; k < t.creaseCopyOf.size(); ++k) {
        REQUIRE(t.creaseCopyOf[k] < layout);
        CHECK(t.mesh.positions[layout + k] == t.mesh.positions[t.creaseCopyOf[k]]);
    }
}

// The worst angle, in degrees, between a face corner's vertex normal and the reference's normal of the
// face's own patch at the corner (du x dv, oriented as the mesh), where that normal is defined.
double worstCornerNormalDegrees(const ControlNet& net, const AdaptiveTessellation& t) {
    const reference::NurbsNet ref = test::asReference(net);
    double worst = 0.0;
    // The mesh's faces are forEachPatchFace's, in order, with crease copies in place of some corners.
    std::size_t quad = 0, triangle = 0;
    for (int p = 0; p < t.levels.patchCount(); ++p) {
        const PatchId patch = net.patch(p);
        forEachPatchFace(t.levels, t.offsets, p, [&](const AdaptiveFace& f) {
            const std::uint32_t* corners = f.corners == 4 ? t.mesh.quads[quad++].data() : t.mesh.triangles[triangle++].data();
            for (int k = 0; k < f.corners; ++k) {
                const std::uint32_t original = f.index[std::size_t(k)];
                // The mesh's corner standing for it: itself or its crease copy.
                std::uint32_t drawn = original;
                for (int c = 0; c < f.corners; ++c)
                    if (t.layoutVertex(corners[c]) == original) drawn = corners[c];
                const glm::dvec2 uv = f.uv[std::size_t(k)];
                const reference::NurbsPoint s = reference::evaluateNurbsSpan(
                    ref, net.patchRowSpan(patch.row), net.patchColSpan(patch.col), uv.x, uv.y);
                const glm::dvec3 cross = glm::cross(s.du, s.dv);
                if (!(glm::length(cross) > 1e-6 * glm::length(s.du) * glm::length(s.dv))) continue;
                const glm::dvec3 exact = double(t.mesh.orientation) * glm::normalize(cross);
                const double cosine = std::clamp(glm::dot(exact, glm::dvec3(t.mesh.normals[drawn])), -1.0, 1.0);
                worst = worseError(worst, std::acos(cosine) * 180.0 / 3.14159265358979323846);
            }
        });
    }
    return worst;
}

// The whole judgement of one chosen mesh, with the boundary loops the surface has.
void checkChosenMesh(const ControlNet& net, double tolerance, std::size_t loops) {
    INFO(describe(net) << ", tolerance " << tolerance);
    const AdaptiveChoice choice = chooseAdaptive(net, tolerance);
    const AdaptiveTessellation& t = choice.tessellation;
    // Within the tolerance against the reference, at samples the chooser (density 12) did not take (7 is
    // prime to 12: only the corners are shared).
    const Deviation d = measureDeviation(t, independentSurface(net), 7);
    INFO("worst " << d.worst << " at patch (" << d.patch.row << ", " << d.patch.col << ") u " << d.u << " v " << d.v);
    CHECK(d.worst <= tolerance);
    // The boundary the closures give: open edges used once, every other twice, once each way.
    const Topology top = topologyOf(t);
    CHECK(top.overused == 0);
    CHECK(top.sameWay == 0);
    CHECK(top.loops == loops);
    CHECK(top.euler == (loops == 1 ? 1 : 0));  // a disc, else a torus or an annulus
    if (loops == 0) CHECK(top.boundaryEdges == 0);
    // Each open end has as many boundary edges as its patches' boundary levels give.
    std::size_t expectedBoundaryEdges = 0;
    const AdaptiveLevels& l = t.levels;
    for (int c = 0; c < l.cols && l.openU; ++c)
        expectedBoundaryEdges += std::size_t(l.sideLevel(l.patchIndex(0, c), 0) - 1) +
                                 std::size_t(l.sideLevel(l.patchIndex(l.rows - 1, c), 1) - 1);
    for (int r = 0; r < l.rows && l.openV; ++r)
        expectedBoundaryEdges += std::size_t(l.sideLevel(l.patchIndex(r, 0), 2) - 1) +
                                 std::size_t(l.sideLevel(l.patchIndex(r, l.cols - 1), 3) - 1);
    CHECK(top.boundaryEdges == expectedBoundaryEdges);
    // Boundary vertices on the boundary curve: at its parameters, on the reference there.
    const ExactSurface exact = independentSurface(net);
    std::size_t offDomain = 0;
    double offCurve = 0.0;
    for (const std::uint32_t i : top.boundaryVertices) {
        const AdaptiveVertex& v = t.vertices[i];
        if (!onDomainBoundary(net, v)) ++offDomain;
        offCurve = worseError(offCurve, glm::length(glm::dvec3(t.mesh.positions[i]) - exact(net.patch(v.patch), v.u, v.v)));
    }
    CHECK(offDomain == 0);
    CHECK(offCurve / net.extent() <= 1e-6);
    // No crack: every face corner on the surface of its own patch.
    CHECK(worstCornerOffSurface(net, t) <= 1e-6);
    CHECK(t.triangleCount() == adaptiveTriangleCount(t.levels));
    checkCreaseCopies(t);
}

}  // namespace

TEST_CASE("nurbs adaptive: every preset's chosen mesh meets the tolerance against the reference, crack-free, with "
          "its boundary loops") {
    for (const char* name : {"torus", "tube", "sheet", "crease"}) {
        const ControlNet net = *presetNet(name);
        INFO(name);
        checkChosenMesh(net, 1e-3 * net.extent(), expectedLoops(net));
    }
}

TEST_CASE("nurbs adaptive: random nets of all 16 kinds meet the tolerance against the reference, crack-free, with "
          "their boundary loops") {
    unsigned seed = 360;
    for (const NurbsKind& kind : allNurbsKinds()) {
        const ControlNet net = randomNurbsNet(kind, ++seed);
        INFO("seed " << seed << ", uniform " << kind.uniform);
        checkChosenMesh(net, 2e-3 * net.extent(), expectedLoops(net));
    }
}

TEST_CASE("nurbs adaptive: random levels on open nets give one boundary per open end and no crack") {
    std::mt19937 rng(36);
    unsigned seed = 3600;
    for (const NurbsKind& kind : allNurbsKinds()) {
        const ControlNet net = randomNurbsNet(kind, ++seed);
        INFO(describe(net));
        std::uniform_int_distribution<int> level(2, 7);
        std::vector<LevelRequest> requested;
        for (int p = 0; p < net.patchCount(); ++p) requested.push_back({level(rng), level(rng)});
        const AdaptiveTessellation t = tessellateAdaptive(net, levelsFromRequests(net, requested));
        const Topology top = topologyOf(t);
        CHECK(top.overused == 0);
        CHECK(top.sameWay == 0);
        CHECK(top.loops == expectedLoops(net));
        CHECK(top.euler == (openU(net) && openV(net) ? 1 : 0));
        for (const std::uint32_t i : top.boundaryVertices) CHECK(onDomainBoundary(net, t.vertices[i]));
        CHECK(worstCornerOffSurface(net, t) <= 1e-6);
        CHECK(t.triangleCount() == adaptiveTriangleCount(t.levels));
        // Every vertex is used by a face.
        std::vector<bool> used(t.mesh.positions.size(), false);
        for (const auto& q : t.mesh.quads)
            for (const std::uint32_t i : q) used[i] = true;
        for (const auto& f : t.mesh.triangles)
            for (const std::uint32_t i : f) used[i] = true;
        CHECK(std::count(used.begin(), used.end(), false) == 0);
    }
}

TEST_CASE("nurbs adaptive: the curvature bounds hold the reference's second derivatives, patch and squares") {
    // The reference's global second derivatives times the span lengths are the patch's local ones.
    unsigned seed = 3700;
    for (const NurbsKind& kind : allNurbsKinds())
        for (int trial = 0; trial < 3; ++trial) {
            const ControlNet net = randomNurbsNet(kind, ++seed);
            const reference::NurbsNet ref = test::asReference(net);
            INFO(describe(net) << ", seed " << seed);
            double worstRatio = 0.0;  // the largest |derivative| over its bound
            for (int p = 0; p < net.patchCount(); ++p) {
                const PatchId patch = net.patch(p);
                const int su = net.patchRowSpan(patch.row), sv = net.patchColSpan(patch.col);
                const double lu = test::spanLength(net.uDirection(), net.rows(), su);
                const double lv = test::spanLength(net.vDirection(), net.cols(), sv);
                const LocalCurvature local = localCurvature(net, patch);
                constexpr int steps = 16;  // two samples a square each way, its sides included
                for (int i = 0; i <= steps; ++i)
                    for (int j = 0; j <= steps; ++j) {
                        const double u = double(i) / steps, v = double(j) / steps;
                        const reference::NurbsPoint s = reference::evaluateNurbsSpan(ref, su, sv, u, v);
                        const double uu = glm::length(s.duu) * lu * lu, uv = glm::length(s.duv) * lu * lv,
                                     vv = glm::length(s.dvv) * lv * lv;
                        // Every square this sample is in (a side belongs to both).
                        for (int a = std::max(0, (i - 1) / 2); a <= std::min(localCells - 1, i / 2); ++a)
                            for (int b = std::max(0, (j - 1) / 2); b <= std::min(localCells - 1, j / 2); ++b) {
                                const PatchCurvature& m = local.cells[std::size_t(a * localCells + b)];
                                for (const auto& [value, bound] : {std::pair{uu, m.uu}, {uv, m.uv}, {vv, m.vv}})
                                    worstRatio = worseError(worstRatio, value / std::max(bound, 1e-300));
                            }
                        for (const auto& [value, bound] :
                             {std::pair{uu, local.patch.uu}, {uv, local.patch.uv}, {vv, local.patch.vv}})
                            worstRatio = worseError(worstRatio, value / std::max(bound, 1e-300));
                    }
            }
            CHECK(worstRatio <= 1.0 + 1e-9);
        }
}

TEST_CASE("nurbs adaptive: donut check --deflection on open nets reports their boundary and passes") {
    for (const char* name : {"tube", "sheet"}) {
        const ControlNet net = *presetNet(name);
        INFO(name);
        const reference::AdaptiveReport report = reference::buildAdaptiveReport(net, 2e-3 * net.extent());
        CHECK(report.passed());
        const auto boundary = std::find_if(report.checks.begin(), report.checks.end(),
                                           [](const reference::CheckResult& c) { return c.name == "mesh.boundary"; });
        REQUIRE(boundary != report.checks.end());
        CHECK(boundary->figure("boundary_loops") == double(expectedLoops(net)));
        CHECK(report.deviation.worst <= report.tolerance);
        CHECK(report.uniformLevel > 0);
    }
}

TEST_CASE("nurbs adaptive: donut check's open-surface checks fail on a hole, a flipped face and a moved boundary") {
    const ControlNet net = *presetNet("tube");
    const AdaptiveTessellation good = chooseAdaptive(net, 2e-3 * net.extent()).tessellation;
    REQUIRE(reference::checkOpenBoundary(net, good).passed);
    REQUIRE(reference::checkOpenOrientation(good).passed);
    AdaptiveTessellation hole = good;  // one face fewer: a third boundary loop
    hole.mesh.triangles.erase(hole.mesh.triangles.begin() + std::ptrdiff_t(hole.mesh.triangles.size() / 2));
    CHECK_FALSE(reference::checkOpenBoundary(net, hole).passed);
    AdaptiveTessellation flipped = good;  // one face wound the other way
    std::swap(flipped.mesh.triangles.front()[1], flipped.mesh.triangles.front()[2]);
    CHECK_FALSE(reference::checkOpenBoundary(net, flipped).passed);
    AdaptiveTessellation inward = good;  // the normals turned against the winding
    for (glm::vec3& n : inward.mesh.normals) n = -n;
    CHECK_FALSE(reference::checkOpenOrientation(inward).passed);
    REQUIRE(openV(net));  // the tube: clamped along (v), so v = 0 of patch col 0 is a boundary
    AdaptiveTessellation moved = good;  // a boundary vertex off the boundary curve
    for (std::size_t i = 0; i < moved.vertices.size(); ++i)
        if (moved.vertices[i].v == 0.0 && moved.vertices[i].patch % moved.levels.cols == 0 && i > 0) {
            moved.mesh.positions[i] += glm::vec3(0.0f, 0.0f, 1e-3f);
            break;
        }
    CHECK_FALSE(reference::checkOpenBoundary(net, moved).passed);
}


TEST_CASE("nurbs adaptive: a welded clamped direction is closed: its ends share one row of vertices") {
    unsigned seed = 3800;
    for (const bool rational : {false, true})
        for (const Closure v : {Closure::periodic, Closure::clamped}) {
            const ControlNet net = test::weldRows(randomNurbsNet({Closure::clamped, v, false, rational}, ++seed));
            // Welded in u: none where v is periodic (a torus), 2 where it is clamped (a tube).
            checkChosenMesh(net, 2e-3 * net.extent(), v == Closure::periodic ? 0u : 2u);
        }
}

TEST_CASE("nurbs adaptive: texture coordinates follow the knot domain, 0 to 1 along an open direction") {
    for (const char* name : {"torus", "tube", "sheet", "crease"}) {
        const ControlNet net = *presetNet(name);
        INFO(name);
        const AdaptiveTessellation t = chooseAdaptive(net, 2e-3 * net.extent()).tessellation;
        const std::vector<glm::vec2> st = adaptiveNetTexCoords(net, t);
        REQUIRE(st.size() == t.vertices.size());
        // The global parameter's place in [t_0, t_S], from the breakpoints here.
        const auto fraction = [](const SplineDirection& d, int points, int span, double local) {
            const std::vector<double> b = breakpoints(d, points);
            const double x = b[std::size_t(span)] + local * (b[std::size_t(span) + 1] - b[std::size_t(span)]);
            return (x - b.front()) / (b.back() - b.front());
        };
        double worst = 0.0;
        for (std::size_t i = 0; i < st.size(); ++i) {
            const AdaptiveVertex& v = t.vertices[i];
            const PatchId patch = net.patch(v.patch);
            double s = fraction(net.uDirection(), net.rows(), net.patchRowSpan(patch.row), v.u);
            double tt = fraction(net.vDirection(), net.cols(), net.patchColSpan(patch.col), v.v);
            if (!openU(net) && s >= 1.0) s -= 1.0;  // around a closed direction: [0, 1)
            if (!openV(net) && tt >= 1.0) tt -= 1.0;
            worst = worseErrors({worst, std::abs(double(st[i].x) - s), std::abs(double(st[i].y) - tt)});
        }
        CHECK(worst <= 1e-6);
    }
}

TEST_CASE("nurbs adaptive: vertex normals are the reference's on each side of a crease, within 0.5 degrees") {
    for (const char* name : {"torus", "tube", "sheet", "crease"}) {
        const ControlNet net = *presetNet(name);
        INFO(name);
        const AdaptiveTessellation t = chooseAdaptive(net, 2e-3 * net.extent()).tessellation;
        checkCreaseCopies(t);
        CHECK(worstCornerNormalDegrees(net, t) <= 0.5);
        // Only the crease is split (the torus's triple knots are smooth).
        CHECK((t.creaseCopyOf.empty()) == (std::string(name) != "crease"));
    }
}

TEST_CASE("nurbs adaptive: measureUniformDeviation of any net is the uniform grid's deviation worked out here") {
    for (const char* name : {"torus", "sheet", "crease"}) {
        const ControlNet net = *presetNet(name);
        const ExactSurface exact = independentSurface(net);
        constexpr int level = 5, density = 7;
        // Each patch's level x level grid of reference points (rounded to float, as a mesh stores them), each
        // cell on both diagonals, sampled at (i, j, k) / density against the reference.
        double worst = 0.0;
        for (int p = 0; p < net.patchCount(); ++p) {
            const PatchId patch = net.patch(p);
            const auto corner = [&](int i, int j) {
                return glm::dvec3(glm::vec3(exact(patch, double(i) / (level - 1), double(j) / (level - 1))));
            };
            for (int i = 0; i + 1 < level; ++i)
                for (int j = 0; j + 1 < level; ++j) {
                    const std::array<glm::dvec3, 4> c{corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)};
                    const std::array<glm::dvec2, 4> uv{glm::dvec2(i, j), glm::dvec2(i + 1, j), glm::dvec2(i + 1, j + 1),
                                                       glm::dvec2(i, j + 1)};
                    for (const auto& [a, b, e] : {std::array{0, 1, 2}, std::array{0, 2, 3}, std::array{0, 1, 3}, std::array{1, 2, 3}})
                        for (int x = 0; x <= density; ++x)
                            for (int y = 0; x + y <= density; ++y) {
                                const double wa = double(x) / density, wb = double(y) / density, we = 1.0 - wa - wb;
                                const glm::dvec3 point = wa * c[std::size_t(a)] + wb * c[std::size_t(b)] + we * c[std::size_t(e)];
                                const glm::dvec2 at = (wa * uv[std::size_t(a)] + wb * uv[std::size_t(b)] + we * uv[std::size_t(e)]) /
                                                      double(level - 1);
                                worst = worseError(worst, glm::length(point - exact(patch, at.x, at.y)));
                            }
                }
        }
        const Deviation engine = measureUniformDeviation(net, level, exact, density);
        INFO(name << ": here " << worst << ", measureUniformDeviation " << engine.worst);
        CHECK(worst > 1e-4 * net.extent());  // a real deviation, not rounding
        CHECK(std::abs(engine.worst - worst) <= 1e-6 * net.extent());
    }
}
