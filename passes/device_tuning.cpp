#include "passes/device_tuning.h"

#include "passes/gl/gl.h"

#include <algorithm>

namespace donut {

int rowsPerWorkgroup(std::int64_t rows, int targetWorkgroups, int maxRows) {
    return int(std::clamp<std::int64_t>(rows / std::max(1, targetWorkgroups), 1, std::max(1, maxRows)));
}

EvaluateTuning evaluateTuningFor(std::string_view vendor, std::string_view renderer) {
    const auto has = [](std::string_view text, std::string_view word) { return text.find(word) != text.npos; };
    if (has(renderer, "llvmpipe"))
        return {8, 64, "llvmpipe",
                "8 invocations are one 256-bit (AVX2) step of llvmpipe's SIMD loop; about 64 workgroups, because "
                "each costs a start-up on the CPU (one ring row per workgroup ran at half the speed at N = 17..33) "
                "and 64 are plenty for its threads (measured, docs/benchmarks.md)"};
    if (has(vendor, "NVIDIA"))
        return {32, 4096, "NVIDIA",
                "32 invocations are one warp, so a workgroup's neighbouring vec4 stores coalesce; 4096 workgroups "
                "(one ring row each at most sizes) to fill every SM; not yet measured on NVIDIA (scripts/bench-gpu "
                "runs the tuning/ sweep)"};
    if (has(vendor, "AMD") || has(vendor, "ATI") || has(renderer, "Radeon"))
        return {64, 4096, "AMD", "64 invocations are one GCN wavefront (RDNA runs it as two wave32); 4096 workgroups "
                                 "to fill the compute units; not measured"};
    return {32, 4096, "other GPU", "32 invocations, the most common subgroup width; 4096 workgroups; not measured"};
}

EvaluateTuning evaluateTuning() {
    const auto text = [](GLenum name) {
        const auto* value = reinterpret_cast<const char*>(glGetString(name));
        return std::string_view(value ? value : "");
    };
    return evaluateTuningFor(text(GL_VENDOR), text(GL_RENDERER));
}

}  // namespace donut
