// The analysis modes drawn by the surface pass against the CPU: at sampled
// interior pixels, the reference renderer's exact hit (testing/reference_render.h:
// ray cast, Newton-refined, no bump) judged by engine/scene/surface_analysis.h
// and engine/surface/curvature.h with evaluateNurbs at the hit's (patch, u, v).
#include "engine/base/worst_error.h"
#include "engine/scene/surface_analysis.h"
#include "engine/surface/curvature.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_evaluator.h"
#include "passes/analysis_pass.h"
#include "testing/reference_render.h"
#include "testing/sample_nets.h"
#include "tests/gl/golden.h"
#include "tests/gl/render_scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <cmath>
#include <vector>

using namespace donut;

namespace {

struct Sampled {
    glm::ivec2 pixel;
    ShadedSample sample;
};

// Pixels every `step` whose reference hits, and whose neighbours 2 pixels
// away hit too (no silhouette pixel, where a pixel's centre and the
// rasterised triangle may disagree).
std::vector<Sampled> interiorSamples(const test::RenderScene& scene, const ReferenceRenderer& reference, int step) {
    std::vector<Sampled> out;
    const auto shade = [&](int x, int y) {
        return reference.shadePixel(scene.camera, {x + 0.5f, y + 0.5f}, scene.width, scene.height);
    };
    for (int y = step / 2; y < scene.height; y += step)
        for (int x = step / 2; x < scene.width; x += step) {
            const auto s = shade(x, y);
            if (!s || !s->hit.refined) continue;
            bool interior = true;
            for (auto [dx, dy] : {std::pair{2, 0}, {-2, 0}, {0, 2}, {0, -2}}) interior = interior && shade(x + dx, y + dy);
            if (interior) out.push_back({{x, y}, *s});
        }
    return out;
}

glm::vec3 pixelColour(const Image& image, glm::ivec2 p) {
    const std::uint8_t* c = image.pixel(p.x, p.y);
    return glm::vec3(c[0], c[1], c[2]) / 255.0f;
}

struct AnalysisScene {
    test::RenderScene scene;
    AnalysisPass analysis{test::shaderDir()};
    explicit AnalysisScene(ControlNet net) {
        scene.net = std::move(net);
        scene.level = 33;
        scene.camera = OrbitCamera::framing(surfaceBounds(scene.net), 30.0f, 35.0f, 40.0f, 200.0f / 150.0f);
    }
    Image render(SurfaceShading mode, const AnalysisStyle& style, AnalysisRange range) {
        SurfaceDrawParams p = scene.params(false);
        p.style.shading = mode;
        p.style.analysis = style;
        p.analysis = &analysis;
        p.analysisRange = range;
        analysis.evaluate(scene.net, scene.level);
        return scene.render(p);
    }
};

}  // namespace

TEST_CASE("analysis render: zebra and isophote stripes are light where the exact normal says", "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisScene s(ControlNet::defaultDonut());
    const ReferenceRenderer reference(s.scene.net, s.scene.config, nullptr);
    const std::vector<Sampled> samples = interiorSamples(s.scene, reference, 3);
    REQUIRE(samples.size() > 300);
    AnalysisStyle style;
    for (const SurfaceShading mode : {SurfaceShading::zebra, SurfaceShading::isophotes}) {
        for (const ZebraDirection direction : {ZebraDirection::vertical, ZebraDirection::horizontal}) {
            style.zebraDirection = direction;
            const Image image = s.render(mode, style, {});
            const glm::mat4 view = s.scene.camera.view();
            int judged = 0, wrong = 0;
            for (const Sampled& x : samples) {
                const glm::dvec3 n = glm::normalize(glm::dvec3(x.sample.normalEye));
                const glm::dvec3 eye = glm::dvec3(view * glm::vec4(glm::vec3(x.sample.hit.position), 1.0f));
                const auto light = [&](glm::dvec3 normal) {
                    return mode == SurfaceShading::zebra
                               ? zebraLight(normal, glm::normalize(eye), zebraAxis(direction), zebraReference(),
                                            style.zebraStripes, style.zebraWidth)
                               : isophoteLight(normal, glm::dvec3(style.isophoteLight), style.isophoteBands);
                };
                // Away from a stripe's edge: the normal tilted by 1 degree
                // either way keeps the stripe (the grid's interpolated normal
                // is within a fraction of that of the exact one at N = 33).
                bool steady = true;
                for (const glm::dvec3 tilt : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0)})
                    steady = steady && light(glm::normalize(n + 0.0175 * tilt)) == light(n);
                if (!steady) continue;
                ++judged;
                const bool drawnLight = pixelColour(image, x.pixel).x > 0.5f;
                if (drawnLight != light(n)) ++wrong;
            }
            INFO(surfaceShadingModes[std::size_t(mode)].name << ", direction " << int(direction) << ": " << wrong
                                                             << " of " << judged << " judged pixels wrong");
            CHECK(judged > int(samples.size()) / 2);
            CHECK(wrong == 0);
        }
    }
}

TEST_CASE("analysis render: the curvature and draft colours are the colour map of the exact values", "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    for (const ControlNet& net : {ControlNet::defaultDonut(), exactTorus(3.0, 1.0), *presetNet("sheet")}) {
        AnalysisScene s(net);
        const ReferenceRenderer reference(s.scene.net, s.scene.config, nullptr);
        const std::vector<Sampled> samples = interiorSamples(s.scene, reference, 4);
        REQUIRE(samples.size() > 100);
        const NetBases bases(s.scene.net);
        const float orientation = netOrientation(s.scene.net);
        for (const SurfaceShading mode : {SurfaceShading::gaussian, SurfaceShading::mean, SurfaceShading::minCurvature,
                                          SurfaceShading::maxCurvature, SurfaceShading::draft}) {
            AnalysisStyle style;
            style.pullDirection = glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f));
            s.analysis.evaluate(s.scene.net, s.scene.level);
            const AnalysisRange range = automaticRange(mode, s.analysis.readBack(), orientation);
            const Image image = s.render(mode, style, range);
            double worst = 0.0, sum = 0.0;
            for (const Sampled& x : samples) {
                const SurfaceHit& hit = x.sample.hit;
                const SurfaceCurvature c = surfaceCurvature(evaluateNurbs(s.scene.net, bases, hit.patch, hit.u, hit.v));
                const glm::dvec3 outward = double(orientation) * glm::normalize(glm::cross(hit.tangentU, hit.tangentV));
                const double value =
                    mode == SurfaceShading::draft
                        ? draftAngleDegrees(outward, glm::dvec3(style.pullDirection))
                        : curvatureValue(mode, glm::vec4(float(c.gaussian), float(c.mean), float(c.k1), 0.0f), orientation);
                const glm::vec3 expected = analysisColour(value, range);
                const glm::vec3 drawn = pixelColour(image, x.pixel);
                const double error = double(glm::length(drawn - expected) / std::sqrt(3.0f));
                worst = worseError(worst, error);
                sum += error;
            }
            const double mean = sum / double(samples.size());
            INFO(net.rows() << " x " << net.cols() << " net, " << surfaceShadingModes[std::size_t(mode)].name
                            << ": worst " << worst * 255 << "/255, mean " << mean * 255 << "/255");
            // Curvature is interpolated linearly between the grid's exact
            // vertex values (N = 33) and the map's channels climb 255 over a
            // sixth of the range, so 1/255 is 0.07% of the range; draft is per
            // pixel from the interpolated tangents. Measured: worst 0.6/255,
            // mean 0.17/255; the bounds leave room for another rasteriser.
            CHECK(worst <= 4.0 / 255);
            CHECK(mean <= 1.0 / 255);
        }
    }
}

TEST_CASE("analysis render: a singular point is neutral grey, never noise", "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    // The tube pinched to a point (three rows of tube radius 0): the ring row
    // there is the centre circle, with t_v = 0 all along it.
    const ControlNet net = pinchedTorus(8, 6);
    AnalysisScene s(net);
    s.analysis.evaluate(net, s.scene.level);
    const std::vector<glm::vec4> curvature = s.analysis.readBack();
    int singular = 0;
    for (const glm::vec4& c : curvature) {
        CHECK((std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)));
        singular += c.w != 0.0f ? 1 : 0;
    }
    CHECK(singular > 0);
    // In the picture every surface pixel is the neutral grey or a colour of
    // the map (full saturation and value: one channel 255, one 0), never
    // noise; the grey shows, and the plain donut has none.
    const auto greyAndStray = [&](AnalysisScene& scene) {
        scene.analysis.evaluate(scene.scene.net, scene.scene.level);
        const AnalysisRange range = automaticRange(SurfaceShading::gaussian, scene.analysis.readBack());
        const Image image = scene.render(SurfaceShading::gaussian, AnalysisStyle{}, range);
        std::pair<int, int> counts{0, 0};
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t* p = image.pixel(x, y);
                const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
                if (hi == 0) continue;  // the background (cleared to black)
                const bool grey = hi - lo <= 1 && std::abs(hi - 128) <= 1;
                const bool mapped = hi >= 254 && lo <= 1;
                counts.first += grey ? 1 : 0;
                counts.second += grey || mapped ? 0 : 1;
            }
        return counts;
    };
    CHECK(greyAndStray(s).second == 0);
    // A ball's poles (8 points around, 5 from pole to pole, clamped: the end
    // columns one point each, t_u = 0 there) have area around them: grey.
    std::vector<glm::vec3> points;
    const std::array<glm::vec2, 5> profile{{{0, -2}, {1.5f, -2}, {2.5f, 0}, {1.5f, 2}, {0, 2}}};
    for (int r = 0; r < 8; ++r)
        for (const glm::vec2& q : profile)
            points.emplace_back(q.x * std::cos(float(r) * 0.785398f), q.x * std::sin(float(r) * 0.785398f), q.y);
    AnalysisScene ball(ControlNet(8, 5, points, {Closure::periodic, {}}, {Closure::clamped, {}}));
    ball.scene.level = 9;
    ball.scene.camera = OrbitCamera::framing(surfaceBounds(ball.scene.net), 30.0f, 70.0f, 40.0f, 200.0f / 150.0f);
    const auto [grey, stray] = greyAndStray(ball);
    CHECK(grey > 0);
    CHECK(stray == 0);
    AnalysisScene plain(ControlNet::defaultDonut());
    const auto [plainGrey, plainStray] = greyAndStray(plain);
    CHECK(plainGrey == 0);
    CHECK(plainStray == 0);
}

namespace {

// For zebra pictures: at each seam between two patches (the patches from the
// reference's exact hits), how often the two pixels either side of it differ
// (light against dark), against how often pixels as far apart beside it,
// within one patch, do (the same stripes, a few pixels further in).
struct SeamStripes {
    double worstRatio = 0.0;  // of a seam's across-rate over its beside-rate (+ 0.02: a seam no stripe crosses)
    int seams = 0;            // seams with at least minPairs pairs
};

SeamStripes seamStripes(AnalysisScene& s, const AnalysisStyle& style, int minPairs) {
    const Image image = s.render(SurfaceShading::zebra, style, {});
    const ReferenceRenderer reference(s.scene.net, s.scene.config, nullptr);
    const int w = s.scene.width, h = s.scene.height;
    std::vector<std::optional<PatchId>> patch(std::size_t(w * h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (const auto hit = reference.shadePixel(s.scene.camera, {x + 0.5f, y + 0.5f}, w, h); hit && hit->hit.refined)
                patch[std::size_t(y * w + x)] = hit->hit.patch;
    const auto patchAt = [&](glm::ivec2 p) -> std::optional<PatchId> {
        if (p.x < 0 || p.y < 0 || p.x >= w || p.y >= h) return std::nullopt;
        return patch[std::size_t(p.y * w + p.x)];
    };
    const auto same = [](const std::optional<PatchId>& a, const std::optional<PatchId>& b) {
        return a && b && a->row == b->row && a->col == b->col;
    };
    const auto light = [&](glm::ivec2 p) { return pixelColour(image, p).x > 0.5f; };
    struct Counts {
        int across = 0, acrossDiffer = 0, beside = 0, besideDiffer = 0;
    };
    std::map<std::array<int, 4>, Counts> seams;  // by (patch a, patch b)
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (const glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(0, 1)}) {
                const glm::ivec2 p(x, y), q = p + d;
                const auto a = patchAt(p), b = patchAt(q);
                if (!a || !b || same(a, b)) continue;
                const std::array<int, 4> key = std::min(std::array<int, 4>{a->row, a->col, b->row, b->col},
                                                        std::array<int, 4>{b->row, b->col, a->row, a->col});
                // Pixels 3 apart: across the seam (p - d, q + d), so that a
                // jump the draw spreads over the last cell before it still
                // falls between them, and beside it, within one patch.
                if (!same(patchAt(p - d), a) || !same(patchAt(q + d), b)) continue;
                Counts& c = seams[key];
                ++c.across;
                c.acrossDiffer += light(p - d) != light(q + d) ? 1 : 0;
                for (const auto& [inner, outer] : {std::pair{p - 4 * d, p - d}, std::pair{q + d, q + 4 * d}})
                    if (same(patchAt(inner), patchAt(outer)) && same(patchAt(inner + d), patchAt(outer))) {
                        ++c.beside;
                        c.besideDiffer += light(inner) != light(outer) ? 1 : 0;
                    }
            }
    SeamStripes out;
    for (const auto& [key, c] : seams)
        if (c.across >= minPairs && c.beside >= minPairs) {
            ++out.seams;
            const double across = double(c.acrossDiffer) / c.across, beside = double(c.besideDiffer) / c.beside;
            out.worstRatio = std::max(out.worstRatio, across / (beside + 0.02));
        }
    return out;
}

}  // namespace

TEST_CASE("analysis render: zebra stripes run on across the seams of a C2 net and break at the crease's triple knot",
          "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisStyle style;
    style.zebraStripes = 16;
    for (const ControlNet& net : {ControlNet::defaultDonut(), *presetNet("sheet")}) {
        AnalysisScene s(net);
        const SeamStripes c2 = seamStripes(s, style, 20);
        INFO(net.rows() << " x " << net.cols() << " net: worst across / beside " << c2.worstRatio << " of " << c2.seams
                        << " seams");
        CHECK(c2.seams >= 4);
        // C2 across a seam: the normal runs on, so the pixels either side of
        // it differ about as often as neighbours beside it do.
        CHECK(c2.worstRatio <= 2.5);  // measured 1.8 (donut), 0.9 (sheet)
    }
    AnalysisScene crease(*presetNet("crease"));
    crease.scene.camera = OrbitCamera::framing(surfaceBounds(crease.scene.net), 20.0f, 70.0f, 40.0f, 200.0f / 150.0f);
    const SeamStripes broken = seamStripes(crease, style, 20);
    INFO("crease: worst across / beside " << broken.worstRatio << " of " << broken.seams << " seams");
    // The ridge turns the normal by 79 degrees: the reflected stripes jump there.
    CHECK(broken.worstRatio >= 5.0);  // measured 13.6
}

// Golden images of every analysis mode (tests/gl/golden.h): the default donut,
// its automatic ranges, the default stripes, a tilted pull. The tests above
// judge the rules pixel by pixel against the exact surface; these keep the
// whole picture (framing, stripe widths, the colour map's hues) as a person
// looked at it.
TEST_CASE("analysis golden: every analysis mode of the default donut", "[analysis][golden]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisScene s(ControlNet::defaultDonut());
    AnalysisStyle style;
    style.pullDirection = glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f));
    const float orientation = netOrientation(s.scene.net);
    for (const SurfaceShadingMode& m : surfaceShadingModes) {
        if (!analysisMode(m.mode)) continue;
        s.analysis.evaluate(s.scene.net, s.scene.level);
        const AnalysisRange range = colourMapMode(m.mode) ? automaticRange(m.mode, s.analysis.readBack(), orientation)
                                                          : AnalysisRange{};
        test::checkGolden(std::string("analysis_") + m.name, s.render(m.mode, style, range));
    }
}
