// Drawing nets of every kind: open (clamped) grids, texture coordinates along
// the knots, both sides of an open surface lit, the overlay's edges. The
// surface pass draws the CPU's exact grid (evaluateNetGrid) uploaded into the
// buffers the compute pass writes, so these check the draw apart from the
// GPU evaluation; the judges are hand-derived counts and the nets' geometry.
#include "engine/scene/orbit_camera.h"
#include "engine/scene/render_config.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "passes/offscreen_target.h"
#include "passes/overlay_pass.h"
#include "passes/surface_pass.h"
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

}  // namespace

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
