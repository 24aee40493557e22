#include "passes/device_tuning.h"

#include "passes/gl/gl.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace donut {

int rowsPerWorkgroup(std::int64_t rows, int targetWorkgroups, int maxRows) {
    return int(std::clamp<std::int64_t>(rows / std::max(1, targetWorkgroups), 1, std::max(1, maxRows)));
}

EvaluateTuning evaluateTuningFor(std::string_view vendor, std::string_view renderer) {
    const auto has = [](std::string_view text, std::string_view word) { return text.find(word) != text.npos; };
    if (has(renderer, "llvmpipe"))
        return {8, 64, 4, "llvmpipe",
                "8 invocations are one 256-bit (AVX2) step of llvmpipe's SIMD loop; about 64 workgroups, because "
                "each costs a start-up on the CPU (one ring row per workgroup ran at half the speed at N = 17..33) "
                "and 64 are plenty for its threads; the general kernel evaluates 4 ring rows at once, 2 invocations "
                "along each, so each lane's per-patch set-up serves 4 rows (256 patches at N = 33: 1.56x -> 1.1x "
                "the seed kernel's time; 8 rows, a lane a row storing a row apart from the next: 1.56x at N = 129) "
                "(measured, docs/benchmarks.md)"};
    if (has(vendor, "NVIDIA"))
        return {32, 4096, 1, "NVIDIA",
                "32 invocations are one warp, so a workgroup's neighbouring vec4 stores coalesce; 4096 workgroups "
                "(one ring row each at most sizes) to fill every SM; not yet measured on NVIDIA (scripts/bench-gpu "
                "runs the tuning/ sweep)"};
    if (has(vendor, "AMD") || has(vendor, "ATI") || has(renderer, "Radeon"))
        return {64, 4096, 1, "AMD", "64 invocations are one GCN wavefront (RDNA runs it as two wave32); 4096 "
                                    "workgroups to fill the compute units; not measured"};
    return {32, 4096, 1, "other GPU", "32 invocations, the most common subgroup width; 4096 workgroups; not measured"};
}

int adaptivePatchLanes(std::int64_t patches, int groupSize, int targetWorkgroups) {
    int lanes = groupSize;
    // Halving the lanes halves the workgroups: stop before there are too few to fill the device.
    while (lanes > 1 && patches * (lanes / 2) / groupSize >= targetWorkgroups) lanes /= 2;
    return lanes;
}

AdaptiveTuning adaptiveTuningFor(std::string_view vendor, std::string_view renderer) {
    const EvaluateTuning evaluate = evaluateTuningFor(vendor, renderer);
    if (evaluate.device == "llvmpipe")
        return {8, 64, 128, "llvmpipe",
                "8 invocations are one AVX2 step; every workgroup costs a start-up on the CPU and llvmpipe runs each "
                "lane's buffer loads one by one, so spreading a small patch over lanes gains nothing: patches share "
                "workgroups down to one invocation each while a dispatch keeps 64 workgroups for its threads "
                "(a 64 x 64 net: 512 workgroups, not 4096; its pass 46.5 -> 15.7 ms under load 4). The scan's one "
                "workgroup runs on one thread, where each barrier switches between its SIMD steps: 128 invocations "
                "(16 steps) scanned 4096 patches in 0.25 .. 0.5 ms, 1024 in 0.4 .. 3.8 (measured, docs/adaptive.md)"};
    // A GPU: the evaluation's width (one warp or wavefront), one workgroup per patch until the net has
    // more patches than the device has room for workgroups; not measured.
    return {evaluate.rowGroupSize, evaluate.targetWorkgroups, 1024, evaluate.device,
            "the evaluation kernel's width and workgroup target (" + evaluate.device + "); not measured"};
}

namespace {

std::string_view glText(GLenum name) {
    const auto* value = reinterpret_cast<const char*>(glGetString(name));
    return std::string_view(value ? value : "");
}

bool contains(std::string_view haystack, std::string_view needle) {
    std::string lower(haystack);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return lower.find(needle) != std::string::npos;
}

}  // namespace

EvaluateTuning evaluateTuning() { return evaluateTuningFor(glText(GL_VENDOR), glText(GL_RENDERER)); }
AdaptiveTuning adaptiveTuning() { return adaptiveTuningFor(glText(GL_VENDOR), glText(GL_RENDERER)); }

DrawTuning drawTuningFor(std::string_view, std::string_view renderer) {
    DrawTuning p;
    p.softwareRasteriser = contains(renderer, "llvmpipe") || contains(renderer, "softpipe") || contains(renderer, "swrast") ||
                           contains(renderer, "software");
    if (!p.softwareRasteriser) {
        // A GPU resolves 4x MSAA in fixed-function hardware and shades 2 x 2
        // quads: edges of about 2 px keep the quads mostly covered.
        p.reason = "GPU: 4x MSAA, drawn edges up to 2 px";
        return p;
    }
    // llvmpipe sets up, bins and shades each triangle on the CPU, in whole
    // 4 x 4 pixel blocks: its frame pays per triangle more than per pixel.
    // Measured offscreen at 1280 x 720 (donut-bench frame/editor), the same
    // pixels shaded: 4.5 ms with 2 048 triangles (N = 9), 12.8 ms with
    // 32 768 (N = 33). Shading is per pixel from interpolated tangents, so a
    // coarser grid changes the silhouette only: 24 px segments of the default
    // donut's outer rim (radius ~220 px at 1280 x 720) deviate from the curve
    // by 24^2 / (8 * 220) = 0.33 px, and `donut render --tess 65` drawn at 25
    // differs from the exact draw by a mean of 0.14/255 (the golden images
    // allow 0.5). Multisampling multiplies rasterising and depth work by the
    // sample count and adds a resolve on the CPU: the editor draws one
    // sample, pictures keep 4.
    p.interactiveSamples = 1;
    p.pictureSamples = 4;
    p.drawEdgePixels = 24.0f;
    // One level for every patch: a held move of a 256-point selection of a
    // 64 x 64 net stretches a few patches until the level asked is 9 (524 288
    // triangles, about 150 ms a frame here); while editing, the grid stays
    // within 8 192 triangles: level 2 on 4 096 patches (one quad each, edges
    // of about 22 px around the ring at 1280 x 720, within drawEdgePixels),
    // 5 on a 16 x 16 net, 17 on the seed's 4 x 4 (24 px edges ask about 13
    // at rest). Against 32 768 (level 3 on 4 096 patches) the held
    // move went from 19.9 to 16.2 ms median on the quiet machine; measured:
    // docs/editor.md.
    p.editTriangleBudget = 8192;
    // llvmpipe's draw module runs its vertex pipeline once per instance, on
    // the thread that also bins every triangle before the raster threads
    // start. 64 patches an instance (a 64 x 64 net: one patch row) instead of
    // one: the held move above 20.7 -> 19.6 ms median (quiet machine, two
    // runs each); the triangles are the same.
    p.maxPatchesPerInstance = 64;
    // Under X, llvmpipe's swap sends every pixel of the window to the X
    // server, and a frame copies the cached panel into the window with its
    // blitter (a draw on the CPU: about 0.8 ms at 1280 x 720). With the panel
    // already on screen, a frame that presents only its view
    // (GLX_MESA_copy_sub_buffer) does neither. Orbit replays in a 1280 x 720
    // window, medians in interleaved pairs: the default donut 5.31 -> 4.94 ms
    // (four pairs), the 64 x 64 adaptive orbit 15.27 -> 15.00 (six) and
    // 12.89 -> 12.72 (eight, a faster minute). Not on a GPU: there the copy is
    // nearly free, and a sub-buffer copy is not synchronised to the display
    // as a swap is.
    p.presentViewOnly = true;
    p.reason = "software rasteriser: 1 sample while editing (4 in pictures), drawn edges up to 24 px, at most 8192 "
               "triangles while editing, up to 64 patches an instance on nets of over 256, a frame presents its view "
               "alone while the panel on screen is unchanged";
    return p;
}

DrawTuning drawTuning() { return drawTuningFor(glText(GL_VENDOR), glText(GL_RENDERER)); }

}  // namespace donut
