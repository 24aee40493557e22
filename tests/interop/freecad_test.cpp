// donut's STEP and IGES in FreeCAD, and FreeCAD's in donut (issue 38): one
// freecadcmd run (tools/interop/freecad_cad.py; FreeCAD's start-up is the
// slow part) imports every file the real `donut export` writes and makes a
// torus and a cylinder's side; the test judges what FreeCAD reports against
// the nets and `donut check`'s exact volume, then loads FreeCAD's files
// into donut (`render`, `check`).
#include "tests/app/run_donut.h"
#include "tests/support/scratch_dir.h"

#include "engine/io/image.h"
#include "engine/surface/net_presets.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

using namespace donut;

namespace {

namespace fs = std::filesystem;

double checkedExactVolume(const std::string& net) {
    const auto run = test::runDonutStdout(fmt::format("check --json --net {} --tess 9", net));
    INFO(run.output << run.errors);
    REQUIRE(run.exitCode == 0);
    return nlohmann::json::parse(run.output)["convergence"]["exact_volume"].get<double>();
}

// FreeCAD's report of each file: the lines "FREECAD <path>: <json>".
std::map<std::string, nlohmann::json> freecadReports(const std::string& output) {
    std::map<std::string, nlohmann::json> reports;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("FREECAD /", 0) != 0) continue;
        const auto colon = line.find(": {");
        if (colon == std::string::npos) continue;
        reports[line.substr(8, colon - 8)] = nlohmann::json::parse(line.substr(colon + 2));
    }
    return reports;
}

// The pixels that differ from the corner's (the background) by more than a few steps.
std::vector<bool> covered(const Image& image) {
    std::vector<bool> mask(std::size_t(image.width) * std::size_t(image.height));
    for (std::size_t i = 0; i < mask.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(image.rgba[4 * i + std::size_t(c)]) - int(image.rgba[std::size_t(c)])) > 8) mask[i] = true;
    return mask;
}

struct Export {
    std::string preset, file;
    double scale;
};

}  // namespace

TEST_CASE("freecad: every STEP and IGES export imports valid, a closed net a closed shell and a solid of donut "
          "check's volume, and FreeCAD's torus and cylinder load into donut",
          "[interop]") {
    const auto dir = test::scratchDir("interop_freecad");
    std::vector<Export> exports;
    for (const NetPreset& preset : netPresets())
        for (const char* extension : {".step", ".iges"})
            exports.push_back({std::string(preset.name), std::string(preset.name) + extension, 1.0});
    exports.push_back({"torus", "torus_x10.stp", 10.0});
    exports.push_back({"donut", "donut_x2.igs", 2.0});
    nlohmann::json imports = nlohmann::json::array();
    for (const Export& e : exports) {
        const auto run = test::runDonut(
            fmt::format("export --quiet --net {} --out '{}' --scale {}", e.preset, (dir / e.file).string(), e.scale));
        INFO(run.output);
        REQUIRE(run.exitCode == 0);
        imports.push_back((dir / e.file).string());
    }
    const nlohmann::json spec = {{"imports", imports},
                                 {"make",
                                  {{"torus", (dir / "freecad_torus.step").string()},
                                   {"cylinder", (dir / "freecad_cylinder.step").string()},
                                   {"major", 4.0},
                                   {"minor", 2.0},
                                   {"radius", 2.0},
                                   {"height", 5.0}}}};
    std::ofstream(dir / "spec.json") << spec.dump(1);
    const auto run = test::runCommand(fmt::format("DONUT_FREECAD_SPEC='{}' freecadcmd '{}'", (dir / "spec.json").string(),
                                                  test::sourcePath("tools/interop/freecad_cad.py").string()));
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    const auto reports = freecadReports(run.output);

    std::map<std::string, double> exactVolume;
    for (const Export& e : exports) {
        const ControlNet net = presetNet(e.preset).value();
        const bool closed =
            net.uDirection().closure == Closure::periodic && net.vDirection().closure == Closure::periodic;
        const std::string path = (dir / e.file).string();
        INFO(path);
        REQUIRE(reports.count(path) == 1);
        const nlohmann::json& r = reports.at(path);
        INFO(r.dump());
        REQUIRE(r["read"] == true);
        CHECK(r["valid"] == true);
        CHECK(r["faces"] == 1);
        CHECK(r["surface"] == "BSplineSurface");
        CHECK(r["degrees"] == nlohmann::json({3, 3}));
        CHECK(r["poles"] == nlohmann::json({net.rows(), net.cols()}));
        CHECK(r["periodic"] == nlohmann::json({net.uDirection().closure == Closure::periodic,
                                               net.vDirection().closure == Closure::periodic}));
        CHECK(r["shells"] == nlohmann::json({closed}));
        CHECK(r["solids"] == (closed ? 1 : 0));
        if (!closed) continue;
        if (!exactVolume.count(e.preset)) exactVolume[e.preset] = checkedExactVolume(e.preset);
        const double expected = exactVolume[e.preset] * e.scale * e.scale * e.scale;
        // FreeCAD's surface integrated over its knot spans: the solid's volume.
        CHECK(std::abs(r["divergence_volume"].get<double>() - expected) <= 1e-4 * expected);
        // Shape.Volume integrates a face as one Gauss domain (OpenCASCADE's
        // BRepGProp without a tolerance): 6.8e-4 low on the one-face torus.
        CHECK(std::abs(r["volume"].get<double>() - expected) <= 1e-3 * expected);
    }

    // FreeCAD's torus (R = 4, r = 2) is the preset's shape: the same
    // silhouette in donut render, and donut check passes on it.
    for (const char* made : {"freecad_torus.step", "freecad_cylinder.step"})
        CHECK_THAT(run.output, Catch::Contains("FREECAD made " + (dir / made).string()));
    const std::string freecadTorus = (dir / "freecad_torus.step").string();
    for (const auto& [net, png] : {std::pair{freecadTorus, "freecad_torus.png"}, {std::string("torus"), "torus.png"}}) {
        const auto render = test::runDonut(fmt::format("render --net '{}' --out '{}' --size 320x180", net, (dir / png).string()));
        INFO(render.output);
        REQUIRE(render.exitCode == 0);
    }
    const auto mine = covered(readPng((dir / "torus.png").string()));
    const auto theirs = covered(readPng((dir / "freecad_torus.png").string()));
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < mine.size(); ++i) both += mine[i] && theirs[i], either += mine[i] || theirs[i];
    INFO(both << " of " << either << " covered pixels shared");
    CHECK(either > mine.size() / 10);
    CHECK(double(both) >= 0.99 * double(either));
    for (const char* made : {"freecad_torus.step", "freecad_cylinder.step"}) {
        const auto check = test::runDonut(fmt::format("check --net '{}' --tess 9", (dir / made).string()));
        INFO(check.output);
        CHECK(check.exitCode == 0);
    }
    const auto cylinder = test::runDonut(fmt::format("render --net '{}' --out '{}' --size 320x180 --pitch 50",
                                                     (dir / "freecad_cylinder.step").string(),
                                                     (dir / "freecad_cylinder.png").string()));
    INFO(cylinder.output);
    CHECK(cylinder.exitCode == 0);
}
