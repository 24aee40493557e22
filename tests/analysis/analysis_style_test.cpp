// The analysis modes' CPU rules (engine/scene/surface_analysis.h) and the
// legend (render/analysis_legend.h), judged by values worked out by hand.
#include "engine/surface/curvature.h"
#include "engine/scene/scene_style.h"
#include "render/analysis_legend.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <random>

using namespace donut;

namespace {

glm::ivec3 rgb8(glm::vec3 c) { return glm::ivec3(glm::round(c * 255.0f)); }

Image greyImage(int width, int height) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width * height * 4), 100)};
    return image;
}

glm::ivec3 pixelAt(const Image& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

}  // namespace

TEST_CASE("analysis style: the colour map runs blue, cyan, green, yellow, red and keeps its end colours",
          "[analysis]") {
    CHECK(rgb8(colourMapColour(0.0)) == glm::ivec3(0, 0, 255));
    CHECK(rgb8(colourMapColour(0.25)) == glm::ivec3(0, 255, 255));
    CHECK(rgb8(colourMapColour(0.5)) == glm::ivec3(0, 255, 0));
    CHECK(rgb8(colourMapColour(0.75)) == glm::ivec3(255, 255, 0));
    CHECK(rgb8(colourMapColour(1.0)) == glm::ivec3(255, 0, 0));
    // Out of range: the end colours (Rhino's rule); NaN in the middle, never noise.
    CHECK(rgb8(analysisColour(-7.0, {-1.0, 1.0})) == glm::ivec3(0, 0, 255));
    CHECK(rgb8(analysisColour(7.0, {-1.0, 1.0})) == glm::ivec3(255, 0, 0));
    CHECK(rgb8(colourMapColour(std::nan(""))) == glm::ivec3(0, 255, 0));
}

TEST_CASE("analysis style: the automatic range is symmetric, the 99th percentile of |value| over regular vertices",
          "[analysis]") {
    std::vector<glm::vec4> curvature;
    for (int i = 0; i < 1000; ++i) curvature.emplace_back(i % 2 == 0 ? i / 1000.0f : -i / 1000.0f, 0.0f, 0.0f, 0.0f);
    curvature.emplace_back(1e9f, 0.0f, 0.0f, 1.0f);  // singular: not counted
    const AnalysisRange r = automaticRange(SurfaceShading::gaussian, curvature);
    // Sorted |K| = 0, 0.001, ..., 0.999: the element at floor(999 * 0.99) = 989.
    CHECK(r.high == Approx(0.989));
    CHECK(r.low == -r.high);
    const AnalysisRange flat = automaticRange(SurfaceShading::mean, std::vector<glm::vec4>(10, glm::vec4(0.0f)));
    CHECK(flat.high > 0.0);
    CHECK(flat.high <= 1e-29);
    const AnalysisRange draft = automaticRange(SurfaceShading::draft, {});
    CHECK(draft.low == -90.0);
    CHECK(draft.high == 90.0);
    // k2 = 2H - k1, and a net whose t_u x t_v points in gets -H and k1, k2 = -k2, -k1.
    const glm::vec4 c(6.0f, -2.0f, -1.0f, 0.0f);  // k1 = -1, k2 = -3
    CHECK(curvatureValue(SurfaceShading::minCurvature, c) == -3.0);
    CHECK(curvatureValue(SurfaceShading::maxCurvature, c, -1.0f) == 3.0);
    CHECK(curvatureValue(SurfaceShading::minCurvature, c, -1.0f) == 1.0);
    CHECK(curvatureValue(SurfaceShading::mean, c, -1.0f) == 2.0);
    CHECK(curvatureValue(SurfaceShading::gaussian, c, -1.0f) == 6.0);
}

TEST_CASE("analysis style: zebra stripes of equal width are curvature.h's even bands", "[analysis]") {
    std::mt19937 rng(37);
    std::normal_distribution<double> d;
    int checked = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const glm::dvec3 n = glm::normalize(glm::dvec3(d(rng), d(rng), std::abs(d(rng))));
        const glm::dvec3 view = glm::normalize(glm::dvec3(0.2 * d(rng), 0.2 * d(rng), -1.0));
        for (const ZebraDirection direction : {ZebraDirection::vertical, ZebraDirection::horizontal}) {
            const int band = zebraBand(n, view, zebraAxis(direction), zebraReference(), 16);
            CHECK(zebraLight(n, view, zebraAxis(direction), zebraReference(), 16, 0.5) == (band % 2 == 0));
            ++checked;
        }
    }
    CHECK(checked == 4000);
    // Isophotes: n.l = 1 is the top band (11 of 12: odd, dark), n.l = -1 band 0 (light).
    CHECK_FALSE(isophoteLight({0, 0, 1}, {0, 0, 1}, 12));
    CHECK(isophoteLight({0, 0, -1}, {0, 0, 1}, 12));
    CHECK(isophoteLight({1, 0, 0}, {0, 0, 1}, 12));  // n.l = 0: band (0 + 1) / 2 * 12 = 6, even
}

TEST_CASE("analysis legend: five values from high to low with the units, the bar's ends the map's end colours",
          "[analysis]") {
    const LegendLayout k = legendLayout(SurfaceShading::gaussian, {-2.0, 2.0});
    CHECK(k.title == "K [1/L^2]");
    REQUIRE(k.ticks.size() == 5);
    const std::vector<std::string> labels{"2", "1", "0", "-1", "-2"};
    for (std::size_t i = 0; i < 5; ++i) CHECK(k.ticks[i].label == labels[i]);
    const LegendLayout d = legendLayout(SurfaceShading::draft, {-90.0, 90.0});
    CHECK(d.title == "draft [deg]");
    CHECK(d.ticks[1].label == "45");
    CHECK(legendLayout(SurfaceShading::mean, {-0.3, 0.3}).ticks[2].label == "0");  // not 5.55e-17

    Image image = greyImage(480, 270);
    drawAnalysisLegend(image, SurfaceShading::gaussian, {-2.0, 2.0});
    const LegendBox b = legendBox(480, 270);
    CHECK(b.x + b.width <= 480);
    CHECK(b.barHeight > 100);
    const int middle = b.barX + b.barWidth / 2;
    CHECK(pixelAt(image, middle, b.barTop) == glm::ivec3(255, 0, 0));
    CHECK(pixelAt(image, middle, b.barTop + b.barHeight - 1) == glm::ivec3(0, 0, 255));
    // Nothing outside the panel changes; inside it, text in light grey.
    int changedOutside = 0, textPixels = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const bool inside = x >= b.x && x < b.x + b.width && y >= b.y && y < b.y + b.height;
            if (!inside && pixelAt(image, x, y) != glm::ivec3(100)) ++changedOutside;
            if (inside && pixelAt(image, x, y) == glm::ivec3(235)) ++textPixels;
        }
    CHECK(changedOutside == 0);
    CHECK(textPixels > 100);
    // Phong has no legend.
    Image plain = greyImage(64, 64);
    drawAnalysisLegend(plain, SurfaceShading::shaded, {-1.0, 1.0});
    CHECK(plain.rgba == greyImage(64, 64).rgba);
}
