#include "engine/draw_level.h"
#include "engine/orbit_camera.h"

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <random>

using namespace donut;

namespace {

// A flat 4 x 4 net at x = col, y = row (z = 0): with the identity transform
// and a 2 x 2 viewport one world unit is one pixel (pixel = NDC * size / 2).
ControlNet unitGrid() {
    std::vector<glm::vec3> points;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) points.emplace_back(float(c), float(r), 0.0f);
    return ControlNet(4, 4, points);
}

}  // namespace

TEST_CASE("draw level: the longest net edge includes the edges that wrap around", "[draw_level]") {
    // Neighbours inside the grid are 1 apart; the closing edges (col 3 -> 0,
    // row 3 -> 0) are 3 long.
    CHECK(longestNetEdgePixels(unitGrid(), glm::mat4(1.0f), 2, 2) == Approx(3.0f));
    // Twice the viewport, twice the pixels.
    CHECK(longestNetEdgePixels(unitGrid(), glm::mat4(1.0f), 4, 4) == Approx(6.0f));
}

TEST_CASE("draw level: a net reaching behind the eye is not bounded", "[draw_level]") {
    const glm::mat4 projection = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f);
    // Looking down -z from z = 1.5: the grid at z = 0 lies in front...
    const glm::mat4 inFront = projection * glm::translate(glm::mat4(1.0f), glm::vec3(-1.5f, -1.5f, -5.0f));
    CHECK(std::isfinite(longestNetEdgePixels(unitGrid(), inFront, 800, 600)));
    // ...and with the eye inside the grid's plane half of it is behind.
    const glm::mat4 straddling = projection * glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0)) *
                                 glm::translate(glm::mat4(1.0f), glm::vec3(-1.5f, -1.5f, 0.0f));
    CHECK(std::isinf(longestNetEdgePixels(unitGrid(), straddling, 800, 600)));
}

TEST_CASE("draw level: the coarsest divisor of N - 1 that keeps edges within the target", "[draw_level]") {
    // 300 px patches at 8 px edges need 38 segments: of 256's divisors, 64
    // segments (stride 4) is the fewest that is enough.
    const DrawLevel at257 = chooseDrawLevel(257, 300.0f, 8.0f);
    CHECK(at257.stride == 4);
    CHECK(at257.drawn == 65);
    CHECK(at257.coarsened());
    // N = 33 has only 32 segments: drawn as evaluated.
    const DrawLevel at33 = chooseDrawLevel(33, 300.0f, 8.0f);
    CHECK(at33.stride == 1);
    CHECK(at33.drawn == 33);
    CHECK_FALSE(at33.coarsened());
    // 31 segments (prime): 1 or 31; a 20 px patch needs 3, so all 31 stay.
    CHECK(chooseDrawLevel(32, 20.0f, 8.0f).stride == 1);
    // A tiny patch needs one segment: N - 1 = 36 can go down to the corners.
    CHECK(chooseDrawLevel(37, 3.0f, 8.0f).drawn == 2);
    // 36 = 2 * 2 * 3 * 3, a 100 px patch needs 13 segments: 18 (stride 2).
    CHECK(chooseDrawLevel(37, 100.0f, 8.0f).drawn == 19);
    // Unbounded (behind the eye) or no target: everything is drawn.
    CHECK(chooseDrawLevel(257, INFINITY, 8.0f).stride == 1);
    CHECK(chooseDrawLevel(257, 300.0f, 0.0f).stride == 1);
}

TEST_CASE("draw level: every drawn grid is a sub-grid of the evaluated one", "[draw_level]") {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> pixels(0.0f, 2000.0f), edge(0.5f, 16.0f);
    for (int level = 2; level <= 300; ++level)
        for (int k = 0; k < 20; ++k) {
            const float patch = pixels(random), target = edge(random);
            const DrawLevel choice = chooseDrawLevel(level, patch, target);
            INFO("N " << level << " patch " << patch << " px, target " << target << " px");
            REQUIRE((level - 1) % choice.stride == 0);
            REQUIRE((choice.drawn - 1) * choice.stride == level - 1);
            // Enough segments, unless even every vertex is not enough.
            if (choice.coarsened()) REQUIRE(float(choice.drawn - 1) * target >= patch);
        }
}

TEST_CASE("draw level: the description says when the draw is coarser than the evaluation", "[draw_level]") {
    CHECK(describeDrawLevel(chooseDrawLevel(33, 300.0f, 8.0f)) == "N = 33");
    CHECK(describeDrawLevel(chooseDrawLevel(257, 300.0f, 8.0f)) == "N = 257, drawn at 65: finer than pixels");
}
