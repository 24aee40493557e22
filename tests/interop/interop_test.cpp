// The exports opened by the tools people use (issue 22): the Khronos
// glTF-Validator, Blender 3.4 and three.js in headless Chromium. Each runs
// the real `donut` binary, then the tool, and checks what the tool reports
// against figures computed here from the grid's size and the engine.
#include "engine/base/worst_error.h"
#include "tests/app/run_donut.h"
#include "tests/support/scratch_dir.h"

#include "engine/io/image.h"
#include "engine/io/net_file.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/scene/bump_image.h"
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/net_presets.h"
#include "testing/sample_nets.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace donut;

namespace {

namespace fs = std::filesystem;

const std::string interopDir = test::sourcePath("tools/interop").string();

void requireTools() {
    INFO("tools/interop/node_modules is missing: run scripts/setup (npm ci from tools/interop/package-lock.json)");
    REQUIRE(fs::exists(interopDir + "/node_modules/gltf-validator"));
    REQUIRE(fs::exists(interopDir + "/node_modules/three"));
}

// The exports are written by DONUT_INTEROP_EXPORTER when it names a binary (a
// donut linked with a fault, for a mutation check that rebuilds nothing in
// the tree), else by the build's donut; `render` is always the build's.
void exportTo(const fs::path& file, const std::string& options) {
    const char* exporter = std::getenv("DONUT_INTEROP_EXPORTER");
    const std::string arguments = fmt::format("export --quiet --out '{}' {}", file.string(), options);
    const auto run = exporter && *exporter ? test::runCommand(std::string(exporter) + " " + arguments)
                                           : test::runDonut(arguments);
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
// The level-N row's volume and the exact volume of `donut check --net NAME`'s
// convergence table.
struct CheckedVolume {
    double mesh = 0.0, exact = 0.0;
};

CheckedVolume checkedVolume(const std::string& net, int level) {
    const auto run = test::runDonutStdout(fmt::format("check --json --net {} --tess {}", net, level));
    INFO(run.output << run.errors);
    REQUIRE(run.exitCode == 0);
    CheckedVolume volume;
    const auto report = nlohmann::json::parse(run.output);
    for (const auto& row : report["convergence"]["rows"])
        if (row["level"] == level) volume.mesh = row["volume"].get<double>();
    volume.exact = report["convergence"]["exact_volume"].get<double>();
    REQUIRE(volume.mesh > 0.0);
    return volume;
}

double checkVolume(int level) {
    const double volume = checkedVolume("donut", level).mesh;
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

// HSV of an 8-bit display colour: hue in degrees, saturation and value in [0, 1].
struct Hsv {
    double hue = 0.0, saturation = 0.0, value = 0.0;
};

Hsv hsv(const std::uint8_t* p) {
    const double r = p[0] / 255.0, g = p[1] / 255.0, b = p[2] / 255.0;
    const double high = std::max({r, g, b}), low = std::min({r, g, b}), range = high - low;
    Hsv out;
    out.value = high;
    out.saturation = high > 0.0 ? range / high : 0.0;
    if (range <= 0.0) return out;
    if (high == r) out.hue = 60.0 * std::fmod((g - b) / range + 6.0, 6.0);
    else if (high == g) out.hue = 60.0 * ((b - r) / range + 2.0);
    else out.hue = 60.0 * ((r - g) / range + 4.0);
    return out;
}

// The mask shrunk by r pixels: a pixel stays when its (2r + 1)^2 square lies in it.
std::vector<bool> eroded(const std::vector<bool>& mask, int width, int height, int r) {
    std::vector<bool> out(mask.size(), false);
    for (int y = r; y < height - r; ++y)
        for (int x = r; x < width - r; ++x) {
            bool all = true;
            for (int dy = -r; dy <= r && all; ++dy)
                for (int dx = -r; dx <= r && all; ++dx) all = mask[std::size_t(y + dy) * std::size_t(width) + std::size_t(x + dx)];
            out[std::size_t(y) * std::size_t(width) + std::size_t(x)] = all;
        }
    return out;
}

// The picture's high-frequency energy inside `inside` (which must keep 1
// pixel off the picture's edge): the mean square of the luma (Rec. 709
// weights on the 8-bit display values) minus its 3 x 3 box blur.
double highFrequencyEnergy(const Image& image, const std::vector<bool>& inside) {
    const auto luma = [&image](int x, int y) {
        const std::uint8_t* p = image.pixel(x, y);
        return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    };
    double sum = 0.0;
    std::size_t count = 0;
    for (int y = 1; y < image.height - 1; ++y)
        for (int x = 1; x < image.width - 1; ++x) {
            if (!inside[std::size_t(y) * std::size_t(image.width) + std::size_t(x)]) continue;
            double blur = 0.0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) blur += luma(x + dx, y + dy);
            const double detail = luma(x, y) - blur / 9.0;
            sum += detail * detail;
            ++count;
        }
    return count ? sum / double(count) : 0.0;
}

// The correlation of two pictures' fine detail (luma less its 3 x 3 box blur,
// as highFrequencyEnergy) over the pixels of `inside`: 1 when the same
// bumps shade the same pixels the same way, about 0 when they are unrelated.
double detailCorrelation(const Image& a, const Image& b, const std::vector<bool>& inside) {
    const auto detail = [](const Image& image, int x, int y) {
        const auto luma = [&image](int px, int py) {
            const std::uint8_t* p = image.pixel(px, py);
            return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        };
        double blur = 0.0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) blur += luma(x + dx, y + dy);
        return luma(x, y) - blur / 9.0;
    };
    double ab = 0.0, aa = 0.0, bb = 0.0;
    for (int y = 1; y < a.height - 1; ++y)
        for (int x = 1; x < a.width - 1; ++x) {
            if (!inside[std::size_t(y) * std::size_t(a.width) + std::size_t(x)]) continue;
            const double p = detail(a, x, y), q = detail(b, x, y);
            ab += p * q;
            aa += p * p;
            bb += q * q;
        }
    return ab / std::sqrt(std::max(aa * bb, 1e-300));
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
    // Every preset (issue 36): open, creased, rational; uniform and adaptive.
    for (const NetPreset& preset : netPresets()) {
        const std::string name(preset.name);
        exports.push_back({name + "_preset.glb", "--tess 9 --net " + name});
        exports.push_back({name + "_adaptive.gltf", "--deflection 0.05 --net " + name});
    }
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

// The boundary loops Blender found, as blender_import.py dumps them.
using Loops = std::vector<std::vector<glm::dvec3>>;

Loops readLoops(const fs::path& file) {
    std::ifstream in(file);
    REQUIRE(in);
    Loops loops;
    for (const auto& loop : nlohmann::json::parse(in)) {
        loops.emplace_back();
        for (const auto& p : loop) loops.back().emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    }
    return loops;
}

// The worst distance of the loops' vertices from the curve `offCurve`
// measures, and whether every corner is one of them (within `tolerance`).
double worstOff(const Loops& loops, const std::function<double(const glm::dvec3&)>& offCurve) {
    double worst = 0.0;
    for (const auto& loop : loops)
        for (const glm::dvec3& p : loop) worst = worseError(worst, offCurve(p));
    return worst;
}

bool visits(const Loops& loops, const glm::dvec3& corner, double tolerance) {
    for (const auto& loop : loops)
        for (const glm::dvec3& p : loop)
            if (glm::length(p - corner) <= tolerance) return true;
    return false;
}

TEST_CASE("blender: the tube, the sheet, the crease and the exact torus import as .glb and .obj with their open "
          "boundaries on the boundary curves, one winding, and UVs of the knot domain", "[interop]") {
    const auto dir = test::scratchDir("interop_blender_nurbs");
    const int level = 9, k = level - 1;  // k segments per patch
    // The presets' patches (net_presets.h): the torus 4 x 4 (four quarter
    // arcs each way, periodic), the tube 4 around (periodic) x 2 along
    // (clamped, 5 points), the sheet 3 x 3 (clamped, 6 points each way), the
    // crease 4 across (9 points, the triple knot empties two spans) x 2
    // along. A periodic direction has 4k vertices (its glTF one more: the
    // seam's s = 1), a clamped one 1 more than its segments; the crease
    // writes the ridge's row of 2k + 1 vertices twice (their two normals).
    const double torusR = 4.0, torusr = 2.0;
    const CheckedVolume torusVolume = checkedVolume("torus", level);
    // The exact torus's volume is 2 pi^2 R r^2, whatever donut check says
    // (to 1e-8: the net keeps its weights in float).
    REQUIRE(torusVolume.exact == Approx(2.0 * M_PI * M_PI * torusR * torusr * torusr).epsilon(1e-6));
    // Its level-9 mesh is inscribed: 32 chords around each circle keep
    // sin(h) / h, h = 2 pi / 32, of each way's extent, about 1 - 2 h^2 / 6 =
    // 0.987 of the volume (found 311.76 of 315.83).
    REQUIRE(torusVolume.mesh < torusVolume.exact);
    REQUIRE(torusVolume.mesh == Approx(torusVolume.exact).epsilon(0.02));
    struct Case {
        std::string net, ext;
        int vertices, merged, loops;
        std::vector<int> loopEdges;
        nlohmann::json front, uvAffine;
    };
    // UVs in Blender are (s, 1 - t) for both formats. Along a clamped
    // direction whose points sit at the knots' Greville abscissae, the
    // position is linear in the knot parameter, so the texture coordinate
    // of the knot domain is an affine function of it: the sheet's
    // s = (x + 6) / 12, t = (y + 6) / 12, the crease's t = (y + 4) / 8, s as
    // the sheet's, the tube's t = (z + 4) / 8 (an even spread of the
    // sheet's uneven knots would put s = 1/3, not 1/4, at x = -3).
    const auto affine = [](int uv, int coord, double a, double b) {
        return nlohmann::json{{"uv", uv}, {"coord", coord}, {"a", a}, {"b", b}};
    };
    const nlohmann::json up = {{"direction", {0, 0, 1}}}, outward = {{"from_axis", "z"}};
    const nlohmann::json sheetUv = {affine(0, 0, 0.5, 1.0 / 12), affine(1, 1, 0.5, -1.0 / 12)};
    const nlohmann::json creaseUv = {affine(0, 0, 0.5, 1.0 / 12), affine(1, 1, 0.5, -1.0 / 8)};
    const nlohmann::json tubeUv = {affine(1, 2, 0.5, -1.0 / 8)};
    const int tubeAlong = 2 * k + 1, crease = (4 * k + 1) * (2 * k + 1);
    const std::vector<Case> cases = {
        {"torus", "glb", (4 * k + 1) * (4 * k + 1), 8 * k + 1, 0, {}, nullptr, nullptr},
        {"torus", "obj", 4 * k * 4 * k, 0, 0, {}, nullptr, nullptr},
        {"tube", "glb", (4 * k + 1) * tubeAlong, tubeAlong, 2, {4 * k, 4 * k}, outward, tubeUv},
        {"tube", "obj", 4 * k * tubeAlong, 0, 2, {4 * k, 4 * k}, outward, tubeUv},
        {"sheet", "glb", (3 * k + 1) * (3 * k + 1), 0, 1, {12 * k}, up, sheetUv},
        {"sheet", "obj", (3 * k + 1) * (3 * k + 1), 0, 1, {12 * k}, up, sheetUv},
        {"crease", "glb", crease + 2 * k + 1, 2 * k + 1, 1, {12 * k}, up, creaseUv},
        {"crease", "obj", crease + 2 * k + 1, 2 * k + 1, 1, {12 * k}, up, creaseUv},
    };
    nlohmann::json specs = nlohmann::json::array();
    std::vector<fs::path> gltf;
    for (const Case& c : cases) {
        const fs::path file = dir / (c.net + "." + c.ext);
        exportTo(file, fmt::format("--tess {} --net {}", level, c.net));
        if (c.ext == "glb") gltf.push_back(file);
        nlohmann::json spec = {{"path", file.string()}, {"vertices", c.vertices}, {"uv", true}, {"material", true},
                               {"merge_seam", true}, {"merged", c.merged}, {"boundary_loops", c.loops},
                               {"loop_edges", c.loopEdges}, {"uv_group", c.net},
                               {"volume", c.net == "torus" ? nlohmann::json(torusVolume.mesh) : nlohmann::json()},
                               {"dump_boundary", (dir / (c.net + "_" + c.ext + "_loops.json")).string()}};
        if (!c.front.is_null()) spec["front"] = c.front;
        if (!c.uvAffine.is_null()) spec["uv_affine"] = c.uvAffine;
        specs.push_back(spec);
    }
    requireValidGltf(gltf);
    const fs::path specFile = dir / "spec.json";
    std::ofstream(specFile) << specs.dump(1);
    const auto run = test::runCommand(fmt::format("blender -b --factory-startup --python-exit-code 1 --python '{}/blender_import.py' -- '{}'",
                                                  interopDir, specFile.string()));
    INFO(run.output);
    CHECK(run.exitCode == 0);
    for (const Case& c : cases) {
        const std::string path = (dir / (c.net + "." + c.ext)).string();
        const auto at = run.output.find(path + ": {");
        REQUIRE(at != std::string::npos);
        const std::string report = run.output.substr(at, run.output.find('\n', at) - at);
        INFO(report);
        CHECK(report.substr(report.size() - 4) == ": ok");
        if (!c.uvAffine.is_null()) CHECK_THAT(report, Catch::Contains(R"("uv_affine_worst": )"));
    }
    CHECK_THAT(run.output, !Catch::Contains(": differ"));

    // The loops lie on the boundary curves, known in closed form: the tube's
    // ends are the circles of radius 2 at z = -4 and 4 (exact rational
    // circles), the sheet's and the crease's the edges of their rectangles
    // (x and y are linear in the knots, so the ends are x = +-6, y = +-6 or
    // +-4), passing through the four corner points. Within 1e-5 of the
    // extent (issue 36's tolerance).
    for (const std::string ext : {"glb", "obj"}) {
        INFO(ext);
        const Loops tube = readLoops(dir / ("tube_" + ext + "_loops.json"));
        REQUIRE(tube.size() == 2);
        for (const auto& loop : tube) {
            const double end = loop.front().z < 0.0 ? -4.0 : 4.0;
            CHECK(worstOff({loop}, [end](const glm::dvec3& p) {
                      return std::max(std::abs(p.z - end), std::abs(std::hypot(p.x, p.y) - 2.0));
                  }) <= 8e-5);
        }
        CHECK(tube[0].front().z * tube[1].front().z < 0.0);  // one loop at each end
        for (const auto& [net, halfY] : {std::pair{std::string("sheet"), 6.0}, std::pair{std::string("crease"), 4.0}}) {
            INFO(net);
            const Loops loops = readLoops(dir / (net + "_" + ext + "_loops.json"));
            REQUIRE(loops.size() == 1);
            CHECK(worstOff(loops, [halfY](const glm::dvec3& p) {
                      return std::abs(std::max(std::abs(p.x) / 6.0, std::abs(p.y) / halfY) - 1.0) * 6.0;
                  }) <= 12e-5);
            const ControlNet control = *presetNet(net);
            for (const int r : {0, control.rows() - 1})
                for (const int c : {0, control.cols() - 1}) CHECK(visits(loops, glm::dvec3(control.at(r, c)), 12e-5));
        }
    }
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
    // threejs_render.mjs fails unless three.js projects with the file's
    // camera aspect and the viewport has that aspect (within half a pixel).
    const auto three = test::runCommand(fmt::format("node '{}/threejs_render.mjs' '{}' '{}' {}", interopDir,
                                                    (dir / "donut.glb").string(), (dir / "three").string(), size));
    INFO(three.output);
    REQUIRE(three.exitCode == 0);
    {
        const auto at = three.output.find("camera aspect ");
        REQUIRE(at != std::string::npos);
        CHECK(std::stod(three.output.substr(at + 14)) == Approx(double(width) / height).epsilon(1e-6));
    }
    const Image ours = readPng((dir / "donut_render.png").string());
    const Image theirs = readPng((dir / "three_silhouette.png").string());
    const Image picture = readPng((dir / "three_picture.png").string());
    const Image flat = readPng((dir / "three_flat.png").string());
    for (const Image* image : {&ours, &theirs, &picture, &flat}) {
        REQUIRE(image->width == width);
        REQUIRE(image->height == height);
    }
    const std::uint8_t background[3] = {31, 31, 36};  // config/render.json's (0.12, 0.12, 0.14)
    const std::uint8_t black[3] = {0, 0, 0};
    const auto a = coverage(ours, background), b = coverage(theirs, black);
    std::size_t both = 0, either = 0, silhouette = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
        silhouette += b[i];
    }
    const double iou = double(both) / double(std::max<std::size_t>(either, 1));
    INFO("silhouette IoU " << iou << " over " << either << " pixels");
    CHECK(either > a.size() / 10);  // the donut fills a good part of the picture
    CHECK(iou >= 0.99);

    // Gold. The material is the seed's Phong gold diffuse, display values
    // (0.75164, 0.60648, 0.22648): hue 43.4 degrees, saturation 0.70; its
    // glTF base colour is that decoded to linear, F0 = (0.525, 0.326, 0.042)
    // (hue 35.3 in linear values). A metal lit by white light (the headlight,
    // the grey room) shows k (F0 + a (1 - F0)) in linear, k <= 1 the light,
    // a in [0, 1] Fresnel's whitening at grazing angles. Written as sRGB,
    // over k in [0.05, 1] and a in [0, 0.8], that is hue 35.8 to 43.4
    // degrees (34.3 to 44.0 rounded to 8 bits); saturation 0.70 to 0.85 at
    // a = 0 (the sRGB toe saturates dark values), 0.31 to 0.37 at a = 0.25,
    // 0.05 at a = 0.8. Measured (r172, SwiftShader) on the judged pixels:
    // hue 36.5 to 43.0 (1st to 99th percentile), median 41.6; saturation
    // median 0.685, 5th percentile 0.48. A gold pixel: hue in [33, 47] (the
    // locus and 1 to 3 degrees for 8 bits) and saturation at least 0.30
    // (a <= 0.25). Judged are the silhouette's pixels (1 pixel in) whose
    // brightest channel is in [32, 250] of 255: dark ones have a hue good to
    // several degrees only, and where the headlight's mirror image clips
    // red (then green) the hue runs to 60. Required: at least 50% of the
    // silhouette judged (measured 91%), 95% of those gold (measured 99.8%)
    // and their median saturation at least 0.55 (measured 0.685; a grey
    // metal has 0, a pale gold less).
    const auto inside = eroded(b, width, height, 1);
    std::size_t judged = 0, gold = 0;
    std::vector<double> saturations;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (!inside[std::size_t(y) * std::size_t(width) + std::size_t(x)]) continue;
            const Hsv c = hsv(picture.pixel(x, y));
            if (c.value < 32.0 / 255.0 || c.value > 250.0 / 255.0) continue;
            ++judged;
            saturations.push_back(c.saturation);
            gold += c.hue >= 33.0 && c.hue <= 47.0 && c.saturation >= 0.30;
        }
    REQUIRE(judged > 0);
    std::nth_element(saturations.begin(), saturations.begin() + std::ptrdiff_t(saturations.size() / 2), saturations.end());
    const double medianSaturation = saturations[saturations.size() / 2];
    const double goldShare = double(gold) / double(judged);
    INFO("gold: " << judged << " of " << silhouette << " silhouette pixels judged, " << goldShare
                  << " of them gold, median saturation " << medianSaturation);
    CHECK(double(judged) >= 0.5 * double(silhouette));
    CHECK(goldShare >= 0.95);
    CHECK(medianSaturation >= 0.55);

    // The bump: the normal map's sprinkles are fine detail the smooth mesh
    // has not. The high-frequency energy inside the silhouette (2 pixels in,
    // so the 3 x 3 blur never meets the background) of the picture over that
    // of the same view with the normal map taken off: 1 exactly without a
    // normal map; measured 102 (142.8 / 1.39). Required: at least 20.
    const auto deep = eroded(b, width, height, 2);
    const double bumped = highFrequencyEnergy(picture, deep), smooth = highFrequencyEnergy(flat, deep);
    INFO("high-frequency energy " << bumped << " with the normal map, " << smooth << " without: ratio "
                                  << bumped / std::max(smooth, 1e-12));
    CHECK(smooth > 0.0);
    CHECK(bumped >= 20.0 * smooth);
}

TEST_CASE("three.js: the exact torus, the tube and the sheet, exported as .glb, show the bumps of donut render --net "
          "where it shows them (their normal maps)", "[interop]") {
    requireTools();
    const auto dir = test::scratchDir("interop_threejs_nurbs");
    const int width = 640, height = 360;
    const std::string size = fmt::format("{}x{}", width, height);
    const std::vector<std::string> nets = {"torus", "tube", "sheet"};
    std::vector<fs::path> files;
    std::string models;  // FILE PREFIX pairs: one browser draws them all
    for (const std::string& name : nets) {
        files.push_back(dir / (name + ".glb"));
        exportTo(files.back(), "--tess 17 --net " + name);
        models += fmt::format(" '{}' '{}'", files.back().string(), (dir / name).string());
        const auto render = test::runDonut(fmt::format("render --net {} --tess 17 --exact --samples 1 --size {} --out '{}'",
                                                       name, size, (dir / (name + "_render.png")).string()));
        INFO(render.output);
        REQUIRE(render.exitCode == 0);
    }
    requireValidGltf(files);
    // The headlight alone, as donut render lights: the room's reflections
    // would lead a metal's bumps where the surface faces the eye (the tube:
    // with the room its detail correlates -0.12 with donut render's).
    const auto three = test::runCommand(fmt::format("node '{}/threejs_render.mjs' --headlight-only{} {}", interopDir,
                                                    models, size));
    INFO(three.output);
    REQUIRE(three.exitCode == 0);
    for (const std::string& name : nets) {
        const fs::path ours = dir / (name + "_render.png");
        const Image donut = readPng(ours.string());
        const Image silhouette = readPng((dir / (name + "_silhouette.png")).string());
        const Image picture = readPng((dir / (name + "_picture.png")).string());
        const Image flat = readPng((dir / (name + "_flat.png")).string());
        for (const Image* image : {&donut, &silhouette, &picture, &flat}) {
            REQUIRE(image->width == width);
            REQUIRE(image->height == height);
        }
        const std::uint8_t background[3] = {31, 31, 36}, black[3] = {0, 0, 0};
        const auto a = coverage(donut, background), b = coverage(silhouette, black);
        std::size_t both = 0, either = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            both += a[i] && b[i];
            either += a[i] || b[i];
        }
        const double iou = double(both) / double(std::max<std::size_t>(either, 1));
        // The same camera (the file's is donut's framing of the net): the same surface on the same pixels.
        const auto deep = eroded(b, width, height, 2);
        const double bumped = highFrequencyEnergy(picture, deep), smooth = highFrequencyEnergy(flat, deep);
        // Both light the bumps with a headlight, so where the map puts each
        // sprinkle where donut render does, its lit and shaded sides fall on
        // the same pixels and the two pictures' fine detail correlates,
        // though the lighting models differ (Phong, metallic-roughness).
        // Measured: torus 0.249, tube 0.211, sheet 0.319; three.js's view
        // without the map -0.009, -0.027, -0.007. Required: 0.12, and below
        // 0.06 in magnitude without the map.
        const double withMap = detailCorrelation(donut, picture, deep), without = detailCorrelation(donut, flat, deep);
        INFO(name << ": silhouette IoU " << iou << ", high-frequency energy " << bumped << " with the map, " << smooth
                  << " without; detail correlation with donut render " << withMap << " (without the map " << without << ")");
        CHECK(either > a.size() / 20);
        CHECK(iou >= 0.99);
        CHECK(bumped >= 20.0 * smooth);
        CHECK(withMap >= 0.12);
        CHECK(std::abs(without) < 0.06);
    }
}
