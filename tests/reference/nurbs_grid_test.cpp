// Nets of every kind evaluated on the CPU into the grid layout
// (engine/surface/nurbs_grid.h) and meshed (engine/mesh/surface_mesh.h):
// vertices and normals against the independent reference, and the mesh's
// boundary loops counted from its own faces.
#include "engine/mesh/surface_mesh.h"
#include "engine/surface/nurbs_grid.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/reference/nurbs_grid_check.h"
#include "tests/reference/nurbs_test_support.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <utility>

using namespace donut;

namespace {

struct EdgeCounts {
    int boundaryLoops = 0;
    bool manifold = true;    // no edge in more than two faces
    bool consistent = true;  // each interior edge once in each direction
};

// From the faces alone: the undirected edges used once are the boundary;
// their connected pieces are the loops.
EdgeCounts countEdges(const SurfaceMesh& mesh) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& q : mesh.quads)
        for (std::size_t k = 0; k < 4; ++k) ++directed[{q[k], q[(k + 1) % 4]}];
    EdgeCounts counts;
    std::map<std::uint32_t, std::vector<std::uint32_t>> boundary;
    for (const auto& [edge, n] : directed) {
        const int back = directed.count({edge.second, edge.first}) ? directed.at({edge.second, edge.first}) : 0;
        if (n > 1 || back > 1) counts.manifold = counts.consistent = false;
        if (back == 0) {
            boundary[edge.first].push_back(edge.second);
            boundary[edge.second].push_back(edge.first);
        }
    }
    std::set<std::uint32_t> seen;
    for (const auto& [start, _] : boundary) {
        if (seen.count(start)) continue;
        ++counts.boundaryLoops;
        std::vector<std::uint32_t> stack{start};
        while (!stack.empty()) {
            const std::uint32_t v = stack.back();
            stack.pop_back();
            if (!seen.insert(v).second) continue;
            for (const std::uint32_t w : boundary[v]) stack.push_back(w);
        }
    }
    return counts;
}

}  // namespace

TEST_CASE("nurbs grid: every kind of net meshes onto the reference surface, with the boundary loops its closure gives") {
    unsigned seed = 900;
    for (const NurbsKind kind : allNurbsKinds())
        for (int trial = 0; trial < 2; ++trial) {
            const ControlNet net = randomNurbsNet(kind, seed++);
            const reference::NurbsNet ref = test::asReference(net);
            const int level = trial == 0 ? 5 : 2;
            const SurfaceSamples samples = evaluateNetGrid(net, level);
            const SurfaceGrid& g = samples.grid;
            INFO(fmt::format("{} x {} net, u {}, v {}, {}uniform, {}rational, level {}", net.rows(), net.cols(),
                             kind.u == Closure::clamped ? "clamped" : "periodic",
                             kind.v == Closure::clamped ? "clamped" : "periodic", kind.uniform ? "" : "non-",
                             kind.rational ? "" : "non-", level));
            REQUIRE(samples.positions.size() == g.vertexCount());
            const SurfaceMesh mesh = buildSurfaceMesh(samples);
            // An open surface's front is t_u x t_v, as its net says; a closed one faces out.
            if (!g.closed()) CHECK(mesh.orientation == 1.0f);
            // Every vertex against the reference at its owning patch and local parameter.
            const double extent = net.extent();
            double worstPosition = 0.0, worstNormalDegrees = 0.0;
            for (int a = 0; a < g.ringCount(); ++a)
                for (int b = 0; b < g.tubeCount(); ++b) {
                    const int r = std::min(a / g.span(), g.rows - 1), c = std::min(b / g.span(), g.cols - 1);
                    const double lu = double(a - r * g.span()) / g.span(), lv = double(b - c * g.span()) / g.span();
                    const reference::NurbsPoint p =
                        reference::evaluateNurbsSpan(ref, net.patchRowSpan(r), net.patchColSpan(c), lu, lv);
                    const std::size_t i = g.globalIndex(a, b);
                    worstPosition =
                        std::max(worstPosition, glm::length(glm::dvec3(mesh.positions[i]) - p.position) / extent);
                    const glm::dvec3 normal = glm::cross(p.du, p.dv);
                    if (glm::length(normal) < 1e-6 * glm::length(p.du) * glm::length(p.dv)) continue;  // singular
                    const double cosine =
                        glm::dot(glm::normalize(normal), glm::dvec3(mesh.normals[i]) * double(mesh.orientation));
                    worstNormalDegrees = std::max(worstNormalDegrees,
                                                  std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi);
                }
            CHECK(worstPosition <= 1e-5);  // the bound; float rounding gives about 1e-7
            CHECK(worstNormalDegrees <= 0.5);
            const EdgeCounts edges = countEdges(mesh);
            CHECK(edges.manifold);
            CHECK(edges.consistent);
            const int expectedLoops = kind.u == Closure::clamped && kind.v == Closure::clamped ? 1
                                      : kind.u == Closure::clamped || kind.v == Closure::clamped ? 2
                                                                                                 : 0;
            CHECK(edges.boundaryLoops == expectedLoops);
        }
}

TEST_CASE("nurbs grid: a clamped direction's mesh ends exactly on its boundary curve") {
    const ControlNet sheet = randomNurbsNet({Closure::clamped, Closure::clamped, false, true}, 77);
    // Corners of a clamped-both-ways net are its corner points (in float).
    test::checkCornersInterpolated(sheet, evaluateNetGrid(sheet, 9));
}
