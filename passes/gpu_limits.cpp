#include "passes/gpu_limits.h"

#include "passes/gl/gl.h"

namespace donut {

GpuLimits queryGpuLimits(std::int64_t memoryBudgetBytes) {
    GpuLimits limits;
    GLint64 blockBytes = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &blockBytes);
    GLint groups = 0;
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &groups);
    limits.maxStorageBlockBytes = blockBytes;
    limits.maxWorkGroupsX = groups;
    limits.memoryBudgetBytes = memoryBudgetBytes;
    return limits;
}

}  // namespace donut
