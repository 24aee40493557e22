#include "engine/surface/tessellation_limits.h"

#include "engine/surface/surface_grid.h"

#include <fmt/format.h>

#include <algorithm>

namespace donut {

namespace {

struct Need {
    std::int64_t arrayBytes;   // one of the three vertex arrays
    std::int64_t totalBytes;   // vertex arrays + the grid's index buffer
};

Need need(int level, int rows, int cols, bool openRing, bool openTube) {
    const std::int64_t span = level - 1;
    const std::int64_t vertices = (span * rows + (openRing ? 1 : 0)) * (span * cols + (openTube ? 1 : 0));
    const std::int64_t arrayBytes = vertices * 16;
    const std::int64_t indexBytes = span * span * 6 * 4;
    return {arrayBytes, vertices * std::int64_t(bytesPerSurfaceVertex) + indexBytes};
}

// The reason `level` does not fit, or empty.
std::string violation(int level, int rows, int cols, const GpuLimits& limits, bool openRing, bool openTube) {
    const Need n = need(level, rows, cols, openRing, openTube);
    if (limits.maxStorageBlockBytes > 0 && n.arrayBytes > limits.maxStorageBlockBytes)
        return fmt::format("one vertex array would take {} MiB, above the GPU's storage block limit of {} MiB",
                           n.arrayBytes >> 20, limits.maxStorageBlockBytes >> 20);
    if (n.totalBytes > limits.memoryBudgetBytes)
        return fmt::format("the surface buffers would take {} MiB, above the memory budget of {} MiB",
                           n.totalBytes >> 20, limits.memoryBudgetBytes >> 20);
    return {};
}

}  // namespace

int maxTessellationLevel(int rows, int cols, const GpuLimits& limits, bool openRing, bool openTube) {
    int lo = minTessellationLevel, hi = 1 << 16;
    while (lo < hi) {  // largest level without a violation
        const int mid = lo + (hi - lo + 1) / 2;
        if (violation(mid, rows, cols, limits, openRing, openTube).empty()) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

std::string checkTessellationLevel(int level, int rows, int cols, const GpuLimits& limits, bool openRing,
                                   bool openTube) {
    const int maxLevel = maxTessellationLevel(rows, cols, limits, openRing, openTube);
    if (level < minTessellationLevel)
        return fmt::format("tessellation level {} is below the minimum {}", level, minTessellationLevel);
    if (level > maxLevel) {
        return fmt::format("tessellation level {} is above the maximum {} for a {} x {} net: {}", level, maxLevel, rows,
                           cols, violation(level, rows, cols, limits, openRing, openTube));
    }
    return {};
}

}  // namespace donut
