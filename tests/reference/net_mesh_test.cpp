// Meshes of every kind of net (engine/mesh/net_mesh.h), written as OBJ and
// read back, judged by the independent reference (tests/reference/mesh_judge.h):
// vertices within 1e-5 of the extent, normals within 0.5 degrees on each
// side of a crease, the boundary loops the directions give, watertight where
// closed. Samples from the CPU exact path (engine/surface/nurbs_grid.h), the
// layout the GPU pass writes too.
#include "engine/io/obj_writer.h"
#include "engine/mesh/net_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "testing/sample_nets.h"
#include "tests/app/obj_reader.h"
#include "tests/reference/mesh_judge.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <tuple>

using namespace donut;

namespace {

test::MeshVerdict writeReadAndJudge(const ControlNet& net, int level, const std::string& name) {
    const SurfaceMesh mesh = buildNetMesh(net, evaluateNetGrid(net, level));
    const auto path = test::scratchDir("net_mesh_" + name) / (name + ".obj");  // a folder a caller: ctest runs the cases at once
    { std::ofstream(path) << formatObj(mesh); }
    const test::ObjFaces file = test::readObjFaces(path);
    return test::judgeGridMesh(net, level, file.positions, file.normals, file.faces);
}

void checkVerdict(const ControlNet& net, const test::MeshVerdict& v) {
    INFO(fmt::format("position {:.3g}, normal {:.3g} deg, {} loops, {} boundary edges ({} by index), orientation {}, "
                     "volume {:.6g}",
                     v.worstPosition, v.worstNormalDegrees, v.boundaryLoops, v.boundaryEdges, v.indexBoundaryEdges,
                     v.orientation, v.volume));
    REQUIRE(v.layout);
    REQUIRE(v.orientation != 0);
    CHECK(v.worstPosition <= 1e-5);
    CHECK(v.worstNormalDegrees <= 0.5);
    CHECK(v.manifold);
    CHECK(v.consistent);
    // The rule: none when both directions are closed (periodic or welded),
    // two end loops when one is open, one rim when both are.
    const bool openU = net.uDirection().closure == Closure::clamped && !weldedU(net);
    const bool openV = net.vDirection().closure == Closure::clamped && !weldedV(net);
    CHECK(v.boundaryLoops == (openU && openV ? 1 : openU || openV ? 2 : 0));
    if (!openU && !openV) {
        CHECK(v.boundaryEdges == 0);  // watertight
        CHECK(v.volume > 0.0);        // facing out
    } else {
        CHECK(v.orientation == 1);  // an open surface faces t_u x t_v
    }
}

std::string kindName(const NurbsKind& kind) {
    return fmt::format("u {}, v {}, {}uniform, {}rational", kind.u == Closure::clamped ? "clamped" : "periodic",
                       kind.v == Closure::clamped ? "clamped" : "periodic", kind.uniform ? "" : "non-",
                       kind.rational ? "" : "non-");
}

// A closed loop of 6 tube sections, clamped along it, its first and last rows
// the same points: the weld. Rows 1 and 4 lie on the line through the weld,
// so the surface is smooth across it.
ControlNet weldedRing() {
    const std::array<glm::vec3, 6> centres = {{{4, 0, 0}, {4, 4, 0}, {-4, 4, 0}, {-4, -4, 0}, {4, -4, 0}, {4, 0, 0}}};
    const std::array<glm::vec3, 6> radial = {{{1, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {1, 0, 0}}};
    std::vector<glm::vec3> points;
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) {
            const float angle = float(c) * 2.0f * 3.14159265f / 6.0f;
            points.push_back(centres[std::size_t(r)] + std::cos(angle) * radial[std::size_t(r)] +
                             std::sin(angle) * glm::vec3(0, 0, 1));
        }
    return ControlNet(6, 6, points, {Closure::clamped, {}}, {Closure::periodic, {}});
}

}  // namespace

TEST_CASE("net mesh: every preset's OBJ read back lies on the reference surface, loops and watertightness as its directions say") {
    for (const NetPreset& preset : netPresets()) {
        const ControlNet net = preset.build();
        for (const int level : {2, 9}) {
            INFO(fmt::format("preset {}, level {}", preset.name, level));
            checkVerdict(net, writeReadAndJudge(net, level, std::string(preset.name)));
        }
    }
}

TEST_CASE("net mesh: random nets of every kind, written as OBJ and read back, judged by the reference") {
    unsigned seed = 3100;
    for (const NurbsKind& kind : allNurbsKinds())
        for (int trial = 0; trial < 2; ++trial) {
            const ControlNet net = randomNurbsNet(kind, seed++);
            const int level = trial == 0 ? 5 : 3;
            INFO(fmt::format("{} x {} net, {}, seed {}, level {}", net.rows(), net.cols(), kindName(kind), seed - 1,
                             level));
            checkVerdict(net, writeReadAndJudge(net, level, "random"));
        }
}

TEST_CASE("net mesh: the crease preset's ridge is split, each side with its own normal") {
    const ControlNet crease = *presetNet("crease");
    const SurfaceMesh mesh = buildNetMesh(crease, evaluateNetGrid(crease, 5));
    const SurfaceGrid grid = netGrid(crease, 5);
    // One vertex row along the ridge is copied for the faces before it: the
    // triple knot is in u (docs/nets.md's crease: a 9 x 5 roof, knot 2).
    const std::size_t copies = mesh.positions.size() - grid.vertexCount();
    CHECK((copies == std::size_t(grid.tubeCount()) || copies == std::size_t(grid.ringCount())));
    // The exact torus's triple knots are smooth: nothing is split, and it is
    // watertight by its indices.
    const ControlNet torus = *presetNet("torus");
    CHECK(buildNetMesh(torus, evaluateNetGrid(torus, 5)).positions.size() == netGrid(torus, 5).vertexCount());
    CHECK(writeReadAndJudge(torus, 5, "torus").indexBoundaryEdges == 0);
}

TEST_CASE("net mesh: a clamped direction whose ends coincide is welded: one vertex, watertight by index") {
    const ControlNet ring = weldedRing();
    REQUIRE(weldedU(ring));
    REQUIRE_FALSE(weldedV(ring));
    CHECK(closedSurface(ring));
    CHECK(expectedBoundaryLoops(ring) == 0);
    const SurfaceGrid grid = netGrid(ring, 5);
    const SurfaceMesh mesh = buildNetMesh(ring, evaluateNetGrid(ring, 5));
    CHECK(mesh.positions.size() == grid.vertexCount() - std::size_t(grid.tubeCount()));  // the last row is the first
    const test::MeshVerdict verdict = writeReadAndJudge(ring, 5, "welded");
    checkVerdict(ring, verdict);
    CHECK(verdict.indexBoundaryEdges == 0);
    // Not welded when one bit differs.
    std::vector<glm::vec3> points = ring.points();
    points.back().z = std::nextafter(points.back().z, 1.0f);
    const ControlNet open(6, 6, points, ring.uDirection(), ring.vDirection());
    CHECK_FALSE(weldedU(open));
    CHECK(expectedBoundaryLoops(open) == 2);
}

TEST_CASE("net mesh: texture coordinates follow the knot domain, with no seam along an open direction") {
    // The sheet: knots 0,1,3,4 along u: its patches cover a quarter, a half and a quarter of s.
    const ControlNet sheet = *presetNet("sheet");
    const SurfaceGrid grid = netGrid(sheet, 3);
    const SurfaceMesh mesh = buildNetMesh(sheet, evaluateNetGrid(sheet, 3));
    const std::vector<glm::vec2> st = netTexCoords(sheet, grid, mesh);
    REQUIRE(st.size() == mesh.positions.size());
    const auto s = [&](int a) { return st[grid.globalIndex(a, 0)].x; };
    const std::vector<double> u = sheet.uDirection().knots;
    for (int a = 0; a < grid.ringCount(); ++a) {
        // Vertex row a is at knot u[a / 2] + (a % 2) / 2 of its span: its share of the domain.
        const int span = std::min(a / 2, int(u.size()) - 2);
        const double knot = u[std::size_t(span)] + (u[std::size_t(span) + 1] - u[std::size_t(span)]) * (a - 2 * span) / 2.0;
        CHECK(s(a) == Approx((knot - u.front()) / (u.back() - u.front())).margin(1e-7));
    }
    CHECK(s(grid.ringCount() - 1) == 1.0f);  // open: the far edge is s = 1, not wrapped to 0
    CHECK_FALSE(netTextureWrap(sheet).s);
    CHECK_FALSE(netTextureWrap(sheet).t);
    const TextureSeam seam = splitTextureSeam(mesh, st, netTextureWrap(sheet));
    CHECK(seam.repeats() == 0);
    // The seed's coordinates are today's, exactly.
    const ControlNet donut = ControlNet::defaultDonut();
    const SurfaceGrid seedGrid = netGrid(donut, 9);
    const SurfaceMesh seedMesh = buildNetMesh(donut, evaluateNetGrid(donut, 9));
    CHECK(netTexCoords(donut, seedGrid, seedMesh) == gridTexCoords(seedGrid));
}

TEST_CASE("net mesh: nets of the seed's kind take today's mesh, unchanged") {
    for (const ControlNet& net : {ControlNet::defaultDonut(), randomNet(5, 7, 17)}) {
        const SurfaceSamples samples = evaluateNetGrid(net, 9);
        const SurfaceMesh today = buildSurfaceMesh(samples), mesh = buildNetMesh(net, samples);
        CHECK(mesh.positions == today.positions);
        CHECK(mesh.normals == today.normals);
        CHECK(mesh.tangentsU == today.tangentsU);
        CHECK(mesh.quads == today.quads);
        CHECK(mesh.orientation == today.orientation);
        CHECK(mesh.gridVertex.empty());
        CHECK(netTextureWrap(net).s);
        CHECK(netTextureWrap(net).t);
    }
}


TEST_CASE("net mesh: an open end whose points are one (a pole) is one vertex: a ball is closed, a bowl has one rim") {
    const ControlNet sphere = test::ballNet(false), bowl = test::ballNet(true);
    CHECK(expectedBoundaryLoops(sphere) == 0);
    CHECK(closedSurface(sphere));
    CHECK(expectedEulerCharacteristic(sphere) == 2);
    CHECK(openDirections(sphere).empty());
    CHECK(expectedBoundaryLoops(bowl) == 1);
    CHECK(expectedEulerCharacteristic(bowl) == 1);
    const SurfaceGrid grid = netGrid(sphere, 5);
    const SurfaceMesh mesh = buildNetMesh(sphere, evaluateNetGrid(sphere, 5));
    // Each pole's ring of grid vertices is one vertex.
    CHECK(mesh.positions.size() == grid.vertexCount() - 2 * std::size_t(grid.ringCount() - 1));
    for (const auto& [net, name, loops] : {std::tuple{sphere, "ball", 0}, std::tuple{bowl, "bowl", 1}}) {
        INFO(name);
        const test::MeshVerdict v = writeReadAndJudge(net, 5, name);
        CHECK(v.layout);
        CHECK(v.worstPosition <= 1e-5);
        CHECK(v.worstNormalDegrees <= 0.5);
        CHECK(v.manifold);
        CHECK(v.consistent);
        CHECK(v.boundaryLoops == loops);
        if (loops == 0) {
            CHECK(v.indexBoundaryEdges == 0);  // watertight by index, the poles too
            CHECK(v.volume > 0.0);
        }
    }
}
