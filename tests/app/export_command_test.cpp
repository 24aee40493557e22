#include "engine/base/worst_error.h"
#include "engine/io/net_file.h"
#include "engine/surface/cpu_evaluator.h"
#include "tests/app/obj_reader.h"
#include "tests/app/run_donut.h"
#include "tests/app/watertight.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace donut;

namespace {

using ObjMesh = test::ObjFaces;

// Checks an exported mesh against the exact surface: vertex k of the file is
// global grid vertex k (engine/surface/surface_grid.h), so its (patch, u, v) is known.
void checkExport(const ControlNet& net, int level, const ObjMesh& mesh) {
    const SurfaceGrid grid{net.rows(), net.cols(), level};
    REQUIRE(mesh.positions.size() == grid.vertexCount());
    REQUIRE(mesh.normals.size() == grid.vertexCount());
    double worstPosition = 0.0, worstAngle = 0.0;
    for (int a = 0; a < grid.ringCount(); ++a)
        for (int b = 0; b < grid.tubeCount(); ++b) {
            const auto k = grid.globalIndex(a, b);
            const auto exact = evaluateGridVertex(net, grid, a, b);
            worstPosition = worseError(worstPosition, glm::length(mesh.positions[k] - exact.position) / net.extent());
            const glm::dvec3 n = glm::normalize(glm::cross(exact.tangentU, exact.tangentV));
            // The sign is the exporter's choice (outward); the line must agree.
            const double cosine = std::min(1.0, std::abs(glm::dot(n, glm::normalize(mesh.normals[k]))));
            worstAngle = worseError(worstAngle, std::acos(cosine) * 180.0 / M_PI);
        }
    INFO("worst position error " << worstPosition << " of the extent, worst normal angle " << worstAngle << " degrees");
    CHECK(worstPosition < 1e-5);
    CHECK(worstAngle < 0.05);

    test::checkWatertight(mesh.faces);

    // Winding agrees with the normals, and the normals point out: the
    // enclosed volume by the divergence theorem is positive.
    double volume = 0.0;
    int disagreeing = 0;
    for (const auto& f : mesh.faces) {
        REQUIRE(f.size() == 4);  // the uniform export writes quads only
        const auto& p0 = mesh.positions[std::size_t(f[0])];
        const auto& p1 = mesh.positions[std::size_t(f[1])];
        const auto& p2 = mesh.positions[std::size_t(f[2])];
        const auto& p3 = mesh.positions[std::size_t(f[3])];
        const glm::dvec3 faceNormal = glm::cross(p2 - p0, p3 - p1);
        for (const std::size_t i : f) disagreeing += glm::dot(faceNormal, mesh.normals[i]) <= 0.0;
        volume += glm::dot(p0, glm::cross(p1, p2)) + glm::dot(p0, glm::cross(p2, p3));
    }
    CHECK(disagreeing == 0);
    CHECK(volume > 0.0);
}

}  // namespace

TEST_CASE("export: the default donut lies on the exact surface, closed, normals outward", "[export]") {
    const auto dir = test::scratchDir("export_default");
    const auto out = dir / "donut.obj";
    const auto run = test::runDonut("export --out " + out.string() + " --tess 17");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    CHECK_THAT(run.output, Catch::Contains("wrote " + out.string()));
    checkExport(ControlNet::defaultDonut(), 17, test::readObjFaces(out));
}

TEST_CASE("export: a perturbed net of another size, read from a file", "[export]") {
    const auto dir = test::scratchDir("export_perturbed");
    std::vector<glm::vec3> points;
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 5; ++c) {
            const double ring = 2 * M_PI * r / 6, tube = 2 * M_PI * c / 5;
            const double radius = 5 + 2 * std::cos(tube) + 0.3 * std::sin(3.0 * r + c);
            points.emplace_back(radius * std::cos(ring), radius * std::sin(ring), 2.0 * std::sin(tube) + 0.2 * r);
        }
    const ControlNet net(6, 5, points);
    saveNet((dir / "net.json").string(), net);
    const auto out = dir / "perturbed.obj";
    const auto run = test::runDonut("export --out " + out.string() + " --tess 9 --net " + (dir / "net.json").string());
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    checkExport(net, 9, test::readObjFaces(out));
}

TEST_CASE("export: bad arguments give one clear line, exit non-zero and write nothing", "[export]") {
    const auto dir = test::scratchDir("export_bad");
    const auto out = (dir / "x.obj").string();
    std::ofstream(dir / "bad.json") << "{\"rows\": 4, \"cols\": 4, \"points\": [[1,2,3]]}";
    const std::vector<test::FailingRun> cases = {
        {"export --out " + out + " --tess 1", "tessellation level 1 is below the minimum 2"},
        {"export --out " + out + " --tess 99999", "is above the maximum"},
        {"export --out " + out + " --tess many", "--tess"},
        {"export --out " + (dir / "x.3mf").string(), "unknown mesh format '.3mf'"},
        {"export --out " + out + " --scale 2", "--scale is for .stl"},
        {"export --out " + (dir / "x.stl").string() + " --scale -1", "--scale"},
        {"export --out " + (dir / "x.stl").string() + " --scale 1e39", "leaves the range of a float"},
        {"export --out /nonexistent-dir/x.gltf", "cannot write '/nonexistent-dir/x.gltf'"},
        {"export --out " + out + " --config " + (dir / "bad.json").string(), "bad.json"},
        {"export --out /nonexistent-dir/x.obj", "cannot write '/nonexistent-dir/x.obj'"},
        {"export --out " + out + " --net " + (dir / "missing.json").string(),
         "no such file, and no preset of that name (donut, torus, tube, sheet, crease)"},
        {"export --out " + out + " --net " + (dir / "bad.json").string(), "expected rows x cols = 4 x 4 = 16 points, got 1"},
        {"export", "--out is required"},
    };
    test::checkEachFailsWithOneLine(cases);
    CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);  // only bad.json
}

TEST_CASE("export: --net donut is the preset of the default net", "[export]") {
    const auto dir = test::scratchDir("export_preset");
    REQUIRE(test::runDonut("export --tess 9 --out " + (dir / "default.stl").string()).exitCode == 0);
    REQUIRE(test::runDonut("export --tess 9 --net donut --out " + (dir / "preset.stl").string()).exitCode == 0);
    CHECK(readFile((dir / "default.stl").string()) == readFile((dir / "preset.stl").string()));
}

TEST_CASE("export: --gl-debug routes KHR_debug messages to the log", "[export]") {
    const auto dir = test::scratchDir("export_gl_debug");
    const auto out = (dir / "donut.obj").string();
    const auto withDebug = test::runDonut("export --gl-debug --tess 4 --out " + out);
    INFO(withDebug.output);
    REQUIRE(withDebug.exitCode == 0);
    CHECK_THAT(withDebug.output, Catch::Contains("GL marker (application, id 1): KHR_debug messages are logged"));
    const auto without = test::runCommand("env -u DONUT_GL_DEBUG " + std::string(DONUT_BINARY) + " export --tess 4 --out " + out);
    REQUIRE(without.exitCode == 0);
    CHECK_THAT(without.output, !Catch::Contains("GL marker"));
}

TEST_CASE("export: glTF and OBJ write their files beside each other and say what the seam repeats", "[export]") {
    const auto dir = test::scratchDir("export_side_files");
    // At N = 9 the default 4 x 4 donut has 32 x 32 vertices; the seam repeats 32 + 32 + 1.
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"d.gltf", {"d.gltf", "d.bin", "d_normal.png"}},
        {"d.glb", {"d.glb"}},
        {"d.obj", {"d.obj", "d.mtl", "d_bump.png", "d_normal.png"}},
        {"d.stl", {"d.stl"}},
    };
    for (const auto& [name, files] : cases) {
        const auto run = test::runDonut("export --tess 9 --out " + (dir / name).string());
        INFO(run.output);
        REQUIRE(run.exitCode == 0);
        for (const auto& f : files) CHECK(std::filesystem::exists(dir / f));
        if (name != "d.stl") CHECK_THAT(run.output, Catch::Contains(" 65 ") && Catch::Contains("repeated along the texture seam"));
    }
    CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 8);
    std::ifstream mtl(dir / "d.mtl");
    const std::string text((std::istreambuf_iterator<char>(mtl)), {});
    CHECK_THAT(text, Catch::Contains("map_Bump -bm 0.15 d_bump.png") && Catch::Contains("norm d_normal.png"));
    const auto plain = test::runDonut("export --tess 9 --no-bump --out " + (dir / "plain.obj").string());
    REQUIRE(plain.exitCode == 0);
    CHECK(!std::filesystem::exists(dir / "plain_bump.png"));
    CHECK(!std::filesystem::exists(dir / "plain_normal.png"));
    CHECK(std::filesystem::exists(dir / "plain.mtl"));
}

TEST_CASE("export: when one file of a .gltf or .obj cannot be written, none of them changes", "[export]") {
    const auto dir = test::scratchDir("export_side_file_fails");
    std::ofstream(dir / "d.gltf") << "old";
    std::ofstream(dir / "d.obj") << "old";
    // A directory where the .bin and the .mtl go: their renames fail, last but one.
    std::filesystem::create_directories(dir / "d.bin" / "in the way");
    std::filesystem::create_directories(dir / "d.mtl" / "in the way");
    for (const std::string name : {"d.gltf", "d.obj"}) {
        const auto run = test::runDonut("export --tess 5 --out " + (dir / name).string());
        INFO(run.output);
        CHECK(run.exitCode != 0);
        CHECK_THAT(run.output, Catch::Contains("cannot write"));
        std::ifstream in(dir / name);
        CHECK(std::string((std::istreambuf_iterator<char>(in)), {}) == "old");
    }
    CHECK(!std::filesystem::exists(dir / "d_normal.png"));
    CHECK(!std::filesystem::exists(dir / "d_bump.png"));
    CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 4);  // no temporary file left
}
