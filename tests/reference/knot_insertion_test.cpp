// Knot insertion (engine/surface/knot_insertion.h) leaves the surface as it
// was: judged by the independent reference evaluator at the same global
// parameters, before and after, on random nets of every kind.
#include "engine/base/worst_error.h"
#include "engine/base/error.h"
#include "engine/surface/knot_insertion.h"
#include "engine/surface/net_refine.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/reference/nurbs_test_support.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <random>

using namespace donut;
using Catch::Matchers::Contains;

namespace {

// The largest distance between the two nets' surfaces over a 17 x 17 grid of
// global parameters spanning the domain (clamped ends included).
double surfaceDistance(const ControlNet& a, const ControlNet& b) {
    const reference::NurbsNet ra = test::asReference(a), rb = test::asReference(b);
    const auto tu = breakpoints(a.uDirection(), a.rows()), tv = breakpoints(a.vDirection(), a.cols());
    double worst = 0.0;
    for (int i = 0; i <= 16; ++i)
        for (int j = 0; j <= 16; ++j) {
            const double u = tu.front() + (tu.back() - tu.front()) * i / 16.0;
            const double v = tv.front() + (tv.back() - tv.front()) * j / 16.0;
            worst = worseError(worst, glm::length(reference::evaluateNurbs(ra, u, v).position -
                                                reference::evaluateNurbs(rb, u, v).position));
        }
    return worst;
}

}  // namespace

TEST_CASE("knot insertion: the surface of every kind of net is unchanged, in u and in v, at any parameter") {
    std::mt19937 rng(51);
    int insertions = 0;
    unsigned seed = 500;
    for (const NurbsKind kind : allNurbsKinds())
        for (int trial = 0; trial < 2; ++trial) {
            const ControlNet net = randomNurbsNet(kind, seed++);
            for (const RefineDirection direction : {RefineDirection::rows, RefineDirection::cols}) {
                const bool rows = direction == RefineDirection::rows;
                const auto t = breakpoints(rows ? net.uDirection() : net.vDirection(), rows ? net.rows() : net.cols());
                std::uniform_real_distribution<double> inside(t.front(), t.back());
                // Random parameters, an existing knot, and (periodic) one a period away.
                std::vector<double> at{inside(rng), inside(rng), t[1]};
                if ((rows ? net.uDirection() : net.vDirection()).closure == Closure::periodic)
                    at.push_back(t.back() + 0.25 * (t[1] - t[0]));
                for (const double x : at) {
                    if (!knotInsertionRefusal(net, direction, x).empty()) continue;  // a knot already triple
                    const ControlNet inserted = insertKnot(net, direction, x);
                    INFO(fmt::format("{} x {} net, kind {}{}{}{}, a knot in {} at {}", net.rows(), net.cols(),
                                     int(kind.u), int(kind.v), kind.uniform, kind.rational, rows ? "u" : "v", x));
                    CHECK(inserted.rows() == net.rows() + (rows ? 1 : 0));
                    CHECK(inserted.cols() == net.cols() + (rows ? 0 : 1));
                    // Float rounding of the new points, about 1e-7 of the net's size.
                    CHECK(surfaceDistance(net, inserted) <= 1e-6 * net.extent());
                    ++insertions;
                }
            }
        }
    CHECK(insertions > 100);
}

TEST_CASE("knot insertion: a knot at the middle of every span of the donut is refineNet's doubling") {
    const ControlNet donut = ControlNet::defaultDonut();
    ControlNet inserted = donut;
    for (int s = 0; s < donut.rows(); ++s) inserted = insertKnot(inserted, RefineDirection::rows, s + 0.5);
    const ControlNet doubled = refineNet(donut, RefineDirection::rows);
    REQUIRE(inserted.rows() == doubled.rows());
    CHECK(inserted.uDirection().knots == std::vector<double>{0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4});
    CHECK(inserted.uniformPeriodic());
    for (int i = 0; i < doubled.pointCount(); ++i)
        CHECK(glm::length(glm::dvec3(inserted.point(i)) - glm::dvec3(doubled.point(i))) < 1e-6);
}

TEST_CASE("knot insertion: a refused insertion says what and why") {
    const ControlNet sheet = randomNurbsNet({Closure::clamped, Closure::clamped, true, false}, 7);
    const double end = double(spanCount(Closure::clamped, sheet.rows()));
    CHECK_THROWS_WITH(insertKnot(sheet, RefineDirection::rows, 0.0),
                      Contains("insert a knot in u: 0 is not inside the clamped domain (0, "));
    CHECK_THROWS_WITH(insertKnot(sheet, RefineDirection::rows, end + 1.0), Contains("is not inside the clamped domain"));
    CHECK_THROWS_WITH(insertKnot(sheet, RefineDirection::cols, std::nan("")), Contains("not a finite number"));
    std::vector<glm::vec3> points;
    for (int i = 0; i < 20; ++i) points.emplace_back(float(i % 4), float(i / 4), float(i % 3));
    const ControlNet crease(5, 4, points, {Closure::periodic, {0, 1, 1, 1, 2, 3}}, {});
    CHECK_THROWS_WITH(insertKnot(crease, RefineDirection::rows, 1.0),
                      Contains("a knot at 1: knot 1 (knots[1]) has multiplicity 4"));
    CHECK(knotInsertionRefusal(crease, RefineDirection::rows, 1.5).empty());
}
