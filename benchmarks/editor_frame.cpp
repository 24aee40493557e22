#include "benchmarks/editor_frame.h"

#include "benchmarks/bench_session.h"

#include "app/data_dirs.h"
#include "editor/app/editor_renderer.h"
#include "editor/core/editor.h"
#include "engine/scene/bump_image.h"
#include "passes/device_tuning.h"
#include "passes/offscreen_target.h"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <chrono>
#include <memory>

namespace donut::bench {

namespace {

struct EditorFrame {
    explicit EditorFrame(const std::string& shaderDir)
        : device(drawTuning()),
          bump(benchBumpImage()),
          renderer({shaderDir, &bump, {0.12f, 0.12f, 0.14f}, device.drawEdgePixels}),
          target({"bench editor frame", frameWidth, frameHeight, device.interactiveSamples}) {}

    DrawTuning device;
    Logger log{[](LogLevel, std::string_view) {}, LogLevel::error};
    HeightField bump;
    editor::EditorRenderer renderer;
    OffscreenTarget target;
};

EditorFrame& editorFrame() {
    static std::unique_ptr<EditorFrame> frame;
    if (!frame) frame = std::make_unique<EditorFrame>(session().shaderDir);
    return *frame;
}

// level 0: the largest the GPU takes for the default net.
void benchEditorFrame(benchmark::State& state, int requestedLevel) {
    EditorFrame& f = editorFrame();
    editor::EditorSettings settings;
    settings.viewport = {frameWidth, frameHeight};
    editor::Editor editor(ControlNet::defaultDonut(), settings, f.log);
    f.renderer.prepare(editor);  // learns the GPU's maximum N
    const int level = requestedLevel > 0 ? requestedLevel : editor.levels().maxLevel();
    if (!editor.levels().setLevel(level)) {
        state.SkipWithError(fmt::format("N = {} is above this GPU's maximum {}", level, editor.levels().maxLevel()).c_str());
        return;
    }
    f.renderer.prepare(editor);
    f.target.bind();
    f.renderer.draw(editor);  // the first draw at a level compiles and allocates
    glFinish();
    for (auto _ : state) {
        editor.view().camera().orbit(3.0f, 0.0f);
        const auto start = std::chrono::steady_clock::now();
        f.renderer.prepare(editor);
        f.target.bind();
        f.renderer.draw(editor);
        glFinish();
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    state.counters["N"] = level;
    state.counters["drawn_level"] = f.renderer.lastDraw().drawn;
    state.counters["triangles_drawn"] = double(f.renderer.triangleCount());
    state.counters["samples"] = f.device.interactiveSamples;
    state.counters["frames_per_second"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

// A held move (Up held on point 0, as the window's nudge): every frame moves
// the net, re-evaluates at the drawn level and draws in `mode`; the nudge is
// inside the timing, as in the window's frame.
void benchHeldMove(benchmark::State& state, int level, SurfaceShading mode) {
    EditorFrame& f = editorFrame();
    editor::EditorSettings settings;
    settings.viewport = {frameWidth, frameHeight};
    editor::Editor editor(ControlNet::defaultDonut(), settings, f.log);
    f.renderer.prepare(editor);
    editor.levels().setLevel(level);
    editor.display().surface.shading = mode;
    editor.selector().select(0);
    f.target.bind();
    f.renderer.prepare(editor);
    f.renderer.draw(editor);  // compiles and allocates, the range formed at rest
    glFinish();
    int step = 0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        // Up and back every 60 frames, so the net stays the donut.
        editor.gestures().nudge({0.0f, (step++ / 60) % 2 == 0 ? 0.01f : -0.01f, 0.0f}, false);
        f.renderer.prepare(editor);
        f.target.bind();
        f.renderer.draw(editor);
        glFinish();
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    editor.gestures().endNudge();
    state.counters["N"] = level;
    state.counters["drawn_level"] = f.renderer.lastDraw().drawn;
    state.counters["frames_per_second"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

void registerEditorFrameBenchmarks() {
    // The held move in gold and in two analysis modes (docs/analysis.md, "Speed during edits").
    for (const SurfaceShading mode : {SurfaceShading::shaded, SurfaceShading::zebra, SurfaceShading::gaussian})
        benchmark::RegisterBenchmark(fmt::format("frame/editor_{}x{}/patches:16/N:33/held_move/shading:{}", frameWidth, frameHeight,
                                                 surfaceShadingModes[std::size_t(mode)].name)
                                         .c_str(),
                                     [mode](benchmark::State& state) { benchHeldMove(state, 33, mode); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    for (int level : {9, 33, 65, 129, 257, 0}) {
        const std::string n = level > 0 ? std::to_string(level) : "max";
        benchmark::RegisterBenchmark(fmt::format("frame/editor_{}x{}/patches:16/N:{}", frameWidth, frameHeight, n).c_str(),
                                     [level](benchmark::State& state) { benchEditorFrame(state, level); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
}

}  // namespace donut::bench
