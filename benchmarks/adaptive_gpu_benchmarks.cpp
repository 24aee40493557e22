// adaptive/gpu_*/<net>/D:<tolerance>, adaptive/screen_pass/<net>/px:0.5 and
// adaptive/screen_orbit/<net>/px:0.5 (adaptive_benchmarks.h): the adaptive
// mesh on the GPU against the uniform level meeting the same deviation,
// evaluated and drawn; the screen's pass alone and the editor's frame.
#include "benchmarks/adaptive_benchmarks.h"
#include "benchmarks/bench_session.h"

#include "engine/mesh/surface_mesh.h"
#include "engine/scene/bump_image.h"
#include "engine/scene/orbit_camera.h"
#include "engine/scene/render_config.h"
#include "engine/surface/net_revision.h"
#include "passes/adaptive_pass.h"
#include "passes/device_tuning.h"
#include "passes/evaluate_pass.h"
#include "passes/offscreen_target.h"
#include "passes/surface_pass.h"
#include "render/scene_renderer.h"
#include "testing/sample_nets.h"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <memory>

namespace donut::bench {

namespace {

// The GL objects the rows share (programs compile once per run).
struct AdaptiveGpu {
    explicit AdaptiveGpu(const std::string& shaderDir)
        : device(drawTuning()),
          bump(benchBumpImage()),
          adaptive({shaderDir}), evaluate(EvaluatePassDesc{.shaderDir = shaderDir}), surface({shaderDir}),
          scene({shaderDir, &bump, device.drawEdgePixels}),
          target({"bench adaptive frame", frameWidth, frameHeight, device.interactiveSamples}) {
        surface.setBumpMap(&bump);
    }
    DrawTuning device;
    HeightField bump;
    AdaptivePass adaptive;
    EvaluatePass evaluate;
    SurfacePass surface;
    SceneRenderer scene;
    OffscreenTarget target;
};

AdaptiveGpu& gpu() {
    static std::unique_ptr<AdaptiveGpu> objects;
    if (!objects) objects = std::make_unique<AdaptiveGpu>(session().shaderDir);
    return *objects;
}

OrbitCamera cameraFor(const ControlNet& net) {
    return OrbitCamera::framing(surfaceBounds(net), 30.0f, 35.0f, 40.0f, float(frameWidth) / float(frameHeight));
}

SceneStyle goldStyle() {
    SceneStyle style;
    style.bumpStrength = RenderConfig{}.bump.strength;
    return style;
}

SurfaceDrawParams drawParams(const ControlNet& net) {
    const OrbitCamera camera = cameraFor(net);
    SurfaceDrawParams p;
    p.view = camera.view();
    p.projection = camera.projection(float(frameWidth) / float(frameHeight));
    p.style = goldStyle();
    p.orientation = netOrientation(net);
    return p;
}

void frameOf(AdaptiveGpu& g, const std::function<void()>& draw) {
    g.target.bind();
    glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw();
    glFinish();
}

void benchGpu(benchmark::State& state, const AdaptiveCase& c, const std::string& row) {
    const AdaptiveCaseChoice& choice = choiceFor(c);
    if (choice.uniformLevel == 0) return state.SkipWithError("skipped: no uniform level meets the tolerance");
    AdaptiveGpu& g = gpu();
    const int n = choice.uniformLevel;
    const float orientation = netOrientation(c.net);
    const bool adaptive = row == "gpu_evaluate" || row == "gpu_frame";
    // Evaluated once before timing: the first dispatch compiles.
    if (adaptive) g.adaptive.evaluate(c.net, choice.levels, orientation);
    else g.evaluate.evaluate(c.net, n);
    glFinish();
    const SurfaceDrawParams params = drawParams(c.net);
    if (row == "gpu_evaluate") {
        timeIterations(state, [&] {
            g.adaptive.evaluate(c.net, choice.levels, orientation);
            glFinish();
        });
    } else if (row == "gpu_uniform_evaluate") {
        timeIterations(state, [&] {
            g.evaluate.dispatch();
            glFinish();
        });
    } else if (row == "gpu_frame") {
        frameOf(g, [&] { g.surface.drawAdaptive(g.adaptive, params); });
        timeIterations(state, [&] { frameOf(g, [&] { g.surface.drawAdaptive(g.adaptive, params); }); });
    } else {
        frameOf(g, [&] { g.surface.draw(g.evaluate.buffers(), g.evaluate.grid(), params); });
        timeIterations(state, [&] { frameOf(g, [&] { g.surface.draw(g.evaluate.buffers(), g.evaluate.grid(), params); }); });
    }
    const std::size_t triangles = adaptive ? g.adaptive.stats().triangles
                                           : SurfacePass::triangleCount(g.evaluate.grid());
    state.counters["triangles"] = double(triangles);
    state.counters["min_level"] = adaptive ? choice.levels.minLevel() : n;
    state.counters["max_level"] = adaptive ? choice.levels.maxLevel() : n;
    state.counters["uniform_N"] = n;
    if (row == "gpu_frame" || row == "gpu_uniform_frame") state.counters["samples"] = g.device.interactiveSamples;
}

// The editor's adaptive frame (SceneRenderer::drawAdaptive) as the camera
// orbits 3 degrees a frame: every frame chooses levels on the GPU,
// evaluates and draws.
void benchScreenOrbit(benchmark::State& state, const ControlNet& net, float pixels) {
    AdaptiveGpu& g = gpu();
    OrbitCamera camera = cameraFor(net);
    const SceneStyle style = goldStyle();
    const std::uint64_t revision = nextNetRevision();
    frameOf(g, [&] { g.scene.drawAdaptive(net, revision, camera, frameWidth, frameHeight, style, pixels); });
    AdaptiveStats stats;
    timeIterations(state, [&] {
        camera.orbit(3.0f, 0.0f);
        frameOf(g, [&] { g.scene.drawAdaptive(net, revision, camera, frameWidth, frameHeight, style, pixels); });
    });
    stats = g.scene.adaptiveStats();
    state.counters["triangles"] = double(stats.triangles);
    state.counters["min_level"] = stats.lowestLevel;
    state.counters["max_level"] = stats.highestLevel;
    state.counters["patches"] = net.patchCount();
    state.counters["samples"] = g.device.interactiveSamples;
}

// The adaptive GPU pass alone as the camera orbits 3 degrees a frame
// (AdaptivePass::evaluate for the screen: levels every frame, the mesh when
// a level changed), glFinish, no draw: the compute part of screen_orbit.
void benchScreenPass(benchmark::State& state, const ControlNet& net, float pixels) {
    AdaptiveGpu& g = gpu();
    OrbitCamera camera = cameraFor(net);
    const std::uint64_t revision = nextNetRevision();
    const float orientation = netOrientation(net);
    const auto screen = [&] {
        const float aspect = float(frameWidth) / float(frameHeight);
        return ScreenView{camera.view(), camera.projection(aspect), frameHeight, pixels, camera.nearPlane()};
    };
    // The first evaluation compiles and bounds the net's curvature (once per net).
    g.adaptive.evaluate(net, revision, screen(), orientation);
    glFinish();
    timeIterations(state, [&] {
        camera.orbit(3.0f, 0.0f);
        g.adaptive.evaluate(net, revision, screen(), orientation);
        glFinish();
    });
    const AdaptiveStats stats = g.adaptive.stats();
    state.counters["triangles"] = double(stats.triangles);
    state.counters["min_level"] = stats.lowestLevel;
    state.counters["max_level"] = stats.highestLevel;
    state.counters["patches"] = net.patchCount();
    state.counters["patch_lanes"] = g.adaptive.patchLanes(net.patchCount());
}

}  // namespace

void registerAdaptiveGpuBenchmarks() {
    for (const AdaptiveCase& c : adaptiveCases())
        for (const char* row : {"gpu_evaluate", "gpu_uniform_evaluate", "gpu_frame", "gpu_uniform_frame"})
            benchmark::RegisterBenchmark(fmt::format("adaptive/{}/{}/D:{}", row, c.name, c.tolerance).c_str(),
                                         [&c, row = std::string(row)](benchmark::State& state) {
                                             benchGpu(state, c, row);
                                         })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
    static const std::vector<std::pair<std::string, ControlNet>> orbitNets = {
        {"default_4x4", ControlNet::defaultDonut()}, {"wobbly_16x16", wobblyTorus(16, 16)},
        {"wobbly_64x64", wobblyTorus(64, 64)}};
    for (const auto& [name, net] : orbitNets) {
        benchmark::RegisterBenchmark(fmt::format("adaptive/screen_pass/{}/px:0.5", name).c_str(),
                                     [&net = net](benchmark::State& state) { benchScreenPass(state, net, 0.5f); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(fmt::format("adaptive/screen_orbit/{}/px:0.5", name).c_str(),
                                     [&net = net](benchmark::State& state) { benchScreenOrbit(state, net, 0.5f); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
}

}  // namespace donut::bench
