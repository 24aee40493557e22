// The preset nets (engine/surface/net_presets.h), each judged by means of its
// own: the analytic torus and cylinder, the clamped ends and corners worked
// out here, the crease's tangents, and the independent evaluator of
// reference/nurbs_reference.h for every preset.
#include "engine/base/worst_error.h"
#include "engine/surface/control_net.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_evaluator.h"
#include "reference/nurbs_reference.h"
#include "tests/reference/nurbs_test_support.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

using namespace donut;

namespace {

constexpr int gridSteps = 8;  // a 9 x 9 grid of local parameters, ends included

double spanStart(const SplineDirection& d, int points, int span) {
    return breakpoints(d, points)[std::size_t(span)];
}

// Calls f(patch, u, v, sample) on every patch at a 9 x 9 grid of local parameters.
template <class F>
void forEachGridSample(const ControlNet& net, F f) {
    const NetBases bases(net);
    for (int pr = 0; pr < net.patchRows(); ++pr)
        for (int pc = 0; pc < net.patchCols(); ++pc)
            for (int i = 0; i <= gridSteps; ++i)
                for (int j = 0; j <= gridSteps; ++j) {
                    const double u = double(i) / gridSteps, v = double(j) / gridSteps;
                    f(PatchId{pr, pc}, u, v, evaluateNurbs(net, bases, PatchId{pr, pc}, u, v));
                }
}

// The worst difference, over the grid, between the engine's evaluation and the
// reference's of the same net (positions and local first derivatives), over
// the net's extent.
double worstReferenceDifference(const ControlNet& net) {
    const reference::NurbsNet ref = test::asReference(net);
    double worst = 0.0;
    forEachGridSample(net, [&](PatchId patch, double u, double v, const NurbsSample& s) {
        const int su = net.patchRowSpan(patch.row), sv = net.patchColSpan(patch.col);
        const reference::NurbsPoint p = reference::evaluateNurbsSpan(ref, su, sv, u, v);
        const double lu = test::spanLength(net.uDirection(), net.rows(), su);
        const double lv = test::spanLength(net.vDirection(), net.cols(), sv);
        worst = worseErrors({worst, glm::length(s.position - p.position), glm::length(s.du - lu * p.du),
                          glm::length(s.dv - lv * p.dv)});
    });
    return worst / net.extent();
}

double angleDegrees(glm::dvec3 a, glm::dvec3 b) {
    const double c = glm::dot(glm::normalize(a), glm::normalize(b));
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// The rational cubic Bezier of four homogeneous points at t (de Casteljau),
// for the clamped ends of the tube, whose circle is made of Bezier arcs.
glm::dvec3 rationalBezier(const ControlNet& net, const int (&index)[4], double t) {
    glm::dvec4 q[4];
    for (int k = 0; k < 4; ++k) {
        const double w = double(net.weight(index[k]));
        q[k] = glm::dvec4(w * glm::dvec3(net.point(index[k])), w);
    }
    for (int level = 3; level > 0; --level)
        for (int k = 0; k < level; ++k) q[k] = (1.0 - t) * q[k] + t * q[k + 1];
    return glm::dvec3(q[0]) / q[0].w;
}

// The named preset; the test stops if there is none.
ControlNet namedNet(std::string_view name) {
    std::optional<ControlNet> net = presetNet(name);
    INFO(fmt::format("preset {}", name));
    REQUIRE(net.has_value());
    return *std::move(net);
}

}  // namespace

TEST_CASE("presets: the registry: names unique, every preset builds, small, donut is the seed's default") {
    std::set<std::string> names;
    for (const NetPreset& preset : netPresets()) {
        INFO(preset.name);
        CHECK(names.insert(std::string(preset.name)).second);
        CHECK_FALSE(preset.summary.empty());
        const ControlNet net = preset.build();
        CHECK(net.rows() <= 16);
        CHECK(net.cols() <= 16);
        CHECK(net.patchCount() > 0);
        const std::optional<ControlNet> found = presetNet(preset.name);
        REQUIRE(found.has_value());
        CHECK(*found == net);
    }
    CHECK(names == std::set<std::string>{"donut", "torus", "tube", "sheet", "crease"});
    CHECK(netPresets().front().name == "donut");
    REQUIRE(presetNet("donut").has_value());
    CHECK(*presetNet("donut") == ControlNet::defaultDonut());
    CHECK(presetNet("donut")->uniformPeriodic());
    CHECK_FALSE(presetNet("Torus").has_value());
    CHECK_FALSE(presetNet("").has_value());
    CHECK(presetNames() == "donut, torus, tube, sheet, crease");
}

TEST_CASE("presets: every preset evaluates as the independent reference does") {
    for (const NetPreset& preset : netPresets()) {
        const double worst = worstReferenceDifference(preset.build());
        INFO(fmt::format("{}: worst engine - reference difference {:.3g} of the extent", preset.name, worst));
        CHECK(worst < 1e-12);
    }
}

TEST_CASE("presets: torus is the analytic torus R = 4, r = 2, oriented as the donut") {
    const ControlNet net = namedNet("torus");
    CHECK(net == exactTorus(4.0, 2.0));
    REQUIRE(net.rows() == 12);
    REQUIRE(net.cols() == 12);
    REQUIRE(net.patchRows() == 4);
    REQUIRE(net.patchCols() == 4);
    CHECK(net.patchRowSpan(0) == 0);  // span 0 non-empty: the first arc starts at t_0
    // The same size as the donut: control points within (+-6, +-6, +-2).
    CHECK(net.extent() == Approx(ControlNet::defaultDonut().extent()));

    const double R = 4.0, r = 2.0, scale = net.extent();
    double worstDistance = 0.0, worstNormal = 0.0, worstParameter = 0.0, leastTurn = 1e300;
    const reference::NurbsNet judge = reference::exactTorusReference(R, r);
    forEachGridSample(net, [&](PatchId patch, double u, double v, const NurbsSample& s) {
        const glm::dvec3 p = s.position;
        worstDistance = worseError(worstDistance, reference::torusDistance(p, R, r));
        // Outward: along p minus the nearest point of the tube's centre circle.
        const glm::dvec3 centre = R * glm::normalize(glm::dvec3(p.x, p.y, 0.0));
        worstNormal = worseError(worstNormal, angleDegrees(glm::cross(s.du, s.dv), p - centre));
        // Rows counter-clockwise about +z.
        leastTurn = std::min(leastTurn, glm::cross(p, s.du).z / (glm::length(p) * glm::length(s.du)));
        // The parametrization the reference's torus documents: u = 0 at +x,
        // a quarter turn per unit of u; v = 0 on the outer equator, rising.
        const double gu = spanStart(net.uDirection(), 12, net.patchRowSpan(patch.row)) + u;
        const double gv = spanStart(net.vDirection(), 12, net.patchColSpan(patch.col)) + v;
        worstParameter = worseError(worstParameter, glm::length(p - reference::evaluateNurbs(judge, gu, gv).position));
    });
    INFO(fmt::format("worst torus distance {:.3g} ({:.3g} of the extent), worst normal angle from outward {:.3g} deg, "
                     "worst difference from the reference torus at the same parameters {:.3g}, least turn {:.3g}",
                     worstDistance, worstDistance / scale, worstNormal, worstParameter, leastTurn));
    CHECK(worstDistance < 1e-6 * scale);
    CHECK(worstNormal < 1e-3);
    CHECK(worstParameter < 1e-6 * scale);
    CHECK(leastTurn > 0.0);

    CHECK_THROWS(exactTorus(2.0, 2.0));
    CHECK_THROWS(exactTorus(4.0, 0.0));
    CHECK_THROWS(exactTorus(std::nan(""), 1.0));
}

TEST_CASE("presets: tube is an open cylinder of radius 2, interpolating its end circles") {
    const ControlNet net = namedNet("tube");
    REQUIRE(net.uDirection().closure == Closure::periodic);
    REQUIRE(net.vDirection().closure == Closure::clamped);
    REQUIRE(net.patchRows() == 4);
    const double radius = 2.0, half = 4.0, scale = net.extent();
    double worstRadius = 0.0, worstNormal = 0.0, worstEnd = 0.0, lowest = 1e300, highest = -1e300;
    const int lastCol = net.patchCols() - 1;
    forEachGridSample(net, [&](PatchId patch, double u, double v, const NurbsSample& s) {
        const glm::dvec3 p = s.position;
        worstRadius = worseError(worstRadius, std::abs(std::hypot(p.x, p.y) - radius));
        worstNormal = worseError(worstNormal, angleDegrees(glm::cross(s.du, s.dv), glm::dvec3(p.x, p.y, 0.0)));
        lowest = std::min(lowest, p.z);
        highest = worseError(highest, p.z);
        // The clamped ends: the end columns' own curves (their arcs are Bezier
        // segments: every u breakpoint is triple).
        const bool first = patch.col == 0 && v == 0.0, last = patch.col == lastCol && v == 1.0;
        if (!first && !last) return;
        const int col = first ? 0 : net.cols() - 1, s0 = net.patchRowSpan(patch.row);
        const int index[4] = {net.index(s0, col), net.index(s0 + 1, col), net.index(s0 + 2, col),
                              net.index(s0 + 3, col)};
        const glm::dvec3 end = rationalBezier(net, index, u);
        worstEnd = worseErrors({worstEnd, glm::length(p - end), std::abs(p.z - (first ? -half : half)),
                             std::abs(std::hypot(end.x, end.y) - radius)});
    });
    INFO(fmt::format("worst radius error {:.3g}, worst end error {:.3g}, normal {:.3g} deg, z {:.9g} .. {:.9g}",
                     worstRadius, worstEnd, worstNormal, lowest, highest));
    CHECK(worstRadius < 1e-6 * scale);
    CHECK(worstEnd < 1e-6 * scale);
    CHECK(worstNormal < 1e-3);
    CHECK(lowest == Approx(-half).margin(1e-9));
    CHECK(highest == Approx(half).margin(1e-9));
}

TEST_CASE("presets: sheet interpolates its four corners, non-uniform knots, normal up") {
    const ControlNet net = namedNet("sheet");
    REQUIRE(net.uDirection().closure == Closure::clamped);
    REQUIRE(net.vDirection().closure == Closure::clamped);
    CHECK_FALSE(uniformlySpaced(net.uDirection(), net.rows()));
    CHECK_FALSE(uniformlySpaced(net.vDirection(), net.cols()));
    const int lastRow = net.patchRows() - 1, lastCol = net.patchCols() - 1;
    const struct {
        PatchId patch;
        double u, v;
        int row, col;
    } corners[] = {{{0, 0}, 0, 0, 0, 0},
                   {{0, lastCol}, 0, 1, 0, net.cols() - 1},
                   {{lastRow, 0}, 1, 0, net.rows() - 1, 0},
                   {{lastRow, lastCol}, 1, 1, net.rows() - 1, net.cols() - 1}};
    for (const auto& c : corners) {
        const glm::dvec3 p = evaluateNurbs(net, c.patch, c.u, c.v).position;
        INFO(fmt::format("corner ({}, {}): ({}, {}, {})", c.row, c.col, p.x, p.y, p.z));
        CHECK(glm::length(p - glm::dvec3(net.at(c.row, c.col))) < 1e-12 * net.extent());
    }
    double leastUp = 1.0;
    forEachGridSample(net, [&](PatchId, double, double, const NurbsSample& s) {
        leastUp = std::min(leastUp, glm::normalize(glm::cross(s.du, s.dv)).z);
    });
    CHECK(leastUp > 0.5);
}

TEST_CASE("presets: crease is C0 along its triple knot: position continuous, tangent across it jumps") {
    const ControlNet net = namedNet("crease");
    // Breakpoints 0, 1, 2, 2, 2, 3, 4: spans 2 and 3 are empty.
    REQUIRE(net.patchRows() == 4);
    REQUIRE(net.patchRowSpan(1) == 1);
    REQUIRE(net.patchRowSpan(2) == 4);
    const NetBases bases(net);
    const double scale = net.extent();
    double worstGap = 0.0, worstRidge = 0.0, leastCrease = 180.0, worstSmooth = 0.0;
    for (int pc = 0; pc < net.patchCols(); ++pc)
        for (int j = 0; j <= gridSteps; ++j) {
            const double v = double(j) / gridSteps;
            // Across the crease: the left span's end against the right span's start.
            const NurbsSample left = evaluateNurbs(net, bases, {1, pc}, 1.0, v);
            const NurbsSample right = evaluateNurbs(net, bases, {2, pc}, 0.0, v);
            worstGap = worseError(worstGap, glm::length(left.position - right.position));
            // On the ridge: row 4's points all have x = 0, z = 3.
            worstRidge = worseErrors({worstRidge, std::abs(left.position.x), std::abs(left.position.z - 3.0)});
            leastCrease = std::min(leastCrease, angleDegrees(left.du, right.du));
            // Across the simple knot 1 (C2): the same tangent direction.
            const NurbsSample before = evaluateNurbs(net, bases, {0, pc}, 1.0, v);
            const NurbsSample after = evaluateNurbs(net, bases, {1, pc}, 0.0, v);
            worstSmooth = worseError(worstSmooth, angleDegrees(before.du, after.du));
        }
    INFO(fmt::format("gap {:.3g}, off the ridge {:.3g}, least crease angle {:.4g} deg, worst angle at a simple "
                     "knot {:.3g} deg",
                     worstGap, worstRidge, leastCrease, worstSmooth));
    CHECK(worstGap < 1e-12 * scale);
    CHECK(worstRidge < 1e-6 * scale);
    CHECK(leastCrease > 60.0);
    CHECK(worstSmooth < 1e-6);
}
