#pragma once
// The largest tessellation level a net may use, from the GPU's limits and a
// memory budget. No GL here: the passes fill in GpuLimits from the driver.
#include <cstdint>
#include <string>

namespace donut {

struct GpuLimits {
    std::int64_t maxStorageBlockBytes = 0;  // GL_MAX_SHADER_STORAGE_BLOCK_SIZE
    std::int64_t maxWorkGroupsX = 0;        // GL_MAX_COMPUTE_WORK_GROUP_COUNT[0]
    std::int64_t memoryBudgetBytes = 512ll << 20;  // for the surface buffers together
};

inline constexpr int minTessellationLevel = 2;
// N when none is given: the editor's, --tess's.
inline constexpr int defaultTessellationLevel = 33;

// Highest N for a rows x cols net of patches (never below 2 unless the net
// cannot fit at all). An open (clamped) direction has one more vertex row
// (surface_grid.h), counted when openRing / openTube say so.
int maxTessellationLevel(int rows, int cols, const GpuLimits& limits, bool openRing = false, bool openTube = false);

// Empty when N is allowed, else the reason (naming N, the maximum and the
// limit that sets it).
std::string checkTessellationLevel(int level, int rows, int cols, const GpuLimits& limits, bool openRing = false,
                                   bool openTube = false);

}  // namespace donut
