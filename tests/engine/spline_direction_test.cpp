// The net's directions and weights: what is accepted, what is refused and
// why (docs/nets.md), and what a net of each kind reports.
#include "engine/base/error.h"
#include "engine/surface/control_net.h"
#include "engine/surface/spline_direction.h"

#include <catch2/catch.hpp>

#include <string>

using namespace donut;
using Catch::Matchers::Contains;

namespace {

std::vector<glm::vec3> gridPoints(int rows, int cols) {
    std::vector<glm::vec3> points;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) points.emplace_back(float(r), float(c), float((r * c) % 3));
    return points;
}

std::string refusal(const SplineDirection& d, int points) { return checkDirection(d, points); }

}  // namespace

TEST_CASE("spline direction: knots that make a surface are accepted") {
    CHECK(refusal({Closure::periodic, {}}, 4).empty());
    CHECK(refusal({Closure::clamped, {}}, 4).empty());
    CHECK(refusal({Closure::periodic, {0, 1, 1, 1, 2, 3}}, 5).empty());  // a triple interior knot
    CHECK(refusal({Closure::clamped, {0, 2, 2, 2, 3}}, 7).empty());
    CHECK(refusal({Closure::periodic, {0, 0, 0, 1, 2}}, 4).empty());  // triple at the seam
}

TEST_CASE("spline direction: each refusal says what and why") {
    CHECK_THAT(refusal({Closure::clamped, {}}, 3), Contains("at least 4 points"));
    CHECK_THAT(refusal({Closure::periodic, {0, 1, 2}}, 4), Contains("has 3 knots") && Contains("needs 5"));
    CHECK_THAT(refusal({Closure::clamped, {0, 2, 1}}, 5), Contains("knots[2] = 1 is below knots[1] = 2"));
    CHECK_THAT(refusal({Closure::clamped, {0, std::nan(""), 1}}, 5), Contains("knots[1] is not a finite number"));
    CHECK_THAT(refusal({Closure::clamped, {0, 1, 2e12}}, 5), Contains("knots[2] = 2e+12 is beyond"));
    CHECK_THAT(refusal({Closure::periodic, {1, 1, 1, 1, 1}}, 4), Contains("domain is empty"));
    CHECK_THAT(refusal({Closure::clamped, {0, 0, 1}}, 5), Contains("a clamped end already has multiplicity 4"));
    CHECK_THAT(refusal({Closure::clamped, {0, 1, 1}}, 5), Contains("a clamped end already has multiplicity 4"));
    CHECK_THAT(refusal({Closure::periodic, {0, 1, 1, 1, 1, 2}}, 5),
               Contains("knot 1 (knots[1]) has multiplicity 4") && Contains("at most 3"));
    // Across the seam: t_0 and t_S are one knot, so 2 + 3 - 1 = 4.
    CHECK_THAT(refusal({Closure::periodic, {0, 0, 1, 2, 2, 2}}, 5), Contains("counted across the seam"));
}

TEST_CASE("spline direction: spans, their emptiness and uniform spacing") {
    CHECK(spanCount(Closure::periodic, 6) == 6);
    CHECK(spanCount(Closure::clamped, 6) == 3);
    CHECK(nonEmptySpans({Closure::periodic, {0, 1, 1, 1, 2, 3}}, 5) == std::vector<int>{0, 3, 4});
    CHECK(uniformlySpaced({Closure::periodic, {}}, 5));
    CHECK(uniformlySpaced({Closure::periodic, {2, 2.5, 3, 3.5, 4}}, 4));
    CHECK_FALSE(uniformlySpaced({Closure::periodic, {0, 1, 2, 3, 5}}, 4));
    CHECK_THROWS_WITH(spanBasis({Closure::periodic, {0, 1, 1, 1, 2, 3}}, 5, 1), Contains("span 1 is empty"));
}

TEST_CASE("control net: the shape of a net of each kind") {
    const ControlNet seed = ControlNet::defaultDonut();
    CHECK(seed.uniformPeriodic());
    CHECK(seed.patchRows() == 4);

    const ControlNet sheet(5, 6, gridPoints(5, 6), {Closure::clamped, {}}, {Closure::clamped, {}});
    CHECK(sheet.patchRows() == 2);
    CHECK(sheet.patchCols() == 3);
    CHECK(sheet.patchCount() == 6);
    CHECK(sheet.connectivity().size() == 6 * 16);
    CHECK_FALSE(sheet.uniformPeriodic());

    const ControlNet crease(5, 4, gridPoints(5, 4), {Closure::periodic, {0, 1, 1, 1, 2, 3}}, {});
    CHECK(crease.patchRows() == 3);
    CHECK(crease.patchRowSpan(1) == 3);
    CHECK_FALSE(crease.uniformPeriodic());
}

TEST_CASE("control net: weights are checked, all 1 is the non-rational net, a refused weight changes nothing") {
    CHECK_FALSE(ControlNet(4, 4, gridPoints(4, 4), {}, {}, std::vector<float>(16, 1.0f)).rational());
    std::vector<float> weights(16, 1.0f);
    weights[5] = 2.0f;
    ControlNet net(4, 4, gridPoints(4, 4), {}, {}, weights);
    CHECK(net.rational());
    CHECK(net.weight(5) == 2.0f);
    CHECK_FALSE(net.uniformPeriodic());

    weights[5] = 0.0f;
    CHECK_THROWS_WITH(ControlNet(4, 4, gridPoints(4, 4), {}, {}, weights),
                      Contains("weights: point 5 (row 1, col 1): w = 0 is not positive"));
    weights[5] = 2e4f;
    CHECK_THROWS_WITH(ControlNet(4, 4, gridPoints(4, 4), {}, {}, weights), Contains("a ratio of 2e+04: at most 10000"));
    CHECK_THROWS_WITH(ControlNet(4, 4, gridPoints(4, 4), {}, {}, std::vector<float>(15, 1.0f)),
                      Contains("expected one per point, 16, got 15"));
    CHECK_THROWS_WITH(ControlNet(4, 4, gridPoints(4, 4), {Closure::periodic, {0, 2, 1, 3, 4}}, {}),
                      Contains("u (along the rows): knots[2] = 1 is below"));

    const ControlNet before = net;
    CHECK_THROWS_WITH(net.setWeight(3, -1.0f), Contains("weight of point 3 (row 0, col 3): w = -1 is not positive"));
    CHECK_THROWS_WITH(net.setWeight(3, std::nanf("")), Contains("not a finite number"));
    CHECK_THROWS_WITH(net.setWeight(3, 1e-5f), Contains("cannot be 1e-05") && Contains("at most 10000"));
    CHECK(net == before);
    net.setWeight(5, 1.0f);
    CHECK_FALSE(net.rational());  // back to all 1
}

TEST_CASE("spline direction: patches lie in the knot domain by their knot lengths") {
    // Clamped, 6 points: 3 spans over 0, 1, 1, 4 (the middle one empty) -> two patches, of lengths 1 and 3.
    const std::vector<double> f = patchDomainFractions({Closure::clamped, {0, 1, 1, 4}}, 6);
    REQUIRE(f.size() == 3);
    CHECK(f[0] == 0.0);
    CHECK(f[1] == 0.25);
    CHECK(f[2] == 1.0);
    // Uniform periodic, 4 points: 4 equal patches.
    CHECK(patchDomainFractions({Closure::periodic, {}}, 4) == std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0});
}
