#include "engine/io/image.h"
#include "tests/app/run_donut.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace donut;

namespace {

// Fraction of pixels that are not the background colour.
double coverage(const Image& image) {
    const auto* bg = image.pixel(0, 0);
    long long covered = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto* p = image.pixel(x, y);
            covered += p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2];
        }
    return double(covered) / (double(image.width) * image.height);
}

}  // namespace

TEST_CASE("render command: writes a PNG of the requested size showing the donut", "[render]") {
    const auto dir = test::scratchDir("render_cli");
    const auto out = (dir / "donut.png").string();
    const auto run = test::runDonut("render --out " + out + " --size 320x200 --tess 12");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    const Image image = readPng(out);
    CHECK(image.width == 320);
    CHECK(image.height == 200);
    // Framed: the donut fills a good part of the image but not all of it.
    CHECK(coverage(image) > 0.2);
    CHECK(coverage(image) < 0.8);
    // Gold: where covered, red > green > blue on average.
    long long r = 0, g = 0, b = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto* p = image.pixel(x, y);
            r += p[0], g += p[1], b += p[2];
        }
    CHECK(r > g);
    CHECK(g > b);
}

TEST_CASE("render command: --net draws each preset whole in the frame", "[render][nets]") {
    const auto dir = test::scratchDir("render_presets");
    // Framed from the surface's bounds (a sphere about them): the whole
    // surface in view, so nothing touches the border, and a fair part of the
    // picture covered, the dome, the roof and a flat net (one Bezier patch
    // in the plane z = 0, 6 x 6) seen from 35 degrees above included.
    const auto flat = dir / "flat.json";
    std::ofstream(flat) << R"({"rows": 4, "cols": 4, "u": {"closure": "clamped"}, "v": {"closure": "clamped"},
        "points": [[0,0,0],[0,2,0],[0,4,0],[0,6,0],[2,0,0],[2,2,0],[2,4,0],[2,6,0],
                   [4,0,0],[4,2,0],[4,4,0],[4,6,0],[6,0,0],[6,2,0],[6,4,0],[6,6,0]]})";
    for (const std::string& name : std::vector<std::string>{"torus", "tube", "sheet", "crease", flat.string()}) {
        INFO(name);
        const auto out = (dir / (std::filesystem::path(name).stem().string() + ".png")).string();
        const auto run = test::runDonut("render --net " + name + " --out " + out + " --size 160x90 --tess 9");
        INFO(run.output);
        REQUIRE(run.exitCode == 0);
        const Image image = readPng(out);
        const auto* bg = image.pixel(0, 0);
        int border = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const auto* p = image.pixel(x, y);
                const bool edge = x == 0 || y == 0 || x + 1 == image.width || y + 1 == image.height;
                border += edge && (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2]);
            }
        CHECK(border == 0);
        CHECK(coverage(image) > 0.1);
        CHECK(coverage(image) < 0.8);
    }
}

TEST_CASE("render command: an unusable bump file warns and renders without bump", "[render][bump]") {
    const auto dir = test::scratchDir("render_bad_bump");
    std::ofstream(dir / "not_an_image.png") << "hello";
    Image small{64, 32, std::vector<std::uint8_t>(64 * 32 * 4, 128)};
    writePng((dir / "small.png").string(), small);
    const auto reference = (dir / "nobump.png").string();
    REQUIRE(test::runDonut("render --out " + reference + " --size 160x100 --tess 8 --no-bump").exitCode == 0);
    const Image unbumped = readPng(reference);
    const struct {
        std::string file, message;
    } cases[] = {
        {(dir / "missing.png").string(), "cannot read"},
        {(dir / "not_an_image.png").string(), "not_an_image.png"},
        {(dir / "small.png").string(), "is 64 x 32, expected 1024 x 512"},
    };
    for (const auto& c : cases) {
        const auto out = (dir / "fallback.png").string();
        const auto run = test::runDonut("render --out " + out + " --size 160x100 --tess 8 --bump " + c.file);
        INFO(run.output);
        CHECK(run.exitCode == 0);
        CHECK_THAT(run.output, Catch::Contains("warning") && Catch::Contains(c.message) &&
                                   Catch::Contains("drawing without bump mapping"));
        CHECK(readPng(out).rgba == unbumped.rgba);
    }
}

TEST_CASE("render command: bad arguments fail with one line and no file", "[render]") {
    const auto dir = test::scratchDir("render_bad_args");
    const auto out = (dir / "x.png").string();
    const std::vector<test::FailingRun> cases = {
        {"render --out " + out + " --size 12", "--size '12': expected WIDTHxHEIGHT"},
        {"render --out " + out + " --size 0x10", "image size 0 x 10 is out of range"},
        {"render --out " + (dir / "x.jpg").string(), "must be a .png file"},
        {"render --out " + out + " --shading toon", "--shading 'toon'"},
        {"render --out " + out + " --tess 1", "below the minimum 2"},
        {"render --out " + out + " --samples 64", "samples per pixel is out of range"},
        {"render --out /nonexistent-dir/x.png --size 16x16", "cannot write '/nonexistent-dir/x.png'"},
        // The camera: what it would clamp or cannot use is refused, not drawn otherwise.
        {"render --out " + out + " --yaw nan", "--yaw: must be a finite number of degrees, not nan"},
        {"render --out " + out + " --pitch 95", "--pitch: must be degrees from -89 to 89, not 95"},
        {"render --out " + out + " --distance -5", "--distance: must be a positive distance, not -5"},
        {"render --out " + out + " --size 16x16 --distance 0.01", "--distance 0.01: out of range for this net ("},
        {"render --out " + out + " --size 16x16 --distance 1e9", "--distance 1000000000: out of range for this net ("},
        // The editor's options before the command were dropped: the default donut was drawn.
        {"--net torus render --out " + out, "--net before `render` is the editor's option, not `render`'s"},
        {"--tess 9 render --out " + out, "--tess before `render` is the editor's option"},
    };
    test::checkEachFailsWithOneLine(cases);
    CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("render command: --adaptive draws the adaptive mesh with as much coverage as the uniform one", "[render][adaptive]") {
    const auto dir = test::scratchDir("render_adaptive");
    const auto adaptive = (dir / "adaptive.png").string(), uniform = (dir / "uniform.png").string();
    const auto run = test::runDonut("render --out " + adaptive + " --size 320x200 --adaptive 0.5");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    CHECK_THAT(run.output, Catch::Contains("adaptive at 0.5 px, bounded: levels"));
    REQUIRE(test::runDonut("render --out " + uniform + " --size 320x200 --tess 33").exitCode == 0);
    // The same silhouette, within a few edge pixels.
    CHECK(coverage(readPng(adaptive)) == Approx(coverage(readPng(uniform))).margin(0.01));
    test::checkEachFailsWithOneLine({
        {"render --out " + adaptive + " --adaptive 0", "--adaptive: must be a positive number of pixels, not 0"},
        {"render --out " + adaptive + " --adaptive 1 --tess 9", "--tess excludes --adaptive"},
    });
}
