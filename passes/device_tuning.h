#pragma once
// The device-dependent choices, made here and nowhere else, each with its
// reason: the production evaluation kernel's workgroups (shaders/evaluate.comp
// through EvaluatePass; donut-bench's tuning/ rows time the alternatives,
// scripts/bench-gpu runs them on an NVIDIA machine), the adaptive kernels'
// packing of patches into workgroups (AdaptivePass), and the draw's
// multisampling and level of detail (what is cheap on a GPU can dominate a
// frame on a software rasteriser, and the other way round).
#include <cstdint>
#include <string>
#include <string_view>

namespace donut {

struct EvaluateTuning {
    int rowGroupSize = 32;        // invocations per workgroup (EVALUATE_ROW_GROUP_SIZE; the adaptive kernels' too)
    int targetWorkgroups = 4096;  // workgroups per dispatch to aim for: sets the ring rows per workgroup
    // Ring rows the general kernel's workgroup evaluates at once (NURBS_ROWS_PER_STEP,
    // shaders/evaluate_nurbs.comp), rowGroupSize / this invocations along each.
    int nurbsRowsPerStep = 1;
    std::string device;           // the rule that chose these
    std::string reason;           // why, in one line
};

// Ring rows per workgroup so that `rows` ring rows make about
// `targetWorkgroups` workgroups; at least 1, at most maxRows.
int rowsPerWorkgroup(std::int64_t rows, int targetWorkgroups, int maxRows);

// The choice for a driver, from its GL_VENDOR and GL_RENDERER strings.
EvaluateTuning evaluateTuningFor(std::string_view vendor, std::string_view renderer);
// The choice for the current context.
EvaluateTuning evaluateTuning();

// How the adaptive kernels (passes/adaptive_pass.h) map patches to
// invocations: workgroups of `groupSize`, each patch given `lanes`
// consecutive invocations of one (adaptivePatchLanes), so small patches
// share a workgroup instead of each paying a workgroup's start-up.
struct AdaptiveTuning {
    int groupSize = 32;           // invocations per workgroup (ADAPTIVE_GROUP_SIZE)
    int targetWorkgroups = 4096;  // fewer lanes per patch while a dispatch keeps at least this many workgroups
    int scanGroupSize = 1024;     // the one workgroup of adaptive_scan.comp (ADAPTIVE_SCAN_GROUP_SIZE)
    std::string device;           // the rule that chose these
    std::string reason;           // why, in one line
};

AdaptiveTuning adaptiveTuningFor(std::string_view vendor, std::string_view renderer);
AdaptiveTuning adaptiveTuning();  // for the current context

// Invocations per patch for a net of `patches`: the fewest (a power of two,
// 1 .. groupSize) whose dispatch of one invocation per lane still has at
// least targetWorkgroups workgroups; groupSize (one workgroup per patch)
// when even that has fewer.
int adaptivePatchLanes(std::int64_t patches, int groupSize, int targetWorkgroups);

struct DrawTuning {
    bool softwareRasteriser = false;  // Mesa llvmpipe / softpipe / swrast
    int interactiveSamples = 4;       // multisampling of the editor's frames
    int pictureSamples = 4;           // of single pictures (`donut render`)
    // The draw's level of detail: drawn patch-edge segments of at most about
    // this many pixels (engine/scene/draw_level.h).
    float drawEdgePixels = 2.0f;
    // While a drag or nudge runs, the drawn level is also lowered until the
    // grid has at most this many triangles (engine/scene/draw_level.h); 0: no limit.
    std::int64_t editTriangleBudget = 0;
    // Patches one instance of the grid draws on nets of more than
    // groupPatchesAbove patches (engine/scene/draw_level.h's patchesPerInstance);
    // the seed's 16 are always one an instance, as the seed asks.
    int maxPatchesPerInstance = 1;
    int groupPatchesAbove = 256;
    // A window frame whose docked panel is already on screen presents its
    // view alone, where the window can (WindowContext::canPresentRegion;
    // render/window_present.h).
    bool presentViewOnly = false;
    std::string reason;  // one line for the log
};

DrawTuning drawTuningFor(std::string_view vendor, std::string_view renderer);
DrawTuning drawTuning();  // for the current context

}  // namespace donut
