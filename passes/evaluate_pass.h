#pragma once
// The compute pass: evaluates every patch of the net on an N x N grid into
// storage buffers (position, t_u, t_v per unique vertex, laid out as
// engine/surface/surface_grid.h says). Same call shape as donut::CpuEvaluator.
// When some control points moved since the last call (a drag, a nudge, a
// transform of a selection of any size), the production kernel re-evaluates
// only the patches that use them (engine/surface/edit_region.h), bit for bit what a
// full pass writes there. Any net ControlNet accepts: the seed's kind
// (uniform, periodic, non-rational) by shaders/evaluate.comp, every other by
// shaders/evaluate_nurbs.comp (homogeneous points, per-patch span bases, the
// quotient rule), into netGrid()'s layout (open where clamped). A net with
// an interior triple knot also gets its crease sides (SurfaceBuffers), the
// tangents of the patches before each crease line, after every dispatch.
#include "engine/surface/control_net.h"
#include "engine/surface/edit_region.h"
#include "engine/surface/surface_samples.h"
#include "engine/surface/tessellation_limits.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"
#include "passes/surface_buffers.h"

#include <cstdint>
#include <optional>
#include <string>

namespace donut {

// The kernel, shaders/evaluate.comp: one workgroup of EVALUATE_ROW_GROUP_SIZE
// invocations per few whole ring rows u, striding along each row; the net in
// uniform-block bands. (donut-bench keeps the earlier kernels as evaluators of
// its own, benchmarks/storage_kernel_evaluator.h.)
struct EvaluatePassDesc {
    std::string shaderDir;
    std::int64_t memoryBudgetBytes = GpuLimits{}.memoryBudgetBytes;
    int rowGroupSize = 0;  // invocations per workgroup; 0: chosen for the driver
    int targetWorkgroups = 0;  // workgroups per dispatch to aim for; 0: chosen for the driver
    // Ring rows the general kernel's workgroup evaluates at once; 0: chosen
    // for the driver. Made to divide the workgroup size.
    int nurbsRowsPerStep = 0;
    // Re-evaluate only the patches around moved points; false: every change
    // is a full pass (a reference for tests).
    bool partialUpdates = true;
};

class EvaluatePass {
public:
    // Up to maxPointUploads moved points (symmetric editing moves up to 16)
    // are uploaded one by one; more, and the whole net is uploaded at once.
    // Either way only the runs of patches that use them are dispatched, one
    // dispatch per band, unless they cover most of the net
    // (patchRunsToEvaluate).
    static constexpr std::size_t maxPointUploads = 64;

    // Throws donut::Error when the kernel does not compile.
    explicit EvaluatePass(const EvaluatePassDesc& desc);
    // The program it builds on the current context (program_test compiles it).
    static gl::ProgramDesc programDesc(const EvaluatePassDesc& desc);
    // The general kernel's, built on the first net that is not the seed's kind.
    static gl::ProgramDesc nurbsProgramDesc(const EvaluatePassDesc& desc);

    // Uploads what changed and dispatches when the net or the level differ
    // from the last call; returns whether it dispatched. Throws donut::Error
    // for a level out of range, leaving the previous surface in place.
    bool evaluate(const ControlNet& net, int level);
    // The same, keyed by the net's revision (engine/surface/net_revision.h): the
    // revision of the last call at the same level returns at once, without
    // looking at the net; a new one compares with the uploaded net only to
    // find which points moved. 0 is no revision: the net is compared.
    bool evaluate(const ControlNet& net, int level, std::uint64_t revision);
    // True when that call would return at once (revision 0 never is).
    bool upToDate(const ControlNet& net, int level, std::uint64_t revision) const;
    // Dispatches a full pass again even if nothing changed (benchmarks).
    void dispatch();
    // Patches the last dispatch evaluated: all of them for a full pass, fewer
    // when only the patches using moved points were re-evaluated.
    int lastDispatchedPatches() const { return lastDispatchedPatches_; }

    SurfaceSamples readBack() const;
    // The evaluated surface, as SurfacePass draws it.
    const SurfaceGrid& grid() const { return grid_; }
    const SurfaceBuffers& buffers() const { return outputs_; }

    int maxLevel(int rows, int cols) const { return maxTessellationLevel(rows, cols, limits_); }
    // The same for a net of any kind: its patches, and the closing rows of clamped directions.
    int maxLevel(const ControlNet& net) const;

private:
    // Where the rowPerWorkgroup kernel finds the net: rows pre-wrapped and
    // padded, cut into bands that each fit one uniform block.
    struct BandLayout {
        int capacity = 0;     // vec4 slots in the uniform block
        int rowStride = 0;    // points per padded row (cols + 3, aligned)
        int rowsPerBand = 0;  // patch rows per dispatch
    };
    // The moved points of an edit and the patch runs to dispatch.
    struct PartialEdit {
        std::vector<int> moved;
        std::vector<PatchRun> runs;
    };
    BandLayout bandLayout(int cols) const;
    void uploadNet(const ControlNet& net);
    void uploadBands(const ControlNet& net);
    void uploadBases(const ControlNet& net);
    const gl::Program& nurbsProgram();
    // Empty when there is nothing to re-evaluate in part: no net yet, another size, or partial updates off.
    std::optional<PartialEdit> partialEdit(const ControlNet& net) const;
    void uploadMovedPoints(const ControlNet& net, const std::vector<int>& moved);
    void allocate(const SurfaceGrid& grid);
    // The crease sides of the grid just evaluated (engine/surface/crease_sides.h), on the CPU.
    void updateCreaseSides(const ControlNet& net);
    // One glDispatchCompute: the runs of one band (rows relative to the
    // band's first), one workgroup row per run; they start at runsOffset
    // (ivec4s, aligned) in dispatchRuns_.
    struct BandDispatch {
        int firstRow = 0, rowsPerGroup = 1;  // firstRow: a point row
        std::vector<PatchRun> runs;          // row: its span less firstRow
        std::vector<int> patchRows;          // each run's patch row
        std::size_t runsOffset = 0;
    };
    void dispatchRuns(const std::vector<PatchRun>& runs);
    std::vector<BandDispatch> bandDispatches(const std::vector<PatchRun>& runs) const;
    // Writes every dispatch's EvaluateDispatch block into dispatchBlocks_ and
    // its runs into dispatchRuns_.
    void uploadDispatchBlocks(const std::vector<BandDispatch>& dispatches);
    std::size_t dispatchBlockStride() const;

    EvaluatePassDesc desc_;
    int rowGroupSize_;
    bool partialUpdates_;
    int targetWorkgroups_;
    int nurbsRowsPerStep_;
    gl::Program program_;
    std::optional<gl::Program> nurbsProgram_;
    bool general_ = false;  // the uploaded net goes to evaluate_nurbs.comp
    gl::Buffer bases_;      // its NurbsBases block
    GpuLimits limits_;
    int uniformCapacity_ = 0;    // vec4 slots the kernel's uniform block declares
    int uniformAlignment_ = 1;   // GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT in vec4 slots
    BandLayout bands_;
    gl::Buffer pointBands_;
    gl::Buffer dispatchBlocks_;  // one EvaluateDispatch block per dispatch, at aligned offsets
    gl::Buffer dispatchRuns_;    // one EvaluateRuns block per dispatch, at aligned offsets
    int runCapacity_ = 0;        // runs the kernel's EvaluateRuns block declares
    SurfaceBuffers outputs_;
    std::optional<ControlNet> uploadedNet_;
    std::uint64_t evaluatedRevision_ = 0;  // of the net evaluated last, 0: unknown
    SurfaceGrid grid_{};
    bool evaluated_ = false;
    int lastDispatchedPatches_ = 0;
};

}  // namespace donut
