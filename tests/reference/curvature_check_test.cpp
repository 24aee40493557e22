// `donut check --curvature`'s report (reference/curvature_checks.h) without a
// GPU: the reference's K and H judged by the analytic torus, Gauss-Bonnet by
// the torus, the default donut and a ball (0, 0 and 4 pi), and the pointwise
// checks fed with the engine's exact CPU curvature rounded to float (a stand-in
// for the analysis pass) pass, and fail when those values are broken; and the
// exports' per-vertex K and H (mesh_curvature.h) at a crease, face by face.
#include "engine/mesh/mesh_curvature.h"
#include "engine/mesh/net_mesh.h"
#include "engine/surface/curvature.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/nurbs_grid.h"
#include "engine/base/worst_error.h"
#include "reference/curvature_checks.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/reference/nurbs_test_support.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <vector>

using namespace donut;
using reference::CheckResult;

namespace {

using std::numbers::pi;

std::pair<int, double> owner(int line, int patches, int span) {
    const int patch = std::min(line / span, patches - 1);
    return {patch, double(line - patch * span) / double(span)};
}

// The engine's exact CPU curvature (nurbs_evaluator.h + curvature.h) in the
// analysis pass's layout and float: what a correct GPU reads back.
std::vector<glm::vec4> cpuCurvature(const ControlNet& net, int level) {
    const SurfaceGrid g = netGrid(net, level);
    const NetBases bases(net);
    std::vector<glm::vec4> out;
    for (int a = 0; a < g.ringCount(); ++a)
        for (int b = 0; b < g.tubeCount(); ++b) {
            const auto [r, lu] = owner(a, g.rows, g.span());
            const auto [c, lv] = owner(b, g.cols, g.span());
            const SurfaceCurvature k = surfaceCurvature(evaluateNurbs(net, bases, {r, c}, lu, lv));
            out.emplace_back(float(k.gaussian), float(k.mean), float(k.k1), k.singular ? 1.0f : 0.0f);
        }
    return out;
}

bool allPassed(const std::vector<CheckResult>& checks) {
    for (const CheckResult& c : checks) {
        INFO(c.name << ": " << c.summary);
        if (!c.passed) return false;
    }
    return true;
}

// A smooth closed ball: 8 periodic rows around +z, 6 clamped cols from the
// south pole to the north, the rings next to each pole in the pole's
// horizontal plane (so the tangent plane there is horizontal: G1, no cone).
ControlNet smoothBall() {
    const double radius[6] = {0.0, 0.6, 1.2, 1.1, 0.5, 0.0}, height[6] = {-1.0, -1.0, -0.4, 0.5, 1.1, 1.1};
    std::vector<glm::vec3> points;
    for (int r = 0; r < 8; ++r) {
        const double angle = 2.0 * pi * r / 8.0;
        for (int c = 0; c < 6; ++c)
            points.emplace_back(radius[c] * std::cos(angle), radius[c] * std::sin(angle), height[c]);
    }
    return ControlNet(8, 6, std::move(points), {Closure::periodic, {}}, {Closure::clamped, {}});
}

std::vector<ControlNet> presetsAndRandomNets() {
    std::vector<ControlNet> nets{ControlNet::defaultDonut()};
    for (const char* name : {"torus", "tube", "sheet", "crease"}) nets.push_back(*presetNet(name));
    unsigned seed = 3710;
    for (const NurbsKind kind : allNurbsKinds())
        if (seed++ % 3 == 0) nets.push_back(randomNurbsNet(kind, seed));
    return nets;
}

}  // namespace

TEST_CASE("curvature check: the reference's K and H on the exact torus are cos v / (r (R + r cos v)) and its H") {
    for (const auto [R, r] : {std::pair{4.0, 2.0}, std::pair{3.0, 1.0}, std::pair{10.0, 0.5}}) {
        const reference::NurbsNet torus = reference::exactTorusReference(R, r);
        double worstK = 0.0, worstH = 0.0;
        for (int i = 0; i <= 40; ++i)
            for (int j = 0; j <= 40; ++j) {
                const reference::NurbsPoint p = reference::evaluateNurbs(torus, 0.1 * i, 0.1 * j);
                // The tube angle from the point alone: its distance from the axis is R + r cos v.
                const double rho = std::hypot(p.position.x, p.position.y), cosV = (rho - R) / r;
                const double k = cosV / (r * rho), h = -(R + 2.0 * r * cosV) / (2.0 * r * rho);
                const reference::ReferenceCurvature c = reference::referenceCurvature(p);
                REQUIRE_FALSE(c.singular);
                worstK = worseError(worstK, std::abs(c.gaussian - k) * r * (R + r));
                worstH = worseError(worstH, std::abs(c.mean - h) * r);
            }
        INFO("R " << R << ", r " << r);
        CHECK(worstK <= 1e-12);
        CHECK(worstH <= 1e-12);
    }
}

TEST_CASE("curvature check: Gauss-Bonnet, the integral of K dA is 0 on the torus and the donut, 4 pi on a ball") {
    struct Case {
        ControlNet net;
        double expected;
    };
    for (const Case& c : {Case{exactTorus(4.0, 2.0), 0.0}, Case{ControlNet::defaultDonut(), 0.0},
                          Case{*presetNet("torus"), 0.0}, Case{smoothBall(), 4.0 * pi}}) {
        const reference::CurvatureIntegral k = reference::curvatureIntegral(test::asReference(c.net));
        const CheckResult check = reference::checkGaussBonnet(c.net);
        std::printf("%s\n", check.summary.c_str());
        INFO(check.summary);
        CHECK(check.passed);
        CHECK(std::abs(k.value - c.expected) <= k.tolerance + check.figure("crease_bound"));
        CHECK(check.figure("expected") == Approx(c.expected).margin(1e-15));
        // A tolerance that means something: far below the integral's scale.
        CHECK(check.figure("tolerance") <= 1e-5 * k.absolute);
    }
    // The quadrature itself: the torus's integral of |K| dA is that of |cos v| du dv, 8 pi.
    const reference::CurvatureIntegral torus = reference::curvatureIntegral(reference::exactTorusReference(4.0, 2.0));
    CHECK(std::abs(torus.absolute - 8.0 * pi) <= 1e-9);
    CHECK(std::abs(torus.value) <= 1e-9);
}

TEST_CASE("curvature check: an open surface's integral is reported and not judged, a ball off by 4 pi fails") {
    for (const char* name : {"tube", "sheet", "crease"}) {
        const CheckResult check = reference::checkGaussBonnet(*presetNet(name));
        INFO(check.summary);
        CHECK(check.passed);
        CHECK(check.summary.find("open surface, not judged") != std::string::npos);
    }
    // The torus judged as if it were a ball (chi 2) would be off by 4 pi: the
    // ball's figure is 4 pi, and the torus's 0 is not within its tolerance of it.
    const CheckResult ball = reference::checkGaussBonnet(smoothBall());
    const CheckResult torus = reference::checkGaussBonnet(*presetNet("torus"));
    CHECK(std::abs(torus.figure("integral") - ball.figure("expected")) > 1e3 * ball.figure("tolerance"));
}

TEST_CASE("curvature check: exact curvature in float passes on the donut, the presets and random nets") {
    for (const ControlNet& net : presetsAndRandomNets()) {
        const int level = 9;
        INFO(net.rows() << " x " << net.cols() << ", rational " << net.rational());
        const std::vector<CheckResult> checks = reference::checkCurvaturePointwise(net, level, cpuCurvature(net, level));
        REQUIRE(checks.size() == 2);
        CHECK(allPassed(checks));
        // Float rounding of values computed in double: far inside the bound.
        CHECK(checks[0].figure("max_relative_error") <= 1e-6);
        CHECK(checks[1].figure("max_relative_error") <= 1e-6);
    }
}

TEST_CASE("curvature check: broken values fail, naming where") {
    const ControlNet net = ControlNet::defaultDonut();
    const int level = 9;
    const std::vector<glm::vec4> good = cpuCurvature(net, level);
    const auto failsWith = [&](std::vector<glm::vec4> values, bool gaussian, bool mean) {
        const std::vector<CheckResult> checks = reference::checkCurvaturePointwise(net, level, values);
        CHECK(checks[0].passed == !gaussian);
        CHECK(checks[1].passed == !mean);
        return checks;
    };
    {
        // The sign of the largest |K| flipped: the check names its grid vertex's patch and (u, v).
        std::vector<glm::vec4> values = good;
        std::size_t at = 0;
        for (std::size_t i = 0; i < values.size(); ++i)
            if (std::abs(values[i].x) > std::abs(values[at].x)) at = i;
        values[at].x *= -1.0f;
        const SurfaceGrid g = netGrid(net, level);
        const auto [r, u] = owner(int(at) / g.tubeCount(), g.rows, g.span());
        const auto [c, v] = owner(int(at) % g.tubeCount(), g.cols, g.span());
        const auto checks = failsWith(values, true, false);
        CHECK(checks[0].figure("max_relative_error") ==
              Approx(2.0 * std::abs(good[at].x) / checks[0].figure("scale")).epsilon(1e-6));
        CHECK(checks[0].figure("worst_patch_row") == r);
        CHECK(checks[0].figure("worst_patch_col") == c);
        CHECK(checks[0].figure("worst_u") == Approx(u));
        CHECK(checks[0].figure("worst_v") == Approx(v));
    }
    {
        std::vector<glm::vec4> values = good;
        for (glm::vec4& v : values) v.y = -v.y;  // H on the other side's normal
        failsWith(values, false, true);
    }
    {
        std::vector<glm::vec4> values = good;
        for (glm::vec4& v : values) v.x *= 1.001f;  // 0.1% off
        failsWith(values, true, false);
    }
    failsWith(std::vector<glm::vec4>(good.size(), glm::vec4(0.0f)), true, true);  // a source that computes nothing
    {
        std::vector<glm::vec4> values = good;
        values[5].y = std::nanf("");
        failsWith(values, false, true);
    }
    {
        std::vector<glm::vec4> values = good;
        values[7].w = 1.0f;  // called singular where the donut is regular
        failsWith(values, true, true);
    }
    failsWith(std::vector<glm::vec4>(good.begin(), good.end() - 1), true, true);  // the wrong layout
}

TEST_CASE("curvature check: the report prints the three checks and exits by them") {
    const ControlNet net = *presetNet("torus");
    std::ostringstream table, json, broken;
    const reference::CurvatureSource exact = [](const ControlNet& n, int level) { return cpuCurvature(n, level); };
    CHECK(reference::runCurvatureCheck(net, 5, exact, false, table) == 0);
    for (const char* name : {"curvature.gaussian", "curvature.mean", "curvature.gauss_bonnet", "all checks passed"})
        CHECK(table.str().find(name) != std::string::npos);
    CHECK(reference::runCurvatureCheck(net, 5, exact, true, json) == 0);
    CHECK(json.str().find("\"max_relative_error\"") != std::string::npos);
    const reference::CurvatureSource flipped = [](const ControlNet& n, int level) {
        std::vector<glm::vec4> values = cpuCurvature(n, level);
        values[values.size() / 3].x *= -1.0f;
        return values;
    };
    CHECK(reference::runCurvatureCheck(net, 5, flipped, false, broken) == 1);
    CHECK(broken.str().find("FAILED: curvature.gaussian") != std::string::npos);
}

TEST_CASE("export curvature: every face corner of the crease has the reference's K and H on its own patch") {
    // The crease preset (u knots 0 1 2 2 2 3 4: C2 but for the triple knot at
    // 2, where the normal jumps and the faces before it get copies of their
    // own), its rows after the crease bent up so that the two sides' K and H
    // differ there (the preset is symmetric: they would be equal).
    ControlNet net = *presetNet("crease");
    const int creaseRow = net.rows() / 2;
    for (int r = creaseRow + 1; r < net.rows(); ++r)
        for (int c = 0; c < net.cols(); ++c)
            net.setPoint(net.index(r, c), net.at(r, c) + glm::vec3(0.0f, 0.0f, 0.3f * float((r - creaseRow) * (r - creaseRow))));
    const int level = 9, span = level - 1;
    SurfaceMesh mesh = buildNetMesh(net, evaluateNetGrid(net, level));
    addGridCurvature(mesh, net, netGrid(net, level));
    REQUIRE(mesh.gaussianCurvature.size() == mesh.positions.size());
    REQUIRE(mesh.meanCurvature.size() == mesh.positions.size());
    REQUIRE(mesh.positions.size() > netGrid(net, level).vertexCount());  // the crease's copies are there
    const reference::NurbsNet ref = test::asReference(net);
    const auto spans = [](const reference::NurbsDirection& d, int points) {
        const std::vector<double> t = reference::nurbsBreakpoints(d, points);
        std::vector<int> out;
        for (std::size_t k = 0; k + 1 < t.size(); ++k)
            if (t[k + 1] > t[k]) out.push_back(int(k));
        return out;
    };
    const std::vector<int> u = spans(ref.u, ref.rows), v = spans(ref.v, ref.cols);
    const int vCells = int(v.size()) * span;
    // Corner k of a quad as (da, db) in its cell, by buildSurfaceMesh's winding.
    const int front[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, back[4][2] = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    const auto& corners = mesh.orientation > 0 ? front : back;
    double largestK = 0.0, largestH = 0.0, worstK = 0.0, worstH = 0.0;
    for (std::size_t f = 0; f < mesh.quads.size(); ++f) {
        const int a = int(f) / vCells, b = int(f) % vCells, r = a / span, c = b / span;
        for (int k = 0; k < 4; ++k) {
            const reference::ReferenceCurvature exact = reference::referenceCurvature(reference::evaluateNurbsSpan(
                ref, u[std::size_t(r)], v[std::size_t(c)], double(a - r * span + corners[k][0]) / span,
                double(b - c * span + corners[k][1]) / span));
            const std::uint32_t vertex = mesh.quads[f][std::size_t(k)];
            largestK = worseError(largestK, std::abs(exact.gaussian));
            largestH = worseError(largestH, std::abs(exact.mean));
            worstK = worseError(worstK, std::abs(mesh.gaussianCurvature[vertex] - exact.gaussian));
            // H about the mesh's normals: t_u x t_v turned by its orientation.
            worstH = worseError(worstH, std::abs(mesh.meanCurvature[vertex] - mesh.orientation * exact.mean));
        }
    }
    CHECK(worstK <= 1e-6 * largestK);
    CHECK(worstH <= 1e-6 * largestH);
}
