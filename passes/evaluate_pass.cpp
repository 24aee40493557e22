#include "passes/evaluate_pass.h"

#include "engine/base/error.h"
#include "engine/surface/nurbs_grid.h"
#include "engine/surface/spline_direction.h"
#include "passes/device_tuning.h"
#include "passes/gpu_limits.h"
#include "shaders/bindings.h"

#include <fmt/format.h>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <numeric>

namespace donut {

namespace {

// Uniform blocks beyond 64 KiB compile slowly and gain nothing here.
constexpr int maxUniformCapacity = 4096;

GLint glInteger(GLenum name) {
    GLint value = 0;
    glGetIntegerv(name, &value);
    return value;
}

int roundUp(int value, int step) { return (value + step - 1) / step * step; }

GLuint groupsFor(std::int64_t invocations, std::int64_t groupSize) {
    return GLuint((invocations + groupSize - 1) / groupSize);
}

}  // namespace

namespace {

int rowGroupSizeOf(const EvaluatePassDesc& desc) {
    return desc.rowGroupSize > 0 ? desc.rowGroupSize : evaluateTuning().rowGroupSize;
}

// Ring rows evaluate_nurbs.comp's workgroup takes at once: a divisor of its size.
int nurbsRowsPerStepOf(const EvaluatePassDesc& desc) {
    const int asked = desc.nurbsRowsPerStep > 0 ? desc.nurbsRowsPerStep : evaluateTuning().nurbsRowsPerStep;
    return std::gcd(asked, rowGroupSizeOf(desc));
}

// Control points a uniform block holds on this context (at most maxUniformCapacity).
int uniformCapacityOfContext() {
    return std::min(maxUniformCapacity, glInteger(GL_MAX_UNIFORM_BLOCK_SIZE) / int(sizeof(glm::vec4)));
}

// The NurbsBases block of evaluate_nurbs.comp: a span basis per patch row and
// column of the largest net, and the columns' spans.
constexpr int nurbsPatchCapacity = ControlNet::maxSize;
constexpr std::size_t nurbsBasesBytes = 2 * nurbsPatchCapacity * sizeof(glm::mat4) + nurbsPatchCapacity * sizeof(GLint);

// A band of R patch rows of C columns has at most R (C + 1) / 2 runs, and
// R (C + 3) < the point capacity (bandLayout): half of it always holds them.
int runCapacityFor(int uniformCapacity) { return uniformCapacity / 2; }

}  // namespace

gl::ProgramDesc EvaluatePass::programDesc(const EvaluatePassDesc& desc) {
    const int capacity = uniformCapacityOfContext();
    const std::string defines =
        fmt::format("#define EVALUATE_ROW_GROUP_SIZE {}\n#define CONTROL_POINT_CAPACITY {}\n#define EVALUATE_RUN_CAPACITY {}",
                    rowGroupSizeOf(desc), capacity, runCapacityFor(capacity));
    return {"evaluate: evaluate.comp", desc.shaderDir, {{GL_COMPUTE_SHADER, "evaluate.comp", defines}}};
}

gl::ProgramDesc EvaluatePass::nurbsProgramDesc(const EvaluatePassDesc& desc) {
    const int capacity = uniformCapacityOfContext();
    const std::string defines = fmt::format(
        "#define EVALUATE_ROW_GROUP_SIZE {}\n#define CONTROL_POINT_CAPACITY {}\n#define EVALUATE_RUN_CAPACITY {}\n"
        "#define NURBS_PATCH_CAPACITY {}\n#define NURBS_ROWS_PER_STEP {}",
        rowGroupSizeOf(desc), capacity, runCapacityFor(capacity), nurbsPatchCapacity, nurbsRowsPerStepOf(desc));
    return {"evaluate: evaluate_nurbs.comp", desc.shaderDir, {{GL_COMPUTE_SHADER, "evaluate_nurbs.comp", defines}}};
}

const gl::Program& EvaluatePass::nurbsProgram() {
    if (!nurbsProgram_) {
        if (glInteger(GL_MAX_UNIFORM_BLOCK_SIZE) < GLint(nurbsBasesBytes))
            throw Error(fmt::format("GPU evaluation of NURBS nets needs a uniform block of {} bytes; this GPU allows {}",
                                    nurbsBasesBytes, glInteger(GL_MAX_UNIFORM_BLOCK_SIZE)));
        nurbsProgram_ = gl::Program(nurbsProgramDesc(desc_));
    }
    return *nurbsProgram_;
}

EvaluatePass::EvaluatePass(const EvaluatePassDesc& desc)
    : desc_(desc),
      rowGroupSize_(rowGroupSizeOf(desc)),
      partialUpdates_(desc.partialUpdates),
      targetWorkgroups_(desc.targetWorkgroups > 0 ? desc.targetWorkgroups : evaluateTuning().targetWorkgroups),
      nurbsRowsPerStep_(nurbsRowsPerStepOf(desc)),
      uniformCapacity_(uniformCapacityOfContext()),
      uniformAlignment_(std::max(1, glInteger(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT) / int(sizeof(glm::vec4)))),
      runCapacity_(runCapacityFor(uniformCapacity_)) {
    program_ = gl::Program(programDesc(desc));
    limits_ = queryGpuLimits(desc.memoryBudgetBytes);
}


void EvaluatePass::uploadBases(const ControlNet& net) {
    std::vector<std::byte> block(nurbsBasesBytes);
    auto* rowBases = reinterpret_cast<glm::mat4*>(block.data());
    auto* colBases = rowBases + nurbsPatchCapacity;
    auto* colSpans = reinterpret_cast<GLint*>(colBases + nurbsPatchCapacity);
    for (int r = 0; r < net.patchRows(); ++r)
        rowBases[r] = bezierBasisMatrix(spanBasis(net.uDirection(), net.rows(), net.patchRowSpan(r)));
    for (int c = 0; c < net.patchCols(); ++c) {
        colBases[c] = bezierBasisMatrix(spanBasis(net.vDirection(), net.cols(), net.patchColSpan(c)));
        colSpans[c] = net.patchColSpan(c);
    }
    if (bases_) bases_.update(0, block.size(), block.data());
    else bases_ = gl::Buffer({"nurbs span bases", block.size(), block.data(), GL_DYNAMIC_DRAW});
}

EvaluatePass::BandLayout EvaluatePass::bandLayout(int cols) const {
    BandLayout layout;
    layout.capacity = uniformCapacity_;
    // Padded with 3 wrapped points, and aligned so every band starts at a
    // legal uniform-buffer offset.
    layout.rowStride = (cols + 3 + uniformAlignment_ - 1) / uniformAlignment_ * uniformAlignment_;
    layout.rowsPerBand = layout.capacity / layout.rowStride - 3;
    if (layout.rowsPerBand < 1)
        throw Error(fmt::format("a net with {} columns does not fit the GPU's uniform block of {} points", cols,
                                layout.capacity));
    return layout;
}

void EvaluatePass::uploadBands(const ControlNet& net) {
    const BandLayout layout = bandLayout(net.cols());
    // Rows 0 .. rows+2 (the last 3 wrap to the first), then room for the last
    // band's whole uniform block.
    std::vector<glm::vec4> padded(std::size_t((net.rows() + 3) * layout.rowStride + layout.capacity), glm::vec4(0.0f));
    // The seed's points as (P, 1); any other net's homogeneous: (w P, w).
    const bool general = !net.uniformPeriodic();
    for (int r = 0; r < net.rows() + 3; ++r)
        for (int c = 0; c < net.cols() + 3; ++c)
            padded[std::size_t(r * layout.rowStride + c)] =
                general ? net.homogeneousPoint(net.index(r, c)) : glm::vec4(net.at(r, c), 1.0f);
    const std::size_t bytes = padded.size() * sizeof(glm::vec4);
    const bool sameSize = pointBands_ && pointBands_.size() == bytes;
    if (sameSize) pointBands_.update(0, bytes, padded.data());
    else pointBands_ = gl::Buffer({"control point bands", bytes, padded.data(), GL_DYNAMIC_DRAW});
    bands_ = layout;
}

std::optional<EvaluatePass::PartialEdit> EvaluatePass::partialEdit(const ControlNet& net) const {
    if (!partialUpdates_ || !evaluated_ || !uploadedNet_ || uploadedNet_->rows() != net.rows() ||
        uploadedNet_->cols() != net.cols())
        return std::nullopt;
    // New knots or closures are another grid and other bases; a net that
    // changes kernel (a first weight) is another point format: full passes.
    const bool general = !net.uniformPeriodic();
    // A weight that moves the largest weight past a power of two rescales
    // every homogeneous point (ControlNet::homogeneousPoint): a full pass.
    if (general != general_ || uploadedNet_->uDirection() != net.uDirection() ||
        uploadedNet_->vDirection() != net.vDirection() || uploadedNet_->weightScale() != net.weightScale())
        return std::nullopt;
    PartialEdit edit;
    edit.moved = movedPoints(*uploadedNet_, net, std::size_t(net.pointCount()));
    if (edit.moved.empty()) return std::nullopt;
    edit.runs = general ? patchRunsToEvaluate(net, edit.moved) : patchRunsToEvaluate(net.rows(), net.cols(), edit.moved);
    return edit;
}

void EvaluatePass::uploadMovedPoints(const ControlNet& net, const std::vector<int>& moved) {
    if (moved.size() > maxPointUploads) {
        uploadNet(net);  // one buffer update instead of up to 4 per point
        return;
    }
    // A point of the first 3 rows or columns is also in the padding after
    // the last (uploadBands): up to 4 copies.
    for (int i : moved) {
        const glm::vec4 point = general_ ? net.homogeneousPoint(i) : glm::vec4(net.point(i), 1.0f);
        const int row = i / net.cols(), col = i % net.cols();
        for (int r = row; r < net.rows() + 3; r += net.rows())
            for (int c = col; c < net.cols() + 3; c += net.cols())
                pointBands_.update(std::size_t(r * bands_.rowStride + c) * sizeof(glm::vec4), sizeof(point), &point);
        if (!general_) uploadedNet_->setPoint(i, net.point(i));
    }
    // Weights set one by one could pass through a spread the net refuses.
    if (general_) uploadedNet_ = net;
}

void EvaluatePass::uploadNet(const ControlNet& net) {
    const bool general = !net.uniformPeriodic();
    if (general) {
        nurbsProgram();  // throws before anything changes when it cannot be built
        uploadBases(net);
    }
    general_ = general;
    uploadBands(net);
    uploadedNet_ = net;
}

void EvaluatePass::allocate(const SurfaceGrid& grid) {
    outputs_.allocate(grid.vertexCount(), "surface");
    grid_ = grid;
}

int EvaluatePass::maxLevel(const ControlNet& net) const {
    return maxTessellationLevel(net.patchRows(), net.patchCols(), limits_, net.uDirection().closure == Closure::clamped,
                                net.vDirection().closure == Closure::clamped);
}

bool EvaluatePass::upToDate(const ControlNet& net, int level, std::uint64_t revision) const {
    const bool sameGrid = grid_.rows == net.patchRows() && grid_.cols == net.patchCols() && grid_.level == level &&
                          grid_.openRing == (net.uDirection().closure == Closure::clamped) &&
                          grid_.openTube == (net.vDirection().closure == Closure::clamped);
    return revision != 0 && revision == evaluatedRevision_ && evaluated_ && sameGrid;
}

bool EvaluatePass::evaluate(const ControlNet& net, int level, std::uint64_t revision) {
    if (upToDate(net, level, revision)) return false;
    const bool dispatched = evaluate(net, level);
    evaluatedRevision_ = revision;
    return dispatched;
}

bool EvaluatePass::evaluate(const ControlNet& net, int level) {
    evaluatedRevision_ = 0;  // the net is compared; a caller with a revision sets it again
    if (auto problem = checkTessellationLevel(level, net.patchRows(), net.patchCols(), limits_,
                                              net.uDirection().closure == Closure::clamped,
                                              net.vDirection().closure == Closure::clamped);
        !problem.empty())
        throw Error(problem);
    const SurfaceGrid grid = netGrid(net, level);  // the seed's: {rows, cols, level}, closed
    const bool gridChanged = grid.rows != grid_.rows || grid.cols != grid_.cols || grid.level != grid_.level ||
                             grid.openRing != grid_.openRing || grid.openTube != grid_.openTube;
    const bool netChanged = !uploadedNet_ || !(*uploadedNet_ == net);
    if (evaluated_ && !gridChanged && !netChanged) return false;
    if (!gridChanged) {
        if (const auto edit = partialEdit(net)) {
            uploadMovedPoints(net, edit->moved);
            dispatchRuns(edit->runs);
            updateCreaseSides(net);
            return true;
        }
    }
    if (netChanged) uploadNet(net);
    if (gridChanged) allocate(grid);
    dispatch();
    updateCreaseSides(net);
    return true;
}

void EvaluatePass::updateCreaseSides(const ControlNet& net) {
    // The seed's kind has no repeated knots: nothing to do, nothing bound.
    const CreaseSides sides = general_ ? creaseSides(net, grid_) : CreaseSides{};
    outputs_.setCreaseSides(sides, sides.empty() ? std::vector<glm::vec4>{} : creaseSideTangents(net, grid_, sides));
}

namespace {

// One dispatch's EvaluateDispatch block (evaluate.comp), std140.
struct DispatchBlock {
    glm::ivec3 grid;
    GLint bandFirstRow;
    GLint bandRowStride;
    GLint rowsPerGroup;
    glm::ivec2 open;  // evaluate_nurbs.comp's (openRing, openTube); evaluate.comp's unused
};
static_assert(sizeof(DispatchBlock) == 32, "std140 layout of evaluate.comp's EvaluateDispatch");

}  // namespace

std::vector<EvaluatePass::BandDispatch> EvaluatePass::bandDispatches(const std::vector<PatchRun>& runs) const {
    std::vector<BandDispatch> dispatches;
    for (const PatchRun& run : runs) {  // ordered by row
        // Bands hold point rows: patch row r starts at its span's (the seed's: r).
        const int pointRow = general_ ? uploadedNet_->patchRowSpan(run.row) : run.row;
        const int firstRow = pointRow / bands_.rowsPerBand * bands_.rowsPerBand;
        if (dispatches.empty() || dispatches.back().firstRow != firstRow) dispatches.push_back({firstRow, 1, {}, {}});
        dispatches.back().runs.push_back({pointRow - firstRow, run.firstCol, run.endCol});
        dispatches.back().patchRows.push_back(run.row);
    }
    const std::size_t alignment = std::size_t(uniformAlignment_);  // in ivec4s
    std::size_t runsOffset = 0;
    for (BandDispatch& d : dispatches) {
        // Enough ring rows per workgroup that one band makes about targetWorkgroups_.
        const std::int64_t ringRows = std::int64_t(grid_.span()) * std::int64_t(d.runs.size());
        d.rowsPerGroup = rowsPerWorkgroup(ringRows, targetWorkgroups_, grid_.span());
        // The general kernel's steps of rows: whole ones where the patch has the rows.
        if (general_) d.rowsPerGroup = std::min(roundUp(d.rowsPerGroup, nurbsRowsPerStep_), grid_.span());
        d.runsOffset = runsOffset;
        runsOffset += (d.runs.size() + alignment - 1) / alignment * alignment;
    }
    return dispatches;
}

void EvaluatePass::uploadDispatchBlocks(const std::vector<BandDispatch>& dispatches) {
    const std::size_t stride = dispatchBlockStride();
    std::vector<std::byte> blocks(dispatches.size() * stride);
    std::vector<glm::ivec4> runs(dispatches.back().runsOffset + dispatches.back().runs.size(), glm::ivec4(0));
    for (std::size_t i = 0; i < dispatches.size(); ++i) {
        const BandDispatch& d = dispatches[i];
        const DispatchBlock block{{grid_.rows, grid_.cols, grid_.level}, d.firstRow, bands_.rowStride, d.rowsPerGroup,
                                  {grid_.openRing ? 1 : 0, grid_.openTube ? 1 : 0}};
        std::memcpy(blocks.data() + i * stride, &block, sizeof(block));
        for (std::size_t k = 0; k < d.runs.size(); ++k)
            runs[d.runsOffset + k] = glm::ivec4(d.runs[k].row, d.runs[k].firstCol, d.runs[k].endCol, d.patchRows[k]);
    }
    // Each dispatch binds a whole EvaluateRuns block at its offset: room for the last one's.
    const std::size_t runBufferBytes = (dispatches.back().runsOffset + std::size_t(runCapacity_)) * sizeof(glm::ivec4);
    if (!dispatchBlocks_ || dispatchBlocks_.size() < blocks.size())
        dispatchBlocks_ = gl::Buffer({"evaluate dispatch blocks", std::max(blocks.size(), 64 * stride), nullptr,
                                      GL_DYNAMIC_DRAW});
    if (!dispatchRuns_ || dispatchRuns_.size() < runBufferBytes)
        dispatchRuns_ = gl::Buffer({"evaluate dispatch runs", runBufferBytes, nullptr, GL_DYNAMIC_DRAW});
    dispatchBlocks_.update(0, blocks.size(), blocks.data());
    dispatchRuns_.update(0, runs.size() * sizeof(glm::ivec4), runs.data());
}

std::size_t EvaluatePass::dispatchBlockStride() const {
    const std::size_t alignment = std::size_t(uniformAlignment_) * sizeof(glm::vec4);
    return (sizeof(DispatchBlock) + alignment - 1) / alignment * alignment;
}

void EvaluatePass::dispatch() {
    if (!uploadedNet_) throw Error("EvaluatePass::dispatch before any net was evaluated");
    dispatchRuns(allPatchRuns(grid_.rows, grid_.cols));
}

void EvaluatePass::dispatchRuns(const std::vector<PatchRun>& runs) {
    const std::vector<BandDispatch> dispatches = bandDispatches(runs);
    uploadDispatchBlocks(dispatches);
    // Everything the kernel reads and writes is bound here, every time:
    // nothing is assumed about what other passes left bound (docs/hardening.md).
    (general_ ? *nurbsProgram_ : program_).use();
    outputs_.bindStorage();
    if (general_) glBindBufferRange(GL_UNIFORM_BUFFER, BINDING_NURBS_BASES, bases_.id(), 0, GLsizeiptr(nurbsBasesBytes));
    // An open direction's last patch row writes one ring row more.
    const int ringRows = grid_.span() + (grid_.openRing ? 1 : 0);
    const auto blockBytes = GLsizeiptr(std::size_t(bands_.capacity) * sizeof(glm::vec4));
    for (std::size_t i = 0; i < dispatches.size(); ++i) {
        const BandDispatch& d = dispatches[i];
        const auto bandOffset = GLintptr(std::size_t(d.firstRow) * std::size_t(bands_.rowStride) * sizeof(glm::vec4));
        glBindBufferRange(GL_UNIFORM_BUFFER, BINDING_CONTROL_POINT_BAND, pointBands_.id(), bandOffset, blockBytes);
        glBindBufferRange(GL_UNIFORM_BUFFER, BINDING_EVALUATE_DISPATCH, dispatchBlocks_.id(),
                          GLintptr(i * dispatchBlockStride()), GLsizeiptr(sizeof(DispatchBlock)));
        glBindBufferRange(GL_UNIFORM_BUFFER, BINDING_EVALUATE_RUNS, dispatchRuns_.id(),
                          GLintptr(d.runsOffset * sizeof(glm::ivec4)),
                          GLsizeiptr(std::size_t(runCapacity_) * sizeof(glm::ivec4)));
        glDispatchCompute(groupsFor(ringRows, d.rowsPerGroup), GLuint(d.runs.size()), 1);
    }
    // Later passes read the arrays as storage buffers (vertex fetch) or copy them back.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    evaluated_ = true;
    lastDispatchedPatches_ = patchCount(runs);
}

SurfaceSamples EvaluatePass::readBack() const {
    SurfaceSamples samples;
    samples.grid = grid_;
    outputs_.readInto(samples);
    return samples;
}

}  // namespace donut
