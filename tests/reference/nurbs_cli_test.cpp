// `donut check` and `donut export` on nets of every kind, as a user runs
// them: the real binary, headless, evaluating on the GPU pass. Exported
// files are read back and judged by the independent NURBS reference
// (tests/reference/mesh_judge.h).
#include "tests/app/obj_reader.h"
#include "tests/app/run_donut.h"
#include "tests/interchange/gltf_reader.h"
#include "tests/reference/mesh_judge.h"

#include "engine/io/net_file.h"
#include "engine/mesh/net_mesh.h"
#include "engine/surface/net_presets.h"
#include "testing/sample_nets.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

using namespace donut;

namespace {

const nlohmann::json& checkNamed(const nlohmann::json& report, const std::string& name) {
    for (const auto& c : report["checks"])
        if (c["name"] == name) return c;
    FAIL("no check " << name);
    return report;
}

// Exports `net` (a preset's name or a saved file) as OBJ at `level`, reads it back and judges it.
test::MeshVerdict exportAndJudge(const ControlNet& net, const std::string& netArgument, int level,
                                 const std::filesystem::path& out) {
    const test::RunResult run =
        test::runDonut(fmt::format("export --quiet --no-material --tess {} --net {} --out {}", level, netArgument, out.string()));
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    const test::ObjFaces file = test::readObjFaces(out);
    return test::judgeGridMesh(net, level, file.positions, file.normals, file.faces);
}

void requireJudged(const ControlNet& net, const test::MeshVerdict& v) {
    INFO(fmt::format("position {:.3g}, normal {:.3g} deg, {} loops, {} boundary edges, orientation {}, volume {:.6g}",
                     v.worstPosition, v.worstNormalDegrees, v.boundaryLoops, v.boundaryEdges, v.orientation, v.volume));
    REQUIRE(v.layout);
    REQUIRE(v.orientation != 0);
    CHECK(v.worstPosition <= 1e-5);
    CHECK(v.worstNormalDegrees <= 0.5);
    CHECK(v.manifold);
    CHECK(v.consistent);
    CHECK(v.boundaryLoops == expectedBoundaryLoops(net));
    if (closedSurface(net)) {
        CHECK(v.boundaryEdges == 0);
        CHECK(v.volume > 0.0);
    } else {
        CHECK(v.orientation == 1);
    }
}

// The convergence row measured an order (not "not checked"): the area's, and
// the volume's where the surface is closed, near 2 over the five levels.
void requireSecondOrder(const nlohmann::json& report, bool closed) {
    const auto& convergence = checkNamed(report, "convergence");
    INFO(convergence["summary"]);
    CHECK(convergence["passed"] == true);
    REQUIRE(report["convergence"]["rows"].size() == 5);
    REQUIRE(convergence["figures"].contains("area_order"));
    CHECK(convergence["figures"]["area_order"].get<double>() == Approx(2.0).margin(0.25));
    if (closed) CHECK(convergence["figures"]["volume_order"].get<double>() == Approx(2.0).margin(0.25));
    else CHECK(report["convergence"]["exact_volume"] == 0.0);
}

}  // namespace

TEST_CASE("donut check --net torus reports the distance to the analytic torus, within 1e-6 of the extent",
          "[cli][check][nurbs]") {
    const test::RunResult run = test::runDonutStdout("check --tess 9 --json --net torus");
    INFO(run.output << run.errors);
    CHECK(run.exitCode == 0);
    const auto report = nlohmann::json::parse(run.output);
    CHECK(report["passed"] == true);
    const auto& torus = checkNamed(report, "torus.distance");
    CHECK(torus["passed"] == true);
    CHECK(torus["figures"]["max_relative_distance"].get<double>() <= 1e-6);
    CHECK(checkNamed(report, "mesh.closed")["passed"] == true);
    requireSecondOrder(report, true);
    const test::RunResult table = test::runDonut("check --tess 5 --net torus");
    CHECK(table.output.find("torus.distance       pass") != std::string::npos);
}

TEST_CASE("donut check --net sheet expects one boundary loop, --net tube two", "[cli][check][nurbs]") {
    for (const auto& [name, loops] : {std::pair{"sheet", 1}, std::pair{"tube", 2}, std::pair{"crease", 1}}) {
        const test::RunResult run = test::runDonutStdout(fmt::format("check --tess 9 --json --net {}", name));
        INFO(name << "\n" << run.output << run.errors);
        CHECK(run.exitCode == 0);
        const auto report = nlohmann::json::parse(run.output);
        CHECK(report["passed"] == true);
        const auto& boundary = checkNamed(report, "mesh.boundary");
        CHECK(boundary["figures"]["boundary_loops"] == loops);
        CHECK(checkNamed(report, "pointwise.normal")["figures"]["max_angle_degrees"].get<double>() <= 0.5);
        requireSecondOrder(report, false);
    }
}

TEST_CASE("donut export --net tube --out x.stl writes the open tube with a warning that it is not a closed solid",
          "[cli][export][nurbs]") {
    const auto dir = test::scratchDir("nurbs_stl");
    const auto out = dir / "tube.stl";
    const test::RunResult run = test::runDonut(fmt::format("export --quiet --tess 5 --net tube --out {}", out.string()));
    INFO(run.output);
    CHECK(run.exitCode == 0);
    CHECK(run.output.find("warning: '" + out.string() + "' is not a closed solid: the surface is open in v") !=
          std::string::npos);
    // Binary STL: 80 bytes, a count, 50 bytes a triangle; two triangles a quad
    // of the tube's patches (4 around, 2 along) of 4 x 4 cells.
    std::ifstream in(out, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(bytes.size() >= 84);
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, bytes.data() + 80, 4);
    const ControlNet tube = *presetNet("tube");
    CHECK(triangles == std::uint32_t(2 * tube.patchCount() * 4 * 4));
    CHECK(bytes.size() == 84 + 50 * std::size_t(triangles));
    // A closed net's STL has no warning.
    const test::RunResult torus = test::runDonut(fmt::format("export --quiet --tess 3 --net torus --out {}", (dir / "t.stl").string()));
    CHECK(torus.exitCode == 0);
    CHECK(torus.output.find("not a closed solid") == std::string::npos);
}

TEST_CASE("donut export of every preset, read back, lies on the reference surface", "[cli][export][nurbs]") {
    const auto dir = test::scratchDir("nurbs_export_presets");
    for (const NetPreset& preset : netPresets()) {
        INFO(preset.name);
        const ControlNet net = preset.build();
        requireJudged(net, exportAndJudge(net, std::string(preset.name), 9, dir / (std::string(preset.name) + ".obj")));
    }
}

TEST_CASE("donut export of random nets of every kind, read back, lies on the reference surface", "[cli][export][nurbs]") {
    const auto dir = test::scratchDir("nurbs_export_random");
    unsigned seed = 5100;
    for (const NurbsKind& kind : allNurbsKinds()) {
        const ControlNet net = randomNurbsNet(kind, seed++);
        const auto path = dir / fmt::format("net{}.json", seed);
        saveNet(path.string(), net);
        INFO(fmt::format("seed {}, {} x {}", seed - 1, net.rows(), net.cols()));
        requireJudged(net, exportAndJudge(net, path.string(), 5, dir / fmt::format("net{}.obj", seed)));
    }
}

TEST_CASE("donut export of an open net's glTF has no texture seam", "[cli][export][nurbs]") {
    const auto dir = test::scratchDir("nurbs_gltf");
    const test::RunResult sheet =
        test::runDonut(fmt::format("export --quiet --tess 9 --net sheet --out {}", (dir / "sheet.glb").string()));
    INFO(sheet.output);
    CHECK(sheet.exitCode == 0);
    // 3 x 3 patches of 8 x 8 cells: 25 x 25 vertices, none repeated.
    CHECK(sheet.output.find("(625 vertices, 576 quads") != std::string::npos);
    const test::RunResult tube =
        test::runDonut(fmt::format("export --quiet --tess 9 --net tube --out {}", (dir / "tube.glb").string()));
    INFO(tube.output);
    // Around the tube (periodic, 4 patches of 8 cells) the seam repeats one column of 17 vertices.
    CHECK(tube.output.find("17 repeated along the texture seam") != std::string::npos);
}

TEST_CASE("donut export: an open net's glTF material is double-sided, its normal map clamped along each open "
          "direction", "[cli][export][nurbs]") {
    // Viewers that cull back faces (three.js) show an open surface's inside
    // only when the material says doubleSided; a texture that does not wrap
    // (an open direction's s or t in [0, 1]) is sampled CLAMP_TO_EDGE there.
    constexpr int repeat = 10497, clampToEdge = 33071;
    const auto dir = test::scratchDir("nurbs_gltf_sides");
    for (const std::string name : {"donut", "torus", "tube", "sheet", "crease"}) {
        const auto path = dir / (name + ".glb");
        const test::RunResult run = test::runDonut(fmt::format("export --quiet --tess 5 --net {} --out {}", name, path.string()));
        INFO(name << ": " << run.output);
        REQUIRE(run.exitCode == 0);
        std::ifstream in(path, std::ios::binary);
        const test::Gltf gltf = test::parseGlb(std::string(std::istreambuf_iterator<char>(in), {}));
        const ControlNet net = *presetNet(name);
        const bool openU = net.uDirection().closure == Closure::clamped, openV = net.vDirection().closure == Closure::clamped;
        const auto& material = gltf.json["materials"][0];
        CHECK(material.value("doubleSided", false) == (openU || openV));
        const auto& sampler = gltf.json["samplers"][0];
        CHECK(sampler["wrapS"].get<int>() == (openU ? clampToEdge : repeat));
        CHECK(sampler["wrapT"].get<int>() == (openV ? clampToEdge : repeat));
    }
}

TEST_CASE("donut check and export of a ball (two poles) and a bowl (one): closed with Euler characteristic 2, one rim",
          "[cli][check][export][nurbs]") {
    const auto dir = test::scratchDir("nurbs_poles");
    for (const bool bowl : {false, true}) {
        const ControlNet net = test::ballNet(bowl);
        const auto path = dir / (bowl ? "bowl.json" : "ball.json");
        saveNet(path.string(), net);
        const test::RunResult run = test::runDonutStdout("check --tess 9 --json --net " + path.string());
        INFO(path << "\n" << run.output << run.errors);
        CHECK(run.exitCode == 0);
        const auto report = nlohmann::json::parse(run.output);
        if (bowl) {
            CHECK(checkNamed(report, "mesh.boundary")["figures"]["boundary_loops"] == 1);
            requireSecondOrder(report, false);
        } else {
            CHECK(checkNamed(report, "mesh.closed")["figures"]["euler_characteristic"] == 2);
            CHECK(checkNamed(report, "mesh.closed")["passed"] == true);
            requireSecondOrder(report, true);
        }
        const auto stl = dir / (bowl ? "bowl.stl" : "ball.stl");
        const test::RunResult exported = test::runDonut("export --quiet --tess 5 --net " + path.string() + " --out " + stl.string());
        CHECK(exported.exitCode == 0);
        CHECK((exported.output.find("not a closed solid") != std::string::npos) == bowl);
        requireJudged(net, exportAndJudge(net, path.string(), 5, dir / (bowl ? "bowl.obj" : "ball.obj")));
    }
}
