// Drawing nets of every kind: open (clamped) grids, texture coordinates along
// the knots, both sides of an open surface lit, the overlay's edges. The
// surface pass draws the CPU's exact grid (evaluateNetGrid) uploaded into the
// buffers the compute pass writes, so these check the draw apart from the
// GPU evaluation; the judges are the CPU reference renderer (an exact ray
// cast), hand-derived knot fractions and counts, and the nets' geometry.
#include "engine/base/worst_error.h"
#include "engine/scene/orbit_camera.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "passes/evaluate_pass.h"
#include "passes/offscreen_target.h"
#include "passes/overlay_pass.h"
#include "passes/surface_pass.h"
#include "testing/reference_render.h"
#include "tests/gl/gl_fixture.h"
#include "tests/gl/image_compare.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace donut;

namespace {

constexpr int width = 200, height = 150;

ControlNet preset(const char* name) { return *presetNet(name); }

// The CPU's exact grid in the buffers the compute pass would write.
struct UploadedGrid {
    SurfaceSamples samples;
    SurfaceBuffers buffers;
    explicit UploadedGrid(const ControlNet& net, int level = 24) : samples(evaluateNetGrid(net, level)) {
        buffers.allocate(samples.grid.vertexCount(), "open surface test");
        const std::size_t bytes = samples.positions.size() * sizeof(glm::vec4);
        buffers.positions().update(0, bytes, samples.positions.data());
        buffers.tangentsU().update(0, bytes, samples.tangentsU.data());
        buffers.tangentsV().update(0, bytes, samples.tangentsV.data());
    }
};

BoundingSphere boundsOf(const SurfaceSamples& s) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const auto& p : s.positions) lo = glm::min(lo, glm::vec3(p)), hi = glm::max(hi, glm::vec3(p));
    BoundingSphere sphere{0.5f * (lo + hi), 0.0f};
    for (const auto& p : s.positions) sphere.radius = std::max(sphere.radius, glm::length(glm::vec3(p) - sphere.centre));
    return sphere;
}

struct OpenScene {
    ControlNet net;
    UploadedGrid grid;
    OrbitCamera camera;
    RenderConfig config;
    SurfacePass surface{{test::shaderDir()}};
    OffscreenTarget target{{"open surface test", width, height, 1}};

    OpenScene(const ControlNet& n, float yaw, float pitch)
        : net(n), grid(n), camera(OrbitCamera::framing(boundsOf(grid.samples), yaw, pitch, 40.0f, float(width) / height)) {
        surface.setDomain(net);
    }
    SurfaceDrawParams params(SurfaceShading shading = SurfaceShading::shaded, bool bump = false, float strength = 0.0f) const {
        SurfaceDrawParams p;
        p.view = camera.view();
        p.projection = camera.projection(float(width) / float(height));
        p.style.light = config.light;
        p.style.material = config.material;
        p.style.shading = shading;
        p.style.bump = bump;
        p.style.bumpStrength = strength;
        p.orientation = 1.0f;  // an open surface's front is t_u x t_v
        return p;
    }
    Image render(const SurfaceDrawParams& p) { return render(grid.buffers, grid.samples.grid, p); }
    Image render(const SurfaceBuffers& buffers, const SurfaceGrid& g, const SurfaceDrawParams& p) {
        target.bind();
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        surface.draw(buffers, g, p);
        return target.read();
    }
    // The pixel (top row first) a world point lands on.
    glm::ivec2 pixelOf(const glm::vec3& world) const {
        const glm::vec4 clip = camera.projection(float(width) / float(height)) * camera.view() * glm::vec4(world, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        return {int(std::floor((ndc.x + 1.0f) * 0.5f * width)), int(std::floor((1.0f - ndc.y) * 0.5f * height))};
    }
};

glm::vec3 pixelColour(const Image& image, glm::ivec2 at) {
    const auto* p = image.pixel(at.x, at.y);
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

float maxChannelDifference(glm::vec3 a, glm::vec3 b) {
    const glm::vec3 d = glm::abs(a - b);
    return std::max(d.x, std::max(d.y, d.z));
}

// Surface pixels in the 5 x 5 box about `at`.
int coveredAround(const Image& image, glm::ivec2 at) {
    int covered = 0;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const auto* p = image.pixel(std::clamp(at.x + dx, 0, width - 1), std::clamp(at.y + dy, 0, height - 1));
            covered += (p[0] | p[1] | p[2]) != 0;
        }
    return covered;
}

// Pixels on a lattice whose ray, and the rays two pixels away, hit the same
// sheet of the exact surface (no silhouette), with the reference's shade.
std::vector<std::pair<glm::ivec2, ShadedSample>> interiorPixels(const OpenScene& scene, const ReferenceRenderer& reference,
                                                                int step) {
    std::vector<std::pair<glm::ivec2, ShadedSample>> samples;
    const auto shade = [&](int x, int y) { return reference.shadePixel(scene.camera, {x + 0.5f, y + 0.5f}, width, height); };
    for (int y = step / 2; y < height; y += step)
        for (int x = step / 2; x < width; x += step) {
            const auto sample = shade(x, y);
            if (!sample || !sample->hit.refined) continue;
            bool interior = true;
            for (auto [dx, dy] : {std::pair{2, 0}, {-2, 0}, {0, 2}, {0, -2}}) {
                const auto near = shade(x + dx, y + dy);
                interior = interior && near && std::abs(near->hit.distance - sample->hit.distance) < 0.05 * scene.net.extent();
            }
            if (interior) samples.push_back({{x, y}, *sample});
        }
    return samples;
}

// The worst channel difference between the pass's picture (of the CPU grid,
// unless given) and the exact shading, at interior pixels (at least `fewest`).
double worstAgainstReference(OpenScene& scene, std::size_t fewest, const Image* drawn = nullptr) {
    const Image image = drawn != nullptr ? *drawn : scene.render(scene.params());
    RenderConfig unbumped = scene.config;
    unbumped.bump.enabled = false;
    const ReferenceRenderer reference(scene.net, unbumped, nullptr);
    const auto samples = interiorPixels(scene, reference, 5);
    REQUIRE(samples.size() >= fewest);
    const double worst = worstError(samples, [&](const auto& s) {
        return maxChannelDifference(glm::clamp(s.second.colour, 0.0f, 1.0f), pixelColour(image, s.first));
    });
    INFO(samples.size() << " pixels, worst channel difference " << worst * 255.0 << "/255");
    return worst;
}

}  // namespace

TEST_CASE("render: the open sheet drawn from its CPU grid matches the CPU reference from above and below", "[render][open]") {
    test::GlErrorGuard guard;
    for (const float pitch : {35.0f, -35.0f}) {
        INFO("pitch " << pitch);
        OpenScene scene(preset("sheet"), 30.0f, pitch);
        // The pass shades the N = 24 grid's interpolated tangents, the
        // reference the exact surface, each side lit where it faces the eye
        // (from below, the side t_u x t_v points away from). 4/255 covers the
        // tessellation and 8-bit rounding; a side lit from behind is black
        // but for the ambient term, off by 100/255 and more.
        CHECK(worstAgainstReference(scene, 150) <= 4.0 / 255.0);
    }
}

TEST_CASE("render: the crease and the open tube drawn from their CPU grids match the CPU reference", "[render][open]") {
    test::GlErrorGuard guard;
    // The crease: C0 along its triple knot (a patch edge: no cell crosses
    // it). The tube seen from above its opening: the inside shows too.
    for (const auto& [name, pitch] : {std::pair{"crease", 35.0f}, {"tube", 60.0f}}) {
        INFO(name);
        OpenScene scene(preset(name), 30.0f, pitch);
        CHECK(worstAgainstReference(scene, 150) <= 4.0 / 255.0);
    }
}

TEST_CASE("render: the presets evaluated by the compute pass match the CPU reference", "[render][open]") {
    test::GlErrorGuard guard;
    // The whole chain, as `donut render --net` runs it: the compute pass's
    // open grids (their layout) drawn by the surface pass, and the exact
    // torus, closed (its inside culled, t_u x t_v outward) with knots of its own.
    EvaluatePass evaluate{{test::shaderDir()}};
    for (const char* name : {"sheet", "crease", "tube", "torus"}) {
        INFO(name);
        OpenScene scene(preset(name), 30.0f, 45.0f);
        evaluate.evaluate(scene.net, 24);
        const Image image = scene.render(evaluate.buffers(), evaluate.grid(), scene.params());
        CHECK(worstAgainstReference(scene, 150, &image) <= 4.0 / 255.0);
    }
}

TEST_CASE("render: open nets drawn coarser than their grid have no cracks", "[render][open][draw_level]") {
    test::GlErrorGuard guard;
    // The drawn sub-grid (engine/scene/draw_level.h) keeps each patch's
    // corners, the open direction's closing row included: no gap opens
    // between patches or at the far end.
    // (The tube's quarter arcs need 4 segments to stay within a pixel of
    // their chords: 2 (1 - cos 11.25 deg) = 0.04 of its 8 units.)
    for (const auto& [name, levels] : {std::pair{"sheet", std::vector{2, 4, 7}}, {"crease", {2, 4, 7}}, {"tube", {5, 9}}}) {
        OpenScene scene(preset(name), 30.0f, 45.0f);
        const Image exact = scene.render(scene.params());
        for (const int drawn : levels) {
            INFO(name << " drawn at " << drawn);
            SurfaceDrawParams coarse = scene.params();
            coarse.drawnLevel = drawn;
            CHECK(test::cracks(exact, scene.render(coarse)) == 0);
        }
    }
}

TEST_CASE("render: an open tube drawn from its CPU grid has no cell joining its two ends", "[render][open]") {
    test::GlErrorGuard guard;
    // An hourglass about +z: the tube preset with its rings scaled 2, 1,
    // 0.4, 1, 2 along z, so the ends have radius 4 and the waist (z = 0,
    // v = 1: B-spline weights 1/4, 1/2, 1/4 of the middle three) radius
    // 2 (1/4 + 0.4/2 + 1/4) = 1.4. A cell from the last ring back to the
    // first would be a cylinder of radius 4 across the waist.
    const ControlNet tube = preset("tube");
    const float scale[5] = {2.0f, 1.0f, 0.4f, 1.0f, 2.0f};
    std::vector<glm::vec3> points = tube.points();
    for (int r = 0; r < tube.rows(); ++r)
        for (int c = 0; c < tube.cols(); ++c) {
            glm::vec3& p = points[std::size_t(tube.index(r, c))];
            p = glm::vec3(p.x * scale[c], p.y * scale[c], p.z);
        }
    const ControlNet hourglass(tube.rows(), tube.cols(), points, tube.uDirection(), tube.vDirection(), tube.weights());
    OpenScene scene(hourglass, 0.0f, 0.0f);  // from the side, level with the waist
    const Image image = scene.render(scene.params());
    const glm::mat4 view = scene.camera.view();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
    for (const float side : {-1.0f, 1.0f}) {
        INFO("side " << side);
        CHECK(coveredAround(image, scene.pixelOf(side * 2.8f * right)) == 0);  // beside the waist: background
        CHECK(coveredAround(image, scene.pixelOf(side * 0.7f * right)) == 25);  // the waist itself
        CHECK(coveredAround(image, scene.pixelOf(side * 2.8f * right + glm::vec3(0, 0, 3.8f))) == 25);  // near an end
    }
}

TEST_CASE("render: texture coordinates on the open sheet follow its knots", "[render][open][bump]") {
    test::GlErrorGuard guard;
    // The sheet's u breakpoints are 0, 1, 3, 4: its three patch rows cover
    // the fractions [0, 1/4], [1/4, 3/4], [3/4, 1] of the knot domain, by
    // hand. A height that slopes in s < 1/4 only then bumps the first patch
    // row alone; spread evenly (1/3 a patch) it would bump a third of the
    // middle one too.
    OpenScene scene(preset("sheet"), 30.0f, 50.0f);
    HeightField ramp{bumpWidth, bumpHeight, std::vector<float>(std::size_t(bumpWidth) * bumpHeight)};
    for (int y = 0; y < bumpHeight; ++y)
        for (int x = 0; x < bumpWidth; ++x) {
            const double s = (x + 0.5) / bumpWidth;
            ramp.values[std::size_t(y) * bumpWidth + std::size_t(x)] = float(std::clamp((0.25 - s) / 0.2, 0.0, 1.0));
        }
    const Image off = scene.render(scene.params(SurfaceShading::normals));
    scene.surface.setBumpMap(&ramp);
    const Image on = scene.render(scene.params(SurfaceShading::normals, true, 2.0f));
    RenderConfig unbumped = scene.config;
    unbumped.bump.enabled = false;
    const ReferenceRenderer reference(scene.net, unbumped, nullptr);
    const double fraction[4] = {0.0, 0.25, 0.75, 1.0};
    int slopedDiffer = 0, sloped = 0, flatDiffer = 0, flat = 0;
    for (const auto& [at, sample] : interiorPixels(scene, reference, 4)) {
        const int row = sample.hit.patch.row;
        const double s = fraction[row] + sample.hit.u * (fraction[row + 1] - fraction[row]);
        const bool differs = maxChannelDifference(pixelColour(on, at), pixelColour(off, at)) > 2.0f / 255.0f;
        if (s > 0.07 && s < 0.23) ++sloped, slopedDiffer += differs;
        if (s > 0.27 && s < 0.97) ++flat, flatDiffer += differs;
    }
    INFO(slopedDiffer << "/" << sloped << " sloped pixels differ, " << flatDiffer << "/" << flat << " flat pixels differ");
    REQUIRE(sloped > 20);
    REQUIRE(flat > 20);
    CHECK(slopedDiffer == sloped);
    CHECK(flatDiffer == 0);
}

TEST_CASE("render: the overlay joins a clamped direction's last row to nothing", "[render][open][overlay]") {
    test::GlErrorGuard guard;
    OverlayPass overlay({test::shaderDir()});
    // Line vertices, 2 an edge, counted by hand: each of R rows has C - 1
    // edges along it (C when periodic in v), each of C columns R - 1 (R).
    const auto lineVertices = [&](const char* name) {
        overlay.setNet(preset(name), 0);
        return overlay.edgeIndexCount();
    };
    CHECK(lineVertices("donut") == 2 * (4 * 4 + 4 * 4));     // 4 x 4, periodic both ways
    CHECK(lineVertices("sheet") == 2 * (6 * 5 + 5 * 6));     // 6 x 6, clamped both ways
    CHECK(lineVertices("tube") == 2 * (12 * 4 + 12 * 5));    // 12 x 5, periodic around (u), clamped along
    CHECK(lineVertices("crease") == 2 * (9 * 4 + 8 * 5));    // 9 x 5, clamped both ways
    // No edge of the sheet joins row 0 to row 5 or col 0 to col 5.
    const ControlNet sheet = preset("sheet");
    const auto edges = OverlayPass::netEdges(sheet);
    for (std::size_t k = 0; k < edges.size(); k += 2) {
        const int a = int(edges[k]), b = int(edges[k + 1]);
        INFO("edge " << a << " - " << b);
        CHECK(std::abs(a / 6 - b / 6) + std::abs(a % 6 - b % 6) == 1);
    }
}

TEST_CASE("render: the overlay sizes a rational net's points by their weight", "[render][overlay]") {
    test::GlErrorGuard guard;
    // The seed's net with point 5 four times as heavy and point 10 a quarter:
    // sprites of 1 + 0.25 log2 w = 1.5 and 0.5 times the 9 pixels, so
    // (disc areas) 2.25 and 0.25 times the plain point's pixels.
    const ControlNet plain = ControlNet::defaultDonut();
    std::vector<float> weights(16, 1.0f);
    weights[5] = 4.0f;
    weights[10] = 0.25f;
    const ControlNet rational(4, 4, plain.points(), plain.uDirection(), plain.vDirection(), weights);
    const OrbitCamera camera = OrbitCamera::framing({glm::vec3(0.0f), 9.0f}, 30.0f, 35.0f, 40.0f, float(width) / height);
    OverlayDrawParams params;
    params.view = camera.view();
    params.projection = camera.projection(float(width) / float(height));
    params.lineColour = glm::vec3(0.0f);  // lines as the background: points alone
    OverlayPass overlay({test::shaderDir()});
    OffscreenTarget target({"overlay weights test", width, height, 1});
    const auto draw = [&](const ControlNet& net) {
        overlay.setNet(net, 0);
        target.bind();
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        overlay.draw(params);
        return target.read();
    };
    const Image before = draw(plain), after = draw(rational);
    // Pixels of the sprite about a point's projection (its 21 x 21 box).
    const auto spritePixels = [&](const Image& image, int point) {
        const glm::vec4 clip = params.projection * params.view * glm::vec4(plain.point(point), 1.0f);
        const glm::ivec2 at(int((clip.x / clip.w + 1.0f) * 0.5f * width), int((1.0f - clip.y / clip.w) * 0.5f * height));
        int count = 0;
        for (int y = at.y - 10; y <= at.y + 10; ++y)
            for (int x = at.x - 10; x <= at.x + 10; ++x) {
                const auto* p = image.pixel(std::clamp(x, 0, width - 1), std::clamp(y, 0, height - 1));
                count += (p[0] | p[1] | p[2]) != 0;
            }
        return count;
    };
    const double heavy = double(spritePixels(after, 5)) / spritePixels(before, 5);
    const double light = double(spritePixels(after, 10)) / spritePixels(before, 10);
    INFO("plain " << spritePixels(before, 5) << " px; heavy x" << heavy << ", light x" << light);
    CHECK(heavy > 1.9);
    CHECK(heavy < 2.6);
    CHECK(light > 0.15);
    CHECK(light < 0.4);
    CHECK(spritePixels(after, 0) == spritePixels(before, 0));  // weight 1: as before
}
