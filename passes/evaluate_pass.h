#pragma once
// The compute pass: evaluates every patch of the net on an N x N grid into
// storage buffers (position, t_u, t_v per unique vertex, laid out as
// engine/surface_grid.h says). Same call shape as donut::CpuEvaluator.
#include "engine/control_net.h"
#include "engine/surface_samples.h"
#include "engine/tessellation_limits.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"

#include <optional>
#include <string>

namespace donut {

struct EvaluatePassDesc {
    std::string shaderDir;
    std::string kernel = "evaluate.comp";  // another kernel with the same interface (benchmarks)
    std::int64_t memoryBudgetBytes = GpuLimits{}.memoryBudgetBytes;
};

class EvaluatePass {
public:
    // Throws donut::Error when the kernel does not compile.
    explicit EvaluatePass(const EvaluatePassDesc& desc);

    // Uploads what changed and dispatches when the net or the level differ
    // from the last call; returns whether it dispatched. Throws donut::Error
    // for a level out of range, leaving the previous surface in place.
    bool evaluate(const ControlNet& net, int level);
    // Dispatches again even if nothing changed (benchmarks).
    void dispatch();

    SurfaceSamples readBack() const;
    const SurfaceGrid& grid() const { return grid_; }
    const gl::Buffer& positions() const { return positions_; }
    const gl::Buffer& tangentsU() const { return tangentsU_; }
    const gl::Buffer& tangentsV() const { return tangentsV_; }
    // Binds the three output arrays at their BINDING_* points (for drawing).
    void bindOutputs() const;

    const GpuLimits& limits() const { return limits_; }
    int maxLevel(int rows, int cols) const { return maxTessellationLevel(rows, cols, limits_); }

private:
    void uploadNet(const ControlNet& net);
    void allocate(const SurfaceGrid& grid);

    gl::Program program_;
    GpuLimits limits_;
    gl::Buffer controlPoints_, connectivity_;
    gl::Buffer positions_, tangentsU_, tangentsV_;
    std::optional<ControlNet> uploadedNet_;
    SurfaceGrid grid_{};
    bool evaluated_ = false;
};

}  // namespace donut
