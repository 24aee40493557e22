// The editor's analysis views (issue 37): V / Shift+V step the shading
// through the modes a person chooses, the HUD's line names the mode and what
// it shows, a typed colour range is refused unless low < high, and the probe
// gives the exact torus's curvature, judged by the torus's own formulas from
// the probed position alone (K = cos v / (r (R + r cos v)), the principal
// directions along the meridian and the parallel), under the pointer and at
// the active point; "singular" at a pinched torus's cone point. The gamepad's
// LB+RB+A / LB+RB+Back step the shading too. Pure.
#include "tests/editor/editor_test_support.h"

#include "editor/core/analysis_view.h"
#include "editor/core/surface_probe.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/surface/net_presets.h"
#include "testing/sample_nets.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

using namespace donut;
using namespace donut::editor;
using namespace donut::editor::test;

namespace {

constexpr double R = 4.0, r = 1.5;  // the test torus's radii

// The torus about +z with radii R, r at a point on it, from the point alone.
struct TorusTruth {
    double K, H, k1, k2;
    glm::dvec3 normal, direction1, direction2;  // outward; along k1, k2
};

TorusTruth torusAt(const glm::dvec3& p) {
    const double rho = std::hypot(p.x, p.y), cosV = (rho - R) / r;
    const glm::dvec3 normal(cosV * p.x / rho, cosV * p.y / rho, p.z / r);
    const glm::dvec3 parallel(-p.y / rho, p.x / rho, 0.0);
    const glm::dvec3 meridian = glm::cross(normal, parallel);
    // Normal curvatures about the outward normal: both circles bend away from it where convex.
    const double kMeridian = -1.0 / r, kParallel = -cosV / rho;
    TorusTruth t{cosV / (r * rho), -(R + 2.0 * r * cosV) / (2.0 * r * rho), 0, 0, normal, {}, {}};
    const bool parallelLarger = kParallel > kMeridian;
    t.k1 = parallelLarger ? kParallel : kMeridian;
    t.k2 = parallelLarger ? kMeridian : kParallel;
    t.direction1 = parallelLarger ? parallel : meridian;
    t.direction2 = parallelLarger ? meridian : parallel;
    return t;
}

// The probe against the torus's truth at the probed point.
void requireTorusCurvature(const SurfaceProbe& probe) {
    const glm::dvec3 p = probe.position;
    INFO("patch (" << probe.patch.row << ", " << probe.patch.col << ") u " << probe.u << " v " << probe.v);
    // The probed point is on the torus (the net's points are floats: 1e-6).
    REQUIRE(std::abs(std::hypot(std::hypot(p.x, p.y) - R, p.z) - r) <= 1e-6);
    const TorusTruth t = torusAt(p);
    const SurfaceCurvature& c = probe.curvature;
    REQUIRE_FALSE(c.singular);
    const double scale = 1.0 / r, tolerance = 1e-5;  // the largest |k|
    CHECK(std::abs(c.gaussian - t.K) <= tolerance * scale * scale);
    CHECK(std::abs(c.mean - t.H) <= tolerance * scale);
    CHECK(std::abs(c.k1 - t.k1) <= tolerance * scale);
    CHECK(std::abs(c.k2 - t.k2) <= tolerance * scale);
    CHECK(std::abs(std::abs(c.radius1) - 1.0 / std::abs(t.k1)) <= 1e-4 / std::abs(t.k1));
    CHECK(std::abs(std::abs(c.radius2) - 1.0 / std::abs(t.k2)) <= 1e-4 / std::abs(t.k2));
    CHECK(glm::dot(c.normal, t.normal) >= 1.0 - 1e-7);  // within 5e-4 rad: float points
    // A principal direction has no sense: either way along the line.
    CHECK(std::abs(glm::dot(c.direction1, t.direction1)) >= 1.0 - 1e-6);
    CHECK(std::abs(glm::dot(c.direction2, t.direction2)) >= 1.0 - 1e-6);
    CHECK(glm::dot(glm::cross(c.direction1, c.direction2), c.normal) >= 1.0 - 1e-9);  // right-handed
}

// The same torus mirrored in x: the same surface, its t_u x t_v pointing in.
ControlNet mirrored(ControlNet net) {
    for (int i = 0; i < net.pointCount(); ++i) {
        glm::vec3 p = net.point(i);
        p.x = -p.x;
        net.setPoint(i, p);
    }
    return net;
}

bool contains(const std::vector<std::string>& lines, const std::string& text) {
    for (const std::string& line : lines)
        if (line.find(text) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("analysis: V steps the shading through the modes a person chooses, Shift+V back, both wrapping") {
    std::vector<SurfaceShading> chosen;  // shaders/shading_modes.h's rows, in order
    for (const SurfaceShadingMode& m : surfaceShadingModes)
        if (m.chosen) chosen.push_back(m.mode);
    REQUIRE(chosen.size() == 10);  // the flat colour is the wireframe's own
    EditorDriver d;
    REQUIRE(d.editor.display().surface.shading == SurfaceShading::shaded);
    for (std::size_t k = 1; k <= chosen.size(); ++k) {
        d.tap("v");
        REQUIRE(d.editor.display().surface.shading == chosen[k % chosen.size()]);
    }
    REQUIRE(d.editor.display().surface.shading == SurfaceShading::shaded);  // wrapped
    d.chordTap("left_shift", "v");
    REQUIRE(d.editor.display().surface.shading == SurfaceShading::draft);
    d.chordTap("left_shift", "v");
    REQUIRE(d.editor.display().surface.shading == SurfaceShading::maxCurvature);
    // A mode nobody chooses steps to the first.
    CHECK(cycledShading(SurfaceShading::flatColour, +1) == SurfaceShading::shaded);
}

TEST_CASE("analysis: the HUD's line names the mode the key chose and what it shows") {
    EditorDriver d;
    for (int k = 0; k < 3; ++k) d.tap("v");  // Phong -> normals -> patch id -> zebra
    const SceneStyle& style = d.editor.display().surface;
    REQUIRE(style.shading == SurfaceShading::zebra);
    CHECK(analysisLine(style.shading, style.analysis, std::nullopt) == "zebra 16 stripes vertical, width 0.5");
    d.tap("v");
    CHECK(analysisLine(style.shading, style.analysis, std::nullopt) == "isophotes 12 bands");
    d.tap("v");
    REQUIRE(style.shading == SurfaceShading::gaussian);
    const AnalysisRange shown{-0.52, 0.52};
    CHECK(analysisLine(style.shading, style.analysis, shown) == "K  -0.52 .. 0.52 1/L^2 (automatic)");
    CHECK(analysisLine(style.shading, style.analysis, std::nullopt) == "K [1/L^2] (range: after the first draw)");
    AnalysisStyle typed = style.analysis;
    REQUIRE(setTypedRange(typed, -2.0, 0.5).empty());
    CHECK(analysisLine(SurfaceShading::mean, typed, shown) == "H  -2 .. 0.5 1/L (typed)");
    CHECK(analysisLine(SurfaceShading::minCurvature, typed, shown) == "k2  -2 .. 0.5 1/L (typed)");
    AnalysisStyle draft;
    CHECK(analysisLine(SurfaceShading::draft, draft, AnalysisRange{-90.0, 90.0}) == "draft  -90 .. 90 deg (automatic), pull +z");
    draft.pullDirection = {-1.0f, 0.0f, 0.0f};
    draft.zebraDirection = ZebraDirection::horizontal;
    draft.zebraStripes = 32;
    CHECK(analysisLine(SurfaceShading::draft, draft, AnalysisRange{-90.0, 90.0}) == "draft  -90 .. 90 deg (automatic), pull -x");
    CHECK(analysisLine(SurfaceShading::zebra, draft, std::nullopt) == "zebra 32 stripes horizontal, width 0.5");
    CHECK(analysisLine(SurfaceShading::shaded, draft, shown).empty());
    CHECK(analysisLine(SurfaceShading::patchId, draft, shown).empty());
}

TEST_CASE("analysis: a typed colour range needs two finite ends with low < high, else nothing changes") {
    AnalysisStyle style;
    REQUIRE(setTypedRange(style, -0.25, 1.0).empty());
    REQUIRE(style.range);
    CHECK(style.range->low == -0.25);
    CHECK(style.range->high == 1.0);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (const auto& [low, high] : std::vector<std::pair<double, double>>{{1.0, 1.0}, {2.0, 1.0}, {nan, 1.0}, {0.0, inf}}) {
        const std::string why = setTypedRange(style, low, high);
        INFO(why);
        CHECK(why.find("refused") != std::string::npos);
        CHECK(why.find('\n') == std::string::npos);
        CHECK(style.range->low == -0.25);
        CHECK(style.range->high == 1.0);
    }
    const AnalysisRange symmetric = symmetricRange(*style.range);
    CHECK(symmetric.low == -1.0);
    CHECK(symmetric.high == 1.0);
}

TEST_CASE("analysis: a range copied into the typed fields is what they show, so Enter on one changes nothing") {
    // What ImGui's InputDouble does on Enter: prints the value in the field's format and reads the text back.
    const auto enter = [](double value) {
        char text[64];
        std::snprintf(text, sizeof text, rangeFieldFormat, value);
        return std::strtod(text, nullptr);
    };
    const double m = 0.28471234;  // an automatic range's end: more digits than the field shows
    REQUIRE(enter(m) != m);       // so copied as it is, Enter on the high field alone would move it
    const AnalysisRange copied = rangeAsFieldsShow({-m, m});
    CHECK(enter(copied.high) == copied.high);
    CHECK(enter(copied.low) == copied.low);
    CHECK(copied.low == -copied.high);  // still symmetric: the legend's middle tick stays 0
    CHECK(std::abs(copied.high - m) <= 1e-4 * m);
}

TEST_CASE("analysis probe: the exact torus's K, H, k1, k2, radii and directions at points all over it") {
    const ControlNet torus = exactTorus(R, r);
    const ControlNet inward = mirrored(torus);
    REQUIRE(netOrientation(torus) > 0.0f);
    REQUIRE(netOrientation(inward) < 0.0f);  // the probe turns it outward
    int points = 0;
    for (int row = 0; row < torus.patchRows(); ++row)
        for (int col = 0; col < torus.patchCols(); ++col)
            for (const double u : {0.0, 0.3, 0.75})
                for (const double v : {0.1, 0.5, 0.9}) {
                    const SurfaceProbe probe = probeAt(torus, {row, col}, u, v, netOrientation(torus));
                    requireTorusCurvature(probe);
                    requireTorusCurvature(probeAt(inward, {row, col}, u, v, netOrientation(inward)));
                    ++points;
                }
    CHECK(points == 16 * 9);
    // Both signs of K: the outer equator is convex (K > 0), the inner one a saddle.
    const SurfaceCurvature outer = probeAt(torus, {0, 0}, 0.5, 0.0, 1.0f).curvature;
    CHECK(outer.gaussian > 0.0);
}

TEST_CASE("analysis probe: under the pointer on the torus's outer equator, else at the active point") {
    EditorDriver d(exactTorus(R, r));
    // The view centre from +x, level with the ring: the ray along -x meets the outer equator at (R + r, 0, 0).
    d.mouseTo(d.snap.mouse.windowSize * 0.5f);
    ProbeTracker tracker;
    const std::optional<SurfaceProbe> probe = tracker.update(d.editor);
    REQUIRE(probe);
    CHECK(probe->underPointer);
    CHECK(glm::length(probe->position - glm::dvec3(R + r, 0.0, 0.0)) <= 1e-5);
    requireTorusCurvature(*probe);
    CHECK(std::abs(probe->curvature.gaussian - 1.0 / (r * (R + r))) <= 1e-6);
    CHECK(std::abs(std::abs(probe->curvature.direction1.y) - 1.0) <= 1e-6);  // k1 along the parallel (-1 / (R + r))
    CHECK(std::abs(std::abs(probe->curvature.direction2.z) - 1.0) <= 1e-6);  // k2 around the tube (-1 / r)
    const std::vector<std::string> lines = probeLines(*probe);
    CHECK(contains(lines, "probe (pointer)"));
    CHECK(contains(lines, "K 0.1212 1/L^2"));  // 1 / (1.5 x 5.5)
    CHECK(contains(lines, "radii 1/|k| 5.5, 1.5 L"));
    const std::vector<ProbeSegment> segments = principalSegments(*probe, 0.5);
    REQUIRE(segments.size() == 2);
    CHECK(std::abs(glm::length(glm::dvec3(segments[0].b - segments[0].a)) - 0.5) <= 1e-5);

    // Off the surface, with a point selected: its Greville abscissae's surface point.
    d.mouseTo({2.0f, 2.0f});
    d.tap("tab");
    const std::optional<SurfaceProbe> atPoint = tracker.update(d.editor);
    REQUIRE(atPoint);
    CHECK_FALSE(atPoint->underPointer);
    CHECK(atPoint->point == 0);
    // Point 0 ends two quarter arcs: the surface passes through it, at its Greville abscissae.
    CHECK(glm::length(atPoint->position - glm::dvec3(d.editor.net().point(0))) <= 1e-5);
    requireTorusCurvature(*atPoint);
    CHECK(contains(probeLines(*atPoint), "probe (point 0)"));
    // Nothing selected and nothing under the pointer: no probe.
    d.chordTap("left_alt", "a");
    CHECK_FALSE(tracker.update(d.editor));
}

TEST_CASE("analysis probe: a pinched torus's cone point says singular, with no numbers and no directions") {
    const ControlNet net = pinchedTorus(8, 8);
    const SurfaceProbe probe = probeAt(net, {0, 3}, 0.0, 0.5, netOrientation(net));
    CHECK(probe.curvature.singular);
    const std::vector<std::string> lines = probeLines(probe);
    CHECK(contains(lines, "singular"));
    CHECK_FALSE(contains(lines, "K "));
    CHECK(principalSegments(probe, 1.0).empty());
    // Beside it the surface is regular.
    CHECK_FALSE(probeAt(net, {0, 3}, 0.5, 0.5, netOrientation(net)).curvature.singular);
}

TEST_CASE("analysis probe: a zero curvature has an infinite radius") {
    SurfaceProbe probe;
    probe.curvature.singular = false;
    probe.curvature.k1 = 0.0;
    probe.curvature.k2 = -0.5;
    probe.curvature.radius1 = radiusOfCurvature(0.0);
    probe.curvature.radius2 = radiusOfCurvature(-0.5);
    CHECK(contains(probeLines(probe), "radii 1/|k| inf, 2 L"));
}

TEST_CASE("analysis: the gamepad steps the shading with both bumpers and A, back with both bumpers and Back") {
    EditorDriver d;
    d.snap.connectGamepad(0, "Test Pad");
    const auto press = [&](input::GamepadButton button) {
        for (const auto b : {input::GamepadButton::left_bumper, input::GamepadButton::right_bumper, button})
            d.snap.gamepads[0].buttons[std::size_t(b)] = true;
        d.step();
        d.snap.gamepads[0].buttons = {};
        d.step();
    };
    press(input::GamepadButton::a);
    CHECK(d.editor.display().surface.shading == SurfaceShading::normals);
    CHECK(d.editor.selection().count() == 0);  // not RB+A's select all
    press(input::GamepadButton::back);
    press(input::GamepadButton::back);
    CHECK(d.editor.display().surface.shading == SurfaceShading::draft);
    CHECK(d.editor.document().history().undoCount() == 0);  // not Back's undo
}

TEST_CASE("analysis: the isophotes' light from the panel's yaw and pitch, and back") {
    // Judged by the directions the angles name: straight at the viewer, to
    // the right, up, and 45 degrees right and up.
    const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-6f; };
    CHECK(near(lightFromAngles(0.0f, 0.0f), {0.0f, 0.0f, 1.0f}));
    CHECK(near(lightFromAngles(90.0f, 0.0f), {1.0f, 0.0f, 0.0f}));
    CHECK(near(lightFromAngles(0.0f, 90.0f), {0.0f, 1.0f, 0.0f}));
    const float h = std::sqrt(0.5f);
    CHECK(near(lightFromAngles(45.0f, 45.0f), {0.5f, h, 0.5f}));
    for (const glm::vec2 angles : {glm::vec2(0, 0), glm::vec2(-135, 30), glm::vec2(170, -80), glm::vec2(20, 60)}) {
        const glm::vec2 back = lightAngles(lightFromAngles(angles.x, angles.y));
        CHECK(std::abs(back.x - angles.x) < 1e-3f);
        CHECK(std::abs(back.y - angles.y) < 1e-3f);
    }
}
