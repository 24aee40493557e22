#include "engine/control_net.h"
#include "engine/error.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace donut;

TEST_CASE("control net: the default donut is the seed's 16 points", "[net]") {
    const ControlNet net = ControlNet::defaultDonut();
    REQUIRE(net.rows() == 4);
    REQUIRE(net.cols() == 4);
    int inner = 0, outer = 0;
    for (const auto& p : net.points()) {
        CHECK(std::abs(p.z) == 2.0f);
        CHECK(std::abs(p.x) == std::abs(p.y));
        if (std::abs(p.x) == 2.0f) ++inner;
        if (std::abs(p.x) == 6.0f) ++outer;
    }
    CHECK(inner == 8);
    CHECK(outer == 8);
    // All 16 distinct.
    for (int i = 0; i < 16; ++i)
        for (int j = i + 1; j < 16; ++j) CHECK(net.point(i) != net.point(j));
}

TEST_CASE("control net: connectivity wraps periodically", "[net]") {
    const ControlNet net = ControlNet::defaultDonut();
    const auto conn = net.connectivity();
    REQUIRE(conn.size() == 16u * 16u);
    // Patch (3, 2): point (i, j) is net[(3+i) % 4][(2+j) % 4].
    const int patch = 3 * 4 + 2;
    CHECK(conn[patch * 16 + 0 * 4 + 0] == 3 * 4 + 2);
    CHECK(conn[patch * 16 + 1 * 4 + 2] == 0 * 4 + 0);
    CHECK(conn[patch * 16 + 3 * 4 + 3] == 2 * 4 + 1);
}

TEST_CASE("control net: bad sizes and coordinates are refused", "[net]") {
    const auto pts = [](int n) { return std::vector<glm::vec3>(std::size_t(n), glm::vec3(1.0f)); };
    CHECK_THROWS_WITH(ControlNet(3, 4, pts(12)), Catch::Contains("rows = 3 is out of range"));
    CHECK_THROWS_WITH(ControlNet(4, 257, pts(4 * 257)), Catch::Contains("cols = 257 is out of range"));
    CHECK_THROWS_WITH(ControlNet(4, 4, pts(15)), Catch::Contains("expected rows x cols = 16 points, got 15"));
    auto bad = pts(16);
    bad[5].y = std::numeric_limits<float>::quiet_NaN();
    CHECK_THROWS_WITH(ControlNet(4, 4, bad), Catch::Contains("point 5 has a non-finite coordinate y"));
    ControlNet net = ControlNet::defaultDonut();
    const ControlNet before = net;
    CHECK_THROWS_AS(net.setPoint(16, glm::vec3(0.0f)), Error);
    CHECK_THROWS_AS(net.setPoint(2, glm::vec3(std::numeric_limits<float>::infinity())), Error);
    CHECK(net == before);
}

TEST_CASE("control net: any size from 4 to 256", "[net]") {
    CHECK_NOTHROW(ControlNet(4, 256, std::vector<glm::vec3>(4 * 256)));
    CHECK_NOTHROW(ControlNet(256, 256, std::vector<glm::vec3>(256 * 256)));
    CHECK_NOTHROW(ControlNet(7, 5, std::vector<glm::vec3>(35)));
}
