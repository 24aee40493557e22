// "Refine all" on every kind of net (engine/surface/net_refine.h): the
// refined surface is the coarse one, judged by the independent reference
// evaluator at the same global parameters; the knots are the old ones and
// every span's midpoint; and the tracked index of each old point is where
// the insertion kept its copy.
#include "engine/surface/control_net.h"
#include "engine/surface/knot_insertion.h"
#include "engine/surface/net_refine.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/reference/nurbs_test_support.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <optional>
#include <random>
#include <string>
#include <vector>

using namespace donut;

namespace {

const char* describe(const NurbsKind& k) {
    static std::string text;
    text = fmt::format("u {} v {} {} {}", k.u == Closure::periodic ? "periodic" : "clamped",
                       k.v == Closure::periodic ? "periodic" : "clamped", k.uniform ? "uniform" : "non-uniform",
                       k.rational ? "rational" : "non-rational");
    return text.c_str();
}

// The largest distance between the two nets' surfaces at random global
// parameters of the coarse net's domain, by the reference evaluator; the
// fine net's parameters are `scale` times the coarse one's (the seed's
// closed form doubles the uniform knots of the refined direction).
double largestDifference(const ControlNet& coarse, const ControlNet& fine, glm::dvec2 scale) {
    const auto a = test::asReference(coarse), b = test::asReference(fine);
    const auto tu = reference::nurbsBreakpoints(a.u, a.rows), tv = reference::nurbsBreakpoints(a.v, a.cols);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(tu.front(), tu.back()), v(tv.front(), tv.back());
    double largest = 0.0;
    for (int k = 0; k < 400; ++k) {
        const double pu = u(random), pv = v(random);
        largest = std::max(largest, glm::length(reference::evaluateNurbs(a, pu, pv).position -
                                                reference::evaluateNurbs(b, scale.x * pu, scale.y * pv).position));
    }
    return largest;
}

// Line k of a net along `direction`: row k (rows) or column k (cols).
std::vector<glm::vec3> line(const ControlNet& net, RefineDirection direction, int k) {
    std::vector<glm::vec3> result;
    const bool rows = direction == RefineDirection::rows;
    for (int j = 0; j < (rows ? net.cols() : net.rows()); ++j) result.push_back(rows ? net.at(k, j) : net.at(j, k));
    return result;
}

bool sameLine(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b, double tolerance) {
    for (std::size_t j = 0; j < a.size(); ++j)
        if (glm::length(a[j] - b[j]) > tolerance) return false;
    return true;
}

}  // namespace

TEST_CASE("refine all: every kind of net keeps its surface, by the reference, and gains every span's midpoint",
          "[refine][nurbs]") {
    unsigned seed = 100;
    for (const NurbsKind& kind : allNurbsKinds()) {
        const ControlNet net = randomNurbsNet(kind, seed++);
        for (RefineDirection direction : {RefineDirection::rows, RefineDirection::cols}) {
            INFO(describe(kind) << ", " << toString(direction));
            const bool rows = direction == RefineDirection::rows;
            const SplineDirection& d = rows ? net.uDirection() : net.vDirection();
            const int n = rows ? net.rows() : net.cols();
            const std::vector<double> t = breakpoints(d, n);
            REQUIRE(refinementRefusal(net, direction).empty());
            const ControlNet fine = refineNet(net, direction);
            const std::vector<int> spans = nonEmptySpans(d, n);
            REQUIRE((rows ? fine.rows() : fine.cols()) == n + int(spans.size()));
            // The old knots and every span's midpoint; the seed's kind (uniform
            // knots, no knots stored) counts them 0, 1, 2, ...: twice the old ones.
            const double scale = net.uniformPeriodic() ? 2.0 : 1.0;
            std::vector<double> expected;
            for (double k : t) expected.push_back(scale * k);
            for (int s : spans) expected.push_back(scale * 0.5 * (t[std::size_t(s)] + t[std::size_t(s + 1)]));
            std::sort(expected.begin(), expected.end());
            // Equal up to the rounding of a periodic parameter's wrap into the domain.
            const std::vector<double> got = breakpoints(rows ? fine.uDirection() : fine.vDirection(), n + int(spans.size()));
            REQUIRE(got.size() == expected.size());
            for (std::size_t k = 0; k < got.size(); ++k) CHECK(got[k] == Approx(expected[k]).epsilon(1e-12).margin(1e-12));
            CHECK(largestDifference(net, fine, rows ? glm::dvec2(scale, 1.0) : glm::dvec2(1.0, scale)) < 1e-5 * net.extent());
            CHECK(refinementDifference(net, fine, direction) < 1e-5 * net.extent());
        }
    }
}

TEST_CASE("refine all: the seed's kind keeps its closed form (doubling), bit for bit", "[refine][nurbs]") {
    const ControlNet donut = ControlNet::defaultDonut();
    for (RefineDirection direction : {RefineDirection::rows, RefineDirection::cols}) {
        const TrackedNet tracked = refineNetTracked(donut, direction);
        CHECK(tracked.net == refineNet(donut, direction));
        CHECK(tracked.newIndex == std::vector<int>{7, 1, 3, 5});  // 2k - 1 mod 8
        CHECK(tracked.net.uniformPeriodic());
    }
}

TEST_CASE("knot insertion tracked: each old point kept by the insertion is where newIndex says", "[refine][nurbs]") {
    unsigned seed = 300;
    for (const NurbsKind& kind : allNurbsKinds()) {
        const ControlNet net = randomNurbsNet(kind, seed++);
        for (RefineDirection direction : {RefineDirection::rows, RefineDirection::cols}) {
            const bool rows = direction == RefineDirection::rows;
            const SplineDirection& d = rows ? net.uDirection() : net.vDirection();
            const int n = rows ? net.rows() : net.cols();
            const std::vector<double> t = breakpoints(d, n);
            // A parameter in every non-empty span, the last one's end region too.
            for (int s : nonEmptySpans(d, n)) {
                const double at = t[std::size_t(s)] + 0.37 * (t[std::size_t(s + 1)] - t[std::size_t(s)]);
                INFO(describe(kind) << ", " << toString(direction) << ", knot at " << at << " (span " << s << ")");
                const TrackedNet tracked = insertKnotTracked(net, direction, at);
                REQUIRE(tracked.net == insertKnot(net, direction, at));
                REQUIRE(tracked.newIndex.size() == std::size_t(n));
                const double tolerance = 1e-6 * net.extent();
                int kept = 0;
                std::vector<int> used;
                for (int k = 0; k < n; ++k) {
                    const auto old = line(net, direction, k);
                    std::optional<int> copy;
                    for (int j = 0; j <= n; ++j)
                        if (sameLine(old, line(tracked.net, direction, j), tolerance)) copy = j;
                    if (copy) {
                        ++kept;
                        CHECK(tracked.newIndex[std::size_t(k)] == *copy);
                    }
                    used.push_back(tracked.newIndex[std::size_t(k)]);
                }
                // Boehm's rule for a cubic: two old points give way to three new ones.
                CHECK(kept == n - 2);
                std::sort(used.begin(), used.end());
                CHECK(std::adjacent_find(used.begin(), used.end()) == used.end());  // no two old points on one
                CHECK(used.front() >= 0);
                CHECK(used.back() <= n);
            }
        }
    }
}
