// The adaptive mesh on the GPU (passes/adaptive_pass.h): the compute pass's
// packed vertices and computed triangles are the engine's, and a flat
// coloured adaptive render shows no background inside the exact silhouette.
#include "engine/adaptive_mesh.h"
#include "engine/sample_nets.h"
#include "image_compare.h"
#include "passes/adaptive_pass.h"
#include "render_scene.h"
#include "support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <random>

using namespace donut;

namespace {

int surfacePixels(const Image& image) {
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) count += !test::isBlack(image, x, y);
    return count;
}

AdaptiveLevels randomLevels(const ControlNet& net, unsigned seed, int low, int high) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> level(low, high);
    std::vector<int> requested;
    for (int p = 0; p < net.patchCount(); ++p) requested.push_back(level(rng));
    return levelsFromRequests(net.rows(), net.cols(), requested);
}

Image renderAdaptive(test::RenderScene& scene, AdaptivePass& pass, const AdaptiveLevels& levels, bool cull) {
    pass.evaluate(scene.net, levels, netOrientation(scene.net));
    scene.target.bind();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    AdaptiveDrawParams params;
    params.view = scene.camera.view();
    params.projection = scene.camera.projection(float(scene.width) / float(scene.height));
    params.flat = true;
    params.cullBackFaces = cull;
    pass.draw(params);
    return scene.target.read();
}

}  // namespace

TEST_CASE("adaptive pass: the GPU's vertices and triangles are the engine's", "[adaptive]") {
    test::GlErrorGuard guard;
    AdaptivePass pass({test::shaderDir()});
    for (const ControlNet& net : {ControlNet::defaultDonut(), randomNet(6, 5, 4)}) {
        const AdaptiveLevels levels = randomLevels(net, 11, 2, 12);
        const AdaptiveTessellation cpu = tessellateAdaptive(net, levels);
        pass.evaluate(net, levels, cpu.mesh.orientation);
        REQUIRE(pass.vertexCount() == cpu.mesh.positions.size());
        REQUIRE(pass.triangleCount() == cpu.triangleCount());
        const auto command = pass.readCommand();
        CHECK(command[0] == 3 * cpu.triangleCount());
        CHECK(command[1] == 1u);
        // The same triangles: the engine's quads split (a, b, c), (a, c, d), then its triangles, patch by patch.
        std::vector<std::uint32_t> expected;
        for (int p = 0; p < levels.patchCount(); ++p)
            forEachPatchFace(levels, cpu.offsets, p, [&](const AdaptiveFace& f) {
                const auto& i = f.index;
                const bool flip = cpu.mesh.orientation < 0;
                const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                    expected.insert(expected.end(), {a, flip ? c : b, flip ? b : c});
                };
                if (f.corners == 4) add(i[0], i[1], i[2]), add(i[0], i[2], i[3]);
                else add(i[0], i[1], i[2]);
            });
        const auto indices = pass.readIndices();
        REQUIRE(indices.size() == expected.size());
        std::size_t different = 0;
        for (std::size_t k = 0; k < expected.size(); ++k) different += indices[k] != expected[k];
        CHECK(different == 0);
        // Float evaluation of the same parameters: within float rounding of the double one.
        const auto positions = pass.readPositions();
        double worst = 0.0;
        for (std::size_t k = 0; k < positions.size(); ++k)
            worst = std::max(worst, double(glm::length(glm::vec3(positions[k]) - cpu.mesh.positions[k])));
        CHECK(worst / net.extent() < 1e-5);
    }
}

TEST_CASE("adaptive pass: a flat coloured adaptive render has no crack", "[adaptive]") {
    test::GlErrorGuard guard;
    test::RenderScene scene;
    AdaptivePass pass({test::shaderDir()});
    SECTION("the default donut at its levels for 1e-2, back faces culled") {
        scene.level = 129;
        auto exact = scene.params(false);
        exact.style.shading = SurfaceShading::normals;  // never black on the surface
        const Image reference = scene.render(exact);
        const AdaptiveLevels levels = chooseAdaptive(scene.net, 1e-2).tessellation.levels;
        const Image adaptive = renderAdaptive(scene, pass, levels, true);
        CHECK(surfacePixels(adaptive) > 5000);
        CHECK(test::cracks(reference, adaptive) == 0);
        writePng((test::scratchDir("adaptive_pass_donut") / "flat.png").string(), adaptive);  // to look at
    }
    SECTION("a folded random net at random per-patch levels, both faces drawn") {
        scene.net = randomNet(7, 5, 21, 1.5f);
        scene.camera = OrbitCamera::framing(surfaceBounds(scene.net), 20.0f, 30.0f, 40.0f, 200.0f / 150.0f);
        scene.level = 65;
        auto exact = scene.params(false);
        exact.style.shading = SurfaceShading::normals;
        exact.cullBackFaces = false;
        const Image reference = scene.render(exact);
        for (unsigned seed : {1u, 2u, 3u}) {
            INFO("levels seed " << seed);
            const Image adaptive = renderAdaptive(scene, pass, randomLevels(scene.net, seed, 12, 40), false);
            CHECK(test::cracks(reference, adaptive) == 0);
            if (seed == 1) writePng((test::scratchDir("adaptive_pass_random") / "flat.png").string(), adaptive);
        }
        // The check can fail: the surface turned by 40 degrees leaves background where it was.
        scene.camera.orbit(40.0f, 0.0f);
        CHECK(test::cracks(reference, renderAdaptive(scene, pass, randomLevels(scene.net, 1, 12, 40), false)) > 0);
    }
}
