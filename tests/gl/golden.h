#pragma once
// Golden images: reference renders kept in tests/golden/, looked at by a
// person when they were made. A failing comparison writes the actual image and
// a diff next to the build (tests/output/golden/) so a person can look again.
// DONUT_UPDATE_GOLDEN=1 rewrites the references (then look at them!).
#include "engine/io/image.h"
#include "tests/gl/image_compare.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace donut::test {

inline void checkGolden(const std::string& name, const Image& actual) {
    const auto goldenPath = sourcePath("tests/golden/" + name + ".png");
    if (const char* update = std::getenv("DONUT_UPDATE_GOLDEN"); update && std::string(update) == "1") {
        writePng(goldenPath.string(), actual);
        WARN("rewrote " << goldenPath.string());
        return;
    }
    const Image expected = readPng(goldenPath.string());
    REQUIRE(expected.width == actual.width);
    REQUIRE(expected.height == actual.height);
    // Thresholds: the same llvmpipe on another CPU (other vector width), zink
    // or a newer Mesa rounds a little differently, mostly on silhouettes, in
    // the steep specular peak, the sprinkle edges and a zebra stripe's edge.
    // Allow a mean of 0.5/255, and 0.5% of pixels off by more than 24/255; a
    // real change (light, material, bump sign, framing, a stripe or colour
    // map rule) moves far more than that.
    const Comparison c = compare(expected, actual, 24);
    const bool ok = c.meanDifference <= 0.5 && c.fractionOver <= 0.005;
    if (!ok) {
        const auto dir = std::filesystem::path(DONUT_TEST_OUTPUT_DIR) / "golden";
        std::filesystem::create_directories(dir);
        writePng((dir / (name + ".actual.png")).string(), actual);
        writePng((dir / (name + ".diff.png")).string(), c.diff);
        WARN("wrote " << (dir / (name + ".actual.png")).string() << " and " << name << ".diff.png");
    }
    INFO(name << ": max " << c.maxDifference << "/255, mean " << c.meanDifference << "/255, "
              << c.fractionOver * 100 << "% of pixels over 24/255");
    CHECK(ok);
}

}  // namespace donut::test
