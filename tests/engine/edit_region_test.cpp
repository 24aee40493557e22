#include "engine/edit_region.h"
#include "engine/cpu_evaluator.h"
#include "engine/sample_nets.h"
#include "engine/surface_error.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace donut;

namespace {

// How many times the rectangles cover each patch, checking none leaves the net.
std::vector<int> coverCount(int rows, int cols, const std::vector<PatchRect>& rects) {
    std::vector<int> count(std::size_t(rows * cols), 0);
    for (const PatchRect& rect : rects) {
        REQUIRE(rect.rows >= 1);
        REQUIRE(rect.cols >= 1);
        REQUIRE(rect.row >= 0);
        REQUIRE(rect.col >= 0);
        REQUIRE(rect.row + rect.rows <= rows);
        REQUIRE(rect.col + rect.cols <= cols);
        for (int r = rect.row; r < rect.row + rect.rows; ++r)
            for (int c = rect.col; c < rect.col + rect.cols; ++c) ++count[std::size_t(r * cols + c)];
    }
    return count;
}

// From the definition: the patches whose 16 control points (the seed's
// connectivity) include one of `points`.
std::vector<int> patchesNaming(const ControlNet& net, const std::vector<int>& points) {
    const std::set<int> moved(points.begin(), points.end());
    const auto connectivity = net.connectivity();
    std::vector<int> used(std::size_t(net.patchCount()), 0);
    for (int patch = 0; patch < net.patchCount(); ++patch)
        for (int k = 0; k < 16; ++k)
            if (moved.count(connectivity[std::size_t(patch * 16 + k)])) used[std::size_t(patch)] = 1;
    return used;
}

void checkExactCover(const ControlNet& net, const std::vector<int>& points) {
    const auto rects = patchesUsing(net.rows(), net.cols(), points);
    const auto count = coverCount(net.rows(), net.cols(), rects);
    const auto expected = patchesNaming(net, points);
    REQUIRE(count == expected);
    int total = 0;
    for (int used : expected) total += used;
    CHECK(patchCount(rects) == total);
}

}  // namespace

TEST_CASE("edit region: an interior point is used by the 4 x 4 patches before it", "[edit]") {
    // Patch (r, c) uses points (r..r+3, c..c+3): point (10, 20) is in patches 7..10 x 17..20.
    const auto rects = patchesUsing(64, 64, {10 * 64 + 20});
    REQUIRE(rects.size() == 1);
    CHECK(rects[0] == PatchRect{7, 17, 4, 4});
    CHECK(patchCount(rects) == 16);
}

TEST_CASE("edit region: a corner point's patches wrap over both seams in four rectangles", "[edit]") {
    // Point (0, 0): patch rows 61, 62, 63, 0 and the same columns.
    CHECK(patchesUsing(64, 64, {0}) ==
          std::vector<PatchRect>{{0, 0, 1, 1}, {0, 61, 1, 3}, {61, 0, 3, 1}, {61, 61, 3, 3}});
    // Point (6, 1) of a 7 x 5 net: rows 3..6, columns 3, 4, 0, 1.
    CHECK(patchesUsing(7, 5, {6 * 5 + 1}) == std::vector<PatchRect>{{3, 0, 4, 2}, {3, 3, 4, 2}});
    // Point (2, 63): rows 63, 0, 1, 2 and columns 60..63.
    CHECK(patchesUsing(64, 64, {2 * 64 + 63}) == std::vector<PatchRect>{{0, 60, 3, 4}, {63, 60, 1, 4}});
}

TEST_CASE("edit region: on a 4 x 4 net every point is used by every patch", "[edit]") {
    for (int point = 0; point < 16; ++point) CHECK(patchesUsing(4, 4, {point}) == std::vector<PatchRect>{{0, 0, 4, 4}});
}

TEST_CASE("edit region: the rectangles cover each patch using a moved point exactly once", "[edit]") {
    for (const auto& [rows, cols] : std::vector<std::pair<int, int>>{{4, 4}, {5, 7}, {7, 5}, {9, 64}, {64, 64}}) {
        INFO(rows << " x " << cols);
        const ControlNet net = randomNet(rows, cols, 1);
        for (int point = 0; point < net.pointCount(); ++point) checkExactCover(net, {point});
        std::mt19937 rng(unsigned(rows * 1000 + cols));
        for (int trial = 0; trial < 200; ++trial) {
            std::vector<int> points(std::size_t(1 + trial % 20));
            for (int& p : points) p = int(rng() % unsigned(net.pointCount()));
            checkExactCover(net, points);
        }
    }
}

TEST_CASE("edit region: moved points are the ones that differ, counted up to one past the limit", "[edit]") {
    const ControlNet before = randomNet(7, 5, 3);
    ControlNet after = before;
    CHECK(movedPoints(before, after, 8).empty());
    after.setPoint(4, before.point(4) + glm::vec3(0.0f, 0.0f, 1e-6f));
    after.setPoint(0, before.point(30));
    after.setPoint(34, before.point(34) * 2.0f);
    CHECK(movedPoints(before, after, 8) == std::vector<int>{0, 4, 34});
    CHECK(movedPoints(before, after, 1) == std::vector<int>{0, 4});
    CHECK(movedPoints(before, after, 0) == std::vector<int>{0});
}

TEST_CASE("edit region: bitwise comparison counts vertices that differ in any bit", "[edit]") {
    CpuEvaluator cpu;
    cpu.evaluate(randomNet(5, 6, 2), 4);
    const SurfaceSamples a = cpu.samples();
    SurfaceSamples b = a;
    CHECK(bitwiseDifferentVertices(a, b) == 0);
    b.tangentsV[7].y = std::nextafter(b.tangentsV[7].y, 1e9f);
    REQUIRE(a.tangentsU[9].w == 0.0f);
    b.tangentsU[9].w = -0.0f;  // equal to +0 as a float, not as bits
    b.positions[a.positions.size() - 1].x += 1.0f;
    CHECK(bitwiseDifferentVertices(a, b) == 3);
    SurfaceSamples other = a;
    other.grid.level = 5;
    CHECK(bitwiseDifferentVertices(a, other) == std::numeric_limits<std::size_t>::max());
}
