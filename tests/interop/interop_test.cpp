// The exports opened by the tools people use (issue 22): the Khronos
// glTF-Validator, Blender 3.4 and three.js in headless Chromium. Each runs
// the real `donut` binary, then the tool, and checks what the tool reports
// against figures computed here from the grid's size and the engine.
#include "run_donut.h"
#include "support/scratch_dir.h"

#include "engine/bump_image.h"
#include "engine/cpu_evaluator.h"
#include "engine/image.h"
#include "engine/net_file.h"
#include "engine/sample_nets.h"
#include "engine/surface_mesh.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace donut;

namespace {

namespace fs = std::filesystem;

const std::string interopDir = test::sourcePath("tools/interop").string();

void requireTools() {
    INFO("tools/interop/node_modules is missing: run scripts/setup (npm ci from tools/interop/package-lock.json)");
    REQUIRE(fs::exists(interopDir + "/node_modules/gltf-validator"));
    REQUIRE(fs::exists(interopDir + "/node_modules/three"));
}

void exportTo(const fs::path& file, const std::string& options) {
    const auto run = test::runDonut(fmt::format("export --quiet --out '{}' {}", file.string(), options));
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
}

std::string quoted(const std::vector<fs::path>& files) {
    std::string list;
    for (const auto& f : files) list += " '" + f.string() + "'";
    return list;
}

// Every glTF the tests write goes through the Khronos validator: 0 errors, 0 warnings.
void requireValidGltf(const std::vector<fs::path>& files) {
    requireTools();
    const auto run = test::runCommand(fmt::format("node '{}/validate.mjs'{}", interopDir, quoted(files)));
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    for (const auto& file : files) CHECK_THAT(run.output, Catch::Contains(file.string() + ": 0 errors, 0 warnings"));
}

// The volume of the level-N mesh of the default donut as `donut check`
// reports it (its convergence table, vtkMassProperties), checked against the
// engine's own enclosedVolume() on the way.
double checkVolume(int level) {
    const auto run = test::runDonut(fmt::format("check --json --tess {}", level));
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    double volume = 0.0;
    const auto report = nlohmann::json::parse(run.output);
    for (const auto& row : report["convergence"]["rows"])
        if (row["level"] == level) volume = row["volume"].get<double>();
    CpuEvaluator cpu;
    cpu.evaluate(ControlNet::defaultDonut(), level);
    REQUIRE(volume == Approx(enclosedVolume(buildSurfaceMesh(cpu.samples()))).epsilon(1e-6));
    return volume;
}

// White where a pixel differs from `background` by more than a few steps.
std::vector<bool> coverage(const Image& image, const std::uint8_t* background) {
    std::vector<bool> mask(std::size_t(image.width) * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            int difference = 0;
            for (int c = 0; c < 3; ++c) difference = std::max(difference, std::abs(int(p[c]) - int(background[c])));
            mask[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] = difference > 8;
        }
    return mask;
}

}  // namespace

TEST_CASE("validator: every glTF export passes the Khronos glTF-Validator with no error and no warning", "[interop]") {
    const auto dir = test::scratchDir("interop_validator");
    std::vector<std::pair<std::string, std::string>> exports = {
        {"uniform.glb", "--tess 9"},
        {"uniform.gltf", "--tess 9"},
        {"adaptive.glb", "--deflection 0.05"},
        {"adaptive.gltf", "--deflection 0.05"},
        {"plain.gltf", "--tess 5 --no-bump"},
        {"with space.gltf", "--tess 3"},
    };
    // Issue 12's hard nets: a ring row collapsed to a point, a pinched tube at 1e17.
    saveNet((dir / "collapsed.json").string(), collapseRingRow(ControlNet::defaultDonut(), 0));
    saveNet((dir / "pinched.json").string(), scaledNet(pinchedTorus(8, 6), 1e17));
    exports.push_back({"collapsed.glb", "--tess 9 --net '" + (dir / "collapsed.json").string() + "'"});
    exports.push_back({"pinched.gltf", "--tess 5 --net '" + (dir / "pinched.json").string() + "'"});
    std::vector<fs::path> files;
    for (const auto& [name, options] : exports) {
        files.push_back(dir / name);
        exportTo(files.back(), options);
    }
    requireValidGltf(files);
}

TEST_CASE("blender: each format imports closed and manifold, with the volume, UVs in [0, 1] and material written, "
          "the glTF's normal map image bound and loaded", "[interop]") {
    const auto dir = test::scratchDir("interop_blender");
    const int level = 9;
    // The default donut is a 4 x 4 net: 32 x 32 unique vertices at N = 9;
    // glTF repeats one ring, one tube circle and their crossing for the seam.
    const int around = 4 * (level - 1);
    const int unique = around * around, withSeam = (around + 1) * (around + 1);
    const double volume = checkVolume(level), mm = 10.0;
    struct Case {
        std::string file, options;
        int vertices;
        double volume;
        bool uv, material, normalMap, mergeSeam;
    };
    // What Blender's Image Texture must hold: the normal map the .gltf
    // export wrote beside it (the .glb embeds the same bytes), as read here
    // by libspng: the bump texture's size and the mean 8-bit value of each
    // channel, which Blender's pixels must reproduce when they are loaded.
    const auto normalMapSpec = [&dir]() {
        const Image normal = readPng((dir / "donut_normal.png").string());
        REQUIRE(normal.width == bumpWidth);
        REQUIRE(normal.height == bumpHeight);
        double sum[3] = {0, 0, 0};
        for (std::size_t i = 0; i < normal.rgba.size(); i += 4)
            for (int c = 0; c < 3; ++c) sum[c] += normal.rgba[i + std::size_t(c)];
        const double n = double(normal.width) * double(normal.height);
        return nlohmann::json{{"width", normal.width}, {"height", normal.height},
                              {"mean", {sum[0] / n, sum[1] / n, sum[2] / n}}};
    };
    const std::vector<Case> cases = {
        {"donut.glb", "", withSeam, volume, true, true, true, true},
        {"donut.gltf", "", withSeam, volume, true, true, true, true},
        {"donut.obj", "", unique, volume, true, true, false, false},
        {"plain.obj", "--no-material", unique, volume, false, false, false, false},
        {"donut.ply", "", unique, volume, false, false, false, false},
        {"donut.stl", fmt::format("--scale {}", mm), unique, volume * mm * mm * mm, false, false, false, false},
    };
    for (const Case& c : cases) exportTo(dir / c.file, fmt::format("--tess {} {}", level, c.options));
    const nlohmann::json normalMap = normalMapSpec();
    nlohmann::json specs = nlohmann::json::array();
    for (const Case& c : cases)
        specs.push_back({{"path", (dir / c.file).string()}, {"vertices", c.vertices}, {"volume", c.volume},
                         {"uv", c.uv}, {"material", c.material}, {"normal_map", c.normalMap ? normalMap : nlohmann::json(false)},
                         {"merge_seam", c.mergeSeam}, {"uv_group", c.uv ? "donut" : ""}});
    requireValidGltf({dir / "donut.glb", dir / "donut.gltf"});
    const fs::path specFile = dir / "spec.json";
    std::ofstream(specFile) << specs.dump(1);
    const auto run = test::runCommand(fmt::format("blender -b --factory-startup --python-exit-code 1 --python '{}/blender_import.py' -- '{}'",
                                                  interopDir, specFile.string()));
    INFO(run.output);
    CHECK(run.exitCode == 0);
    for (const Case& c : cases) {
        const auto at = run.output.find((dir / c.file).string() + ": {");
        REQUIRE(at != std::string::npos);
        const std::string report = run.output.substr(at, run.output.find('\n', at) - at);
        INFO(report);
        CHECK(report.size() >= 4);
        CHECK(report.substr(report.size() - 4) == ": ok");
        // The script measured what it was asked to (a spec it misread would skip them).
        if (c.uv) CHECK_THAT(report, Catch::Contains(R"("uv_range": [[0.0, 0.0], [1.0, 1.0]])"));
        if (c.normalMap) CHECK_THAT(report, Catch::Contains(R"("normal_map": "bound and loaded")"));
    }
    // The glTF's (s, t) and the OBJ's (s, 1 - t) are the same UVs in Blender.
    CHECK_THAT(run.output, Catch::Contains("donut.obj and " + (dir / "donut.glb").string()) &&
                               !Catch::Contains(": differ"));
}

TEST_CASE("three.js: Chromium draws the .glb from its camera, at its aspect, with the silhouette of donut render, "
          "gold, and bumped by the normal map", "[interop]") {
    requireTools();
    const auto dir = test::scratchDir("interop_threejs");
    const int width = 640, height = 360;  // the camera's 16:9
    const std::string size = fmt::format("{}x{}", width, height);
    exportTo(dir / "donut.glb", "--tess 17");
    requireValidGltf({dir / "donut.glb"});
    // One sample per pixel, as the browser's canvas without antialiasing:
    // both silhouettes are the pixel centres the mesh covers.
    const auto render = test::runDonut(
        fmt::format("render --tess 17 --exact --samples 1 --size {} --out '{}'", size, (dir / "donut_render.png").string()));
    INFO(render.output);
    REQUIRE(render.exitCode == 0);
    const auto three = test::runCommand(fmt::format("node '{}/threejs_render.mjs' '{}' '{}' {}", interopDir,
                                                    (dir / "donut.glb").string(), (dir / "three").string(), size));
    INFO(three.output);
    REQUIRE(three.exitCode == 0);
    const Image ours = readPng((dir / "donut_render.png").string());
    const Image theirs = readPng((dir / "three_silhouette.png").string());
    REQUIRE(ours.width == theirs.width);
    REQUIRE(ours.height == theirs.height);
    const std::uint8_t background[3] = {31, 31, 36};  // config/render.json's (0.12, 0.12, 0.14)
    const std::uint8_t black[3] = {0, 0, 0};
    const auto a = coverage(ours, background), b = coverage(theirs, black);
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
    }
    const double iou = double(both) / double(std::max<std::size_t>(either, 1));
    INFO("silhouette IoU " << iou << " over " << either << " pixels");
    CHECK(either > a.size() / 10);  // the donut fills a good part of the picture
    CHECK(iou >= 0.99);
}
