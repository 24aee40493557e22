// integrateNurbs against closed forms (a torus, an open cylinder, a sphere, a
// flat sheet: nets built here in double, with non-uniform knots where the
// span lengths matter) and against the seed's own quadrature, and
// checkNurbsConvergence on the presets, passing for a correct evaluation and
// failing for a biased one or one that ignores the level.
#include "engine/mesh/net_mesh.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "reference/bspline_reference.h"
#include "reference/nurbs_checks.h"
#include "testing/sample_nets.h"
#include "tests/reference/nurbs_test_support.h"
#include "tests/reference/reference_test_support.h"
#include "tests/reference/mesh_judge.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>

using namespace donut;
using namespace donut::reference;

namespace {

using std::numbers::pi;

// A quarter circle as a rational quadratic (start, start + end, end; weights
// 1, sqrt 2 / 2, 1) raised to degree 3 (The NURBS Book, 5.5): the homogeneous
// points Q0, (Q0 + 2 Q1) / 3, (2 Q1 + Q2) / 3, Q2.
struct WeightedPoint {
    glm::dvec2 p;
    double w;
};
std::array<WeightedPoint, 4> quarterArc(glm::dvec2 start, glm::dvec2 end) {
    const double w = std::sqrt(0.5);
    const glm::dvec3 q0(start, 1.0), q1(w * (start + end), w), q2(end, 1.0);
    std::array<WeightedPoint, 4> out{};
    const glm::dvec3 homogeneous[4] = {q0, (q0 + 2.0 * q1) / 3.0, (2.0 * q1 + q2) / 3.0, q2};
    for (int i = 0; i < 4; ++i) out[std::size_t(i)] = {glm::dvec2(homogeneous[i]) / homogeneous[i].z, homogeneous[i].z};
    return out;
}

// `quarters` consecutive quarter arcs of the unit circle counter-clockwise from
// angle `first` quarter turns; shared ends once. 4 quarters: 12 points
// (periodic, the last arc ends on point 0); fewer: 3 quarters + 1 points.
std::vector<WeightedPoint> arcs(int first, int quarters) {
    const glm::dvec2 axis[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    std::vector<WeightedPoint> out;
    for (int k = first; k < first + quarters; ++k) {
        const auto arc = quarterArc(axis[(k % 4 + 4) % 4], axis[((k + 1) % 4 + 4) % 4]);
        out.insert(out.end(), arc.begin(), arc.end() - 1);
    }
    if (quarters < 4) out.push_back({axis[((first + quarters) % 4 + 4) % 4], 1.0});
    return out;
}

// Breakpoints of `quarters` arcs, each a triple knot.
std::vector<double> arcKnots(int quarters) {
    std::vector<double> t = {0.0};
    for (int k = 1; k < quarters; ++k) t.insert(t.end(), 3, double(k));
    t.insert(t.end(), 3, double(quarters));  // periodic: the seam's multiplicity 3
    if (quarters < 4) t.resize(t.size() - 2);  // clamped: the end once
    return t;
}

// A surface of revolution about +z: the profile (distance from the axis, z)
// swept by the full rational circle in u.
NurbsNet revolve(const std::vector<WeightedPoint>& profile, NurbsDirection along) {
    NurbsNet net;
    const std::vector<WeightedPoint> circle = arcs(0, 4);
    net.rows = int(circle.size());
    net.cols = int(profile.size());
    for (const WeightedPoint& around : circle)
        for (const WeightedPoint& q : profile) {
            net.points.emplace_back(q.p.x * around.p.x, q.p.x * around.p.y, q.p.y);
            net.weights.push_back(around.w * q.w);
        }
    net.u = {true, arcKnots(4)};
    net.v = std::move(along);
    return net;
}

double relative(double value, double exact) { return std::abs(value - exact) / exact; }

}  // namespace

TEST_CASE("integrateNurbs: an exact torus has area 4 pi^2 R r and volume 2 pi^2 R r^2", "[checks][nurbs][integrals]") {
    for (const auto& [R, r] : {std::pair{4.0, 2.0}, std::pair{3.0, 0.5}}) {
        // The tube's circle about (R, 0) in the (distance, z) plane, revolved.
        std::vector<WeightedPoint> tube = arcs(0, 4);
        for (auto& q : tube) q.p = glm::dvec2(R, 0.0) + r * q.p;
        const SurfaceIntegrals i = integrateNurbs(revolve(tube, {true, arcKnots(4)}));
        CAPTURE(R, r, i.area, i.volume);
        CHECK(relative(i.area, 4.0 * pi * pi * R * r) < 1e-12);
        CHECK(relative(i.volume, 2.0 * pi * pi * R * r * r) < 1e-12);
        const SurfaceIntegrals j = integrateNurbs(exactTorusReference(R, r));  // the reference's own torus
        CHECK(relative(j.area, 4.0 * pi * pi * R * r) < 1e-12);
        CHECK(relative(j.volume, 2.0 * pi * pi * R * r * r) < 1e-12);
    }
    // The preset stores its points and weights in float: within their rounding (1.1e-8 seen).
    const SurfaceIntegrals preset = integrateNurbs(*presetNet("torus"));
    CAPTURE(preset.area, preset.volume);
    CHECK(relative(preset.area, 32.0 * pi * pi) < 1e-7);
    CHECK(relative(preset.volume, 32.0 * pi * pi) < 1e-7);
}

TEST_CASE("integrateNurbs: an open cylinder has area 2 pi r L, a sphere 4 pi r^2 and 4/3 pi r^3",
          "[checks][nurbs][integrals]") {
    // Along +z, clamped, uneven knots and uneven heights (z monotone in v):
    // each span's length scales its share.
    const double r = 1.5, bottom = -1.0, top = 3.0;
    std::vector<WeightedPoint> line;
    for (const double z : {bottom, -0.6, 0.1, 1.9, 2.2, top}) line.push_back({{r, z}, 1.0});
    const SurfaceIntegrals cylinder = integrateNurbs(revolve(line, {false, {0.0, 0.25, 2.0, 2.5}}));
    CAPTURE(cylinder.area);
    CHECK(relative(cylinder.area, 2.0 * pi * r * (top - bottom)) < 1e-12);
    // The tube preset, radius 2 and length 8, in float.
    CHECK(relative(integrateNurbs(*presetNet("tube")).area, 2.0 * pi * 2.0 * 8.0) < 1e-7);

    // The meridian from the south pole to the north: two quarter arcs.
    std::vector<WeightedPoint> meridian = arcs(-1, 2);
    for (auto& q : meridian) q.p *= r;
    const SurfaceIntegrals sphere = integrateNurbs(revolve(meridian, {false, arcKnots(2)}));
    CAPTURE(sphere.area, sphere.volume);
    CHECK(relative(sphere.area, 4.0 * pi * r * r) < 1e-12);
    CHECK(relative(sphere.volume, 4.0 / 3.0 * pi * r * r * r) < 1e-12);
}

TEST_CASE("integrateNurbs: a flat sheet's area is its rectangle's, whatever its knots and inner points",
          "[checks][nurbs][integrals]") {
    // 7 x 6 points in z = 0 over [-3, 5] x [1, 4]: the boundary rows on the
    // rectangle's edges, the inner points moved about (no fold).
    NurbsNet sheet;
    sheet.rows = 7;
    sheet.cols = 6;
    sheet.u = {false, {0.0, 0.5, 0.5, 2.0, 3.0}};  // a double knot and uneven spans
    sheet.v = {false, {0.0, 3.0, 3.5, 4.0}};
    for (int a = 0; a < sheet.rows; ++a)
        for (int b = 0; b < sheet.cols; ++b) {
            const bool inner = a > 0 && a < sheet.rows - 1 && b > 0 && b < sheet.cols - 1;
            const double x = -3.0 + 8.0 * a / 6.0 + (inner ? 0.3 * std::sin(3.0 * a + b) : 0.0);
            const double y = 1.0 + 3.0 * b / 5.0 + (inner ? 0.15 * std::cos(a - 2.0 * b) : 0.0);
            sheet.points.emplace_back(x, y, 0.0);
            sheet.weights.push_back(inner ? 1.0 + 0.5 * std::sin(double(a * b)) : 1.0);  // rational too
        }
    const SurfaceIntegrals i = integrateNurbs(sheet);
    CAPTURE(i.area);
    CHECK(relative(i.area, 8.0 * 3.0) < 1e-12);
    CHECK(integrateNurbs(*presetNet("sheet")).volume == 0.0);  // open: no volume
}

// Smooth nets (a tangled one folds, where |t_u x t_v| has kinks neither
// quadrature resolves to 1e-9).
TEST_CASE("integrateNurbs agrees with the seed's quadrature on uniform periodic nets", "[checks][nurbs][integrals]") {
    for (const ControlNet& net : {ControlNet::defaultDonut(), test::randomNet(6, 5, 71), test::randomNet(5, 7, 72, true), wobblyTorus(7, 6)}) {
        const SurfaceIntegrals seed = integrate(net), general = integrateNurbs(net);
        CAPTURE(net.rows(), net.cols(), seed.area, general.area, seed.volume, general.volume);
        CHECK(relative(general.area, seed.area) < 1e-12);
        CHECK(relative(general.volume, seed.volume) < 1e-12);
        CHECK(general.orientation == seed.orientation);
    }
}

TEST_CASE("nurbs convergence: area (and volume where closed) converge at second order on every preset and a ball",
          "[checks][nurbs][convergence]") {
    for (const char* name : {"torus", "tube", "sheet", "crease", "ball"}) {
        const ControlNet net = std::string(name) == "ball" ? test::ballNet(false) : *presetNet(name);
        const Convergence c = checkNurbsConvergence(net, test::exactGridSource);
        INFO(name << ": " << c.check.summary);
        CHECK(c.check.passed);
        CHECK(c.closed == closedSurface(net));
        REQUIRE(c.rows.size() == 5);
        for (std::size_t k = 1; k < c.rows.size(); ++k) {
            CHECK(c.rows[k].areaError < c.rows[k - 1].areaError);  // monotone, not only the last pair
            if (c.closed) CHECK(c.rows[k].volumeError < c.rows[k - 1].volumeError);
        }
        CHECK(c.check.figure("area_order") == Approx(2.0).margin(0.25));
        if (c.closed) CHECK(c.check.figure("volume_order") == Approx(2.0).margin(0.25));
        else CHECK(c.exact.volume == 0.0);
    }
}

TEST_CASE("nurbs convergence: a constant bias or a source stuck at one level fails", "[checks][nurbs][convergence][broken]") {
    const SampleSource scaled = [](const ControlNet& net, int level) {
        SurfaceSamples s = evaluateNetGrid(net, level);
        for (auto& p : s.positions) p = glm::vec4(glm::vec3(p) * 1.002f, 1.0f);
        return s;
    };
    const SampleSource stuck = [](const ControlNet& net, int) { return evaluateNetGrid(net, 9); };
    for (const char* name : {"torus", "tube", "crease"})
        for (const SampleSource& source : {scaled, stuck}) {
            const Convergence c = checkNurbsConvergence(*presetNet(name), source);
            INFO(name << ": " << c.check.summary);
            CHECK_FALSE(c.check.passed);
        }
}
