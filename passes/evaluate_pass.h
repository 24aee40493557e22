#pragma once
// The compute pass: evaluates every patch of the net on an N x N grid into
// storage buffers (position, t_u, t_v per unique vertex, laid out as
// engine/surface_grid.h says). Same call shape as donut::CpuEvaluator.
#include "engine/control_net.h"
#include "engine/surface_samples.h"
#include "engine/tessellation_limits.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"
#include "passes/surface_buffers.h"

#include <optional>
#include <string>

namespace donut {

// How a kernel covers the grid and where it reads the net: a property of the
// kernel file, from which the pass sizes its dispatch and picks its inputs.
enum class EvaluateKernelShape {
    // One workgroup of EVALUATE_ROW_GROUP_SIZE invocations per few whole
    // ring rows u, striding along each row; the net in uniform-block bands
    // (evaluate.comp, production).
    rowPerWorkgroup,
    // One invocation per unique vertex, gl_GlobalInvocationID = (tube, ring),
    // EVALUATE_GROUP_SIZE per workgroup; control points and connectivity in
    // storage buffers (evaluate_naive.comp).
    perVertex,
    // One invocation per (global ring row, patch column), sweeping v, same
    // storage-buffer inputs (evaluate_rows_ssbo.comp: the previous production kernel).
    ringRowPerPatchColumn,
};

// The shape of a kernel shipped in shaders/; throws donut::Error for another name.
EvaluateKernelShape knownKernelShape(const std::string& kernel);

struct EvaluatePassDesc {
    std::string shaderDir;
    std::string kernel = "evaluate.comp";  // another kernel with the same outputs (benchmarks)
    std::int64_t memoryBudgetBytes = GpuLimits{}.memoryBudgetBytes;
    std::optional<EvaluateKernelShape> shape = std::nullopt;  // empty: knownKernelShape(kernel)
    int rowGroupSize = 0;  // rowPerWorkgroup invocations per workgroup; 0: chosen for the driver
    int targetWorkgroups = 0;  // rowPerWorkgroup workgroups per dispatch to aim for; 0: chosen for the driver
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
    const SurfaceBuffers& outputs() const { return outputs_; }
    // Binds the three output arrays at their BINDING_* points (for drawing).
    void bindOutputs() const;

    const GpuLimits& limits() const { return limits_; }
    EvaluateKernelShape shape() const { return shape_; }
    int maxLevel(int rows, int cols) const { return maxTessellationLevel(rows, cols, limits_); }

private:
    // Where the rowPerWorkgroup kernel finds the net: rows pre-wrapped and
    // padded, cut into bands that each fit one uniform block.
    struct BandLayout {
        int capacity = 0;     // vec4 slots in the uniform block
        int rowStride = 0;    // points per padded row (cols + 3, aligned)
        int rowsPerBand = 0;  // patch rows per dispatch
    };
    BandLayout bandLayout(int cols) const;
    void uploadNet(const ControlNet& net);
    void uploadBands(const ControlNet& net);
    void allocate(const SurfaceGrid& grid);
    void dispatchBands();
    void bindNetBuffers() const;

    EvaluateKernelShape shape_;
    int rowGroupSize_;
    int targetWorkgroups_;
    gl::Program program_;
    GpuLimits limits_;
    int uniformCapacity_ = 0;    // vec4 slots the kernel's uniform block declares
    int uniformAlignment_ = 1;   // GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT in vec4 slots
    BandLayout bands_;
    gl::Buffer controlPoints_, connectivity_, pointBands_;
    SurfaceBuffers outputs_;
    std::optional<ControlNet> uploadedNet_;
    SurfaceGrid grid_{};
    bool evaluated_ = false;
};

}  // namespace donut
