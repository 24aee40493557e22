// The drawn grid's crease sides (engine/surface/crease_sides.h, issue 37
// item 4): on a C0 crease (an interior triple knot) each side of the ridge is
// drawn with its own patch's normal, judged by the independent reference's
// one-sided derivatives (reference/nurbs_reference.h: evaluateNurbsSpan, the
// span's own polynomial up to its end). The crease preset (bent) across u, its
// transpose across v, both bent so the two sides' curvatures differ; the
// crease sides' K and H are the reference's (curvature_checks.h's formulas)
// on the patch before.
#include "engine/surface/crease_sides.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "passes/analysis_pass.h"
#include "reference/curvature_checks.h"
#include "reference/nurbs_checks.h"
#include "reference/nurbs_reference.h"
#include "testing/reference_render.h"
#include "tests/gl/render_scene.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace donut;

namespace {

ControlNet transposedNet(const ControlNet& net) {
    std::vector<glm::vec3> points;
    for (int c = 0; c < net.cols(); ++c)
        for (int r = 0; r < net.rows(); ++r) points.push_back(net.at(r, c));
    return ControlNet(net.cols(), net.rows(), std::move(points), net.vDirection(), net.uDirection(), {});
}

// The crease preset bent so that its normals and curvatures change along the
// ridge (0.06 y^2) and across each cell, unlike on either side (0.05 x^2
// before the ridge at x = 0, -0.04 x^2 after): the sides differ in K and H,
// and a side value taken a cell off, or at the other end of the line, shows.
ControlNet bentCrease() {
    ControlNet net = *presetNet("crease");
    for (int i = 0; i < net.pointCount(); ++i) {
        const glm::vec3 p = net.point(i);
        const float across = p.x < 0.0f ? 0.05f : -0.04f;
        net.setPoint(i, p + glm::vec3(0.0f, 0.0f, 0.06f * p.y * p.y + across * p.x * p.x));
    }
    return net;
}

double degreesBetween(glm::dvec3 a, glm::dvec3 b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

struct BandErrors {
    int before = 0, after = 0;       // pixels judged in the cell before the ridge, after it
    double worstBefore = 0.0, worstAfter = 0.0;  // degrees off the reference's one-sided normal
};

// The `normals` view of `net` at N = 9 against the reference's normal of the
// hit's own span, at the pixels in the last cell before each crease line and
// the first after it (a fifth of a cell off the ridge, 2 pixels off the rim).
BandErrors creaseBands(const ControlNet& net, bool alongU) {
    test::RenderScene scene;
    scene.net = net;
    scene.level = 9;
    scene.camera = OrbitCamera::framing(surfaceBounds(net), 20.0f, 70.0f, 40.0f, 200.0f / 150.0f);
    SurfaceDrawParams params = scene.params(false);
    params.style.shading = SurfaceShading::normals;
    const Image image = scene.render(params);
    const ReferenceRenderer raycast(net, scene.config, nullptr);
    const reference::NurbsNet exact = reference::toNurbsNet(net);
    const CreaseSides sides = creaseSides(net, netGrid(net, scene.level));
    const auto creaseAfter = [&](int p) { return sides.firsts[std::size_t(alongU ? p : net.patchRows() + p)] >= 0; };
    const glm::dmat3 view(glm::mat3(scene.camera.view()));
    const double cell = 1.0 / (scene.level - 1);
    BandErrors e;
    for (int y = 2; y < scene.height - 2; ++y)
        for (int x = 2; x < scene.width - 2; ++x) {
            const auto shade = [&](int px, int py) {
                return raycast.shadePixel(scene.camera, {px + 0.5f, py + 0.5f}, scene.width, scene.height);
            };
            const auto s = shade(x, y);
            if (!s || !s->hit.refined || !shade(x + 2, y) || !shade(x - 2, y) || !shade(x, y + 2) || !shade(x, y - 2))
                continue;
            const int p = alongU ? s->hit.patch.row : s->hit.patch.col;
            const double t = alongU ? s->hit.u : s->hit.v;
            const bool before = creaseAfter(p) && t > 1.0 - cell && t < 1.0 - 0.2 * cell;
            const bool after = p > 0 && creaseAfter(p - 1) && t < cell && t > 0.2 * cell;
            if (!before && !after) continue;
            const reference::NurbsPoint r = reference::evaluateNurbsSpan(
                exact, net.patchRowSpan(s->hit.patch.row), net.patchColSpan(s->hit.patch.col), s->hit.u, s->hit.v);
            glm::dvec3 expected = view * glm::cross(r.du, r.dv);
            if (expected.z < 0.0) expected = -expected;  // an open surface is drawn facing the eye
            const std::uint8_t* c = image.pixel(x, y);
            const glm::dvec3 drawn = glm::dvec3(c[0], c[1], c[2]) / 255.0 * 2.0 - 1.0;
            const double off = degreesBetween(drawn, expected);
            if (before) {
                ++e.before;
                e.worstBefore = std::max(e.worstBefore, off);
            } else {
                ++e.after;
                e.worstAfter = std::max(e.worstAfter, off);
            }
        }
    return e;
}

}  // namespace

TEST_CASE("crease sides: each side of a C0 crease is drawn with its own patch's normal", "[crease]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    const ControlNet crease = bentCrease();
    for (const bool alongU : {true, false}) {
        const ControlNet net = alongU ? crease : transposedNet(crease);
        INFO((alongU ? "the bent crease (ridge across u)" : "its transpose (ridge across v)"));
        const BandErrors e = creaseBands(net, alongU);
        INFO(e.before << " pixels before the ridge, worst " << e.worstBefore << " degrees; " << e.after
                      << " after, worst " << e.worstAfter);
        CHECK(e.before > 50);  // measured 117 (u) and the transposed
        CHECK(e.after > 50);
        // Measured: 0.33 degrees both sides (the colour's 8 bits, the interpolated tangents);
        // the ridge vertex shared by both sides was 38 degrees off before it.
        CHECK(e.worstBefore < 4.0);
        CHECK(e.worstAfter < 4.0);
    }
}

TEST_CASE("crease sides: their K and H are the reference's on the patch before the crease", "[crease]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    const ControlNet net = bentCrease();
    const int level = 9;
    AnalysisPass pass(test::shaderDir());
    pass.evaluate(net, level);
    REQUIRE(pass.hasCreaseSides());
    const std::vector<glm::vec4> values = pass.readBackCreaseSides();
    // The preset's knots 0, 1, 2, 2, 2, 3, 4: the ridge after patch row 1, none across v.
    const CreaseSides sides = creaseSides(net, netGrid(net, level));
    REQUIRE(sides.firsts == std::vector<int>{-1, 0, -1, -1, -1, -1});
    const int span = level - 1;
    REQUIRE(values.size() == std::size_t(net.patchCols() * (span + 1)));
    const reference::NurbsNet exact = reference::toNurbsNet(net);
    double largestK = 0.0, largestH = 0.0, worstK = 0.0, worstH = 0.0, sidesApartH = 0.0;
    for (int c = 0; c < net.patchCols(); ++c)
        for (int j = 0; j <= span; ++j) {
            const glm::vec4 value = values[std::size_t(c * (span + 1) + j)];  // crease_sides.h's layout
            const auto at = [&](int row, double u) {
                return reference::referenceCurvature(
                    reference::evaluateNurbsSpan(exact, net.patchRowSpan(row), net.patchColSpan(c), u, double(j) / span));
            };
            const reference::ReferenceCurvature own = at(1, 1.0), next = at(2, 0.0);  // next: the grid's vertex there
            largestK = std::max(largestK, std::abs(own.gaussian));
            largestH = std::max(largestH, std::abs(own.mean));
            worstK = std::max(worstK, std::abs(double(value.x) - own.gaussian));
            worstH = std::max(worstH, std::abs(double(value.y) - own.mean));
            sidesApartH = std::max(sidesApartH, std::abs(next.mean - own.mean));
        }
    INFO("worst K " << worstK << " of " << largestK << ", H " << worstH << " of " << largestH
                    << "; the sides' H up to " << sidesApartH << " apart");
    CHECK(sidesApartH > 0.2 * largestH);  // the bend makes the sides differ (measured 0.66 of it)
    CHECK(worstK <= 1e-5 * largestK);
    CHECK(worstH <= 1e-5 * largestH);
}
