#include "passes/evaluate_pass.h"

#include "engine/error.h"
#include "passes/device_tuning.h"
#include "passes/gpu_limits.h"
#include "shaders/bindings.h"

#include <fmt/format.h>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace donut {

namespace {

// Uniform blocks beyond 64 KiB compile slowly and gain nothing here.
constexpr int maxUniformCapacity = 4096;

GLint glInteger(GLenum name) {
    GLint value = 0;
    glGetIntegerv(name, &value);
    return value;
}

GLuint groupsFor(std::int64_t invocations, std::int64_t groupSize) {
    return GLuint((invocations + groupSize - 1) / groupSize);
}

}  // namespace

namespace {

gl::Program buildProgram(const EvaluatePassDesc& desc, int rowGroupSize, int capacity) {
    const std::string defines =
        fmt::format("#define EVALUATE_ROW_GROUP_SIZE {}\n#define CONTROL_POINT_CAPACITY {}", rowGroupSize, capacity);
    return gl::Program(
        gl::ProgramDesc{"evaluate: evaluate.comp", desc.shaderDir, {{GL_COMPUTE_SHADER, "evaluate.comp", defines}}});
}

}  // namespace

EvaluatePass::EvaluatePass(const EvaluatePassDesc& desc)
    : rowGroupSize_(desc.rowGroupSize > 0 ? desc.rowGroupSize : evaluateTuning().rowGroupSize),
      partialUpdates_(desc.partialUpdates),
      targetWorkgroups_(desc.targetWorkgroups > 0 ? desc.targetWorkgroups : evaluateTuning().targetWorkgroups),
      uniformCapacity_(std::min(maxUniformCapacity, glInteger(GL_MAX_UNIFORM_BLOCK_SIZE) / int(sizeof(glm::vec4)))),
      uniformAlignment_(std::max(1, glInteger(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT) / int(sizeof(glm::vec4)))) {
    program_ = buildProgram(desc, rowGroupSize_, uniformCapacity_);
    limits_ = queryGpuLimits(desc.memoryBudgetBytes);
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
    for (int r = 0; r < net.rows() + 3; ++r)
        for (int c = 0; c < net.cols() + 3; ++c)
            padded[std::size_t(r * layout.rowStride + c)] = glm::vec4(net.at(r, c), 1.0f);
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
    PartialEdit edit;
    edit.moved = movedPoints(*uploadedNet_, net, maxPartialPoints);
    if (edit.moved.empty() || edit.moved.size() > maxPartialPoints) return std::nullopt;
    edit.patches = patchesUsing(net.rows(), net.cols(), edit.moved);
    if (edit.patches.size() > maxPartialRects || 2 * patchCount(edit.patches) > net.patchCount())
        edit.patches = {PatchRect{0, 0, net.rows(), net.cols()}};  // still only the moved points uploaded
    return edit;
}

void EvaluatePass::uploadMovedPoints(const ControlNet& net, const std::vector<int>& moved) {
    // A point of the first 3 rows or columns is also in the padding after
    // the last (uploadBands): up to 4 copies.
    for (int i : moved) {
        const glm::vec4 point(net.point(i), 1.0f);
        const int row = i / net.cols(), col = i % net.cols();
        for (int r = row; r < net.rows() + 3; r += net.rows())
            for (int c = col; c < net.cols() + 3; c += net.cols())
                pointBands_.update(std::size_t(r * bands_.rowStride + c) * sizeof(glm::vec4), sizeof(point), &point);
        uploadedNet_->setPoint(i, net.point(i));
    }
}

void EvaluatePass::uploadNet(const ControlNet& net) {
    uploadBands(net);
    uploadedNet_ = net;
}

void EvaluatePass::allocate(const SurfaceGrid& grid) {
    outputs_.allocate(grid.vertexCount(), "surface");
    grid_ = grid;
}

bool EvaluatePass::upToDate(const ControlNet& net, int level, std::uint64_t revision) const {
    const bool sameGrid = grid_.rows == net.rows() && grid_.cols == net.cols() && grid_.level == level;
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
    if (auto problem = checkTessellationLevel(level, net.rows(), net.cols(), limits_); !problem.empty())
        throw Error(problem);
    const SurfaceGrid grid{net.rows(), net.cols(), level};
    const bool gridChanged = grid.rows != grid_.rows || grid.cols != grid_.cols || grid.level != grid_.level;
    const bool netChanged = !uploadedNet_ || !(*uploadedNet_ == net);
    if (evaluated_ && !gridChanged && !netChanged) return false;
    if (!gridChanged) {
        if (const auto edit = partialEdit(net)) {
            uploadMovedPoints(net, edit->moved);
            dispatchPatches(edit->patches);
            return true;
        }
    }
    if (netChanged) uploadNet(net);
    if (gridChanged) allocate(grid);
    dispatch();
    return true;
}

namespace {

// One dispatch's EvaluateDispatch block (evaluate.comp), std140.
struct DispatchBlock {
    glm::ivec3 grid;
    GLint bandFirstRow;
    glm::ivec2 patchColumns;
    GLint bandRowStride;
    GLint rowsPerGroup;
};
static_assert(sizeof(DispatchBlock) == 32, "std140 layout of evaluate.comp's EvaluateDispatch");

}  // namespace

std::vector<EvaluatePass::BandDispatch> EvaluatePass::bandDispatches(const PatchRect& patches) const {
    // Enough rows per workgroup that one band makes about targetWorkgroups_.
    const std::int64_t rowsInBand = std::int64_t(grid_.span()) * std::min(bands_.rowsPerBand, patches.rows);
    const int rowsPerGroup = rowsPerWorkgroup(rowsInBand, targetWorkgroups_, grid_.span());
    std::vector<BandDispatch> dispatches;
    const int endRow = patches.row + patches.rows;
    for (int first = patches.row; first < endRow; first += bands_.rowsPerBand)
        dispatches.push_back({first, std::min(bands_.rowsPerBand, endRow - first), patches.col,
                              patches.col + patches.cols, rowsPerGroup});
    return dispatches;
}

void EvaluatePass::uploadDispatchBlocks(const std::vector<BandDispatch>& dispatches) {
    const std::size_t stride = dispatchBlockStride();
    std::vector<std::byte> blocks(dispatches.size() * stride);
    for (std::size_t i = 0; i < dispatches.size(); ++i) {
        const BandDispatch& d = dispatches[i];
        const DispatchBlock block{{grid_.rows, grid_.cols, grid_.level}, d.firstRow, {d.firstCol, d.endCol},
                                  bands_.rowStride, d.rowsPerGroup};
        std::memcpy(blocks.data() + i * stride, &block, sizeof(block));
    }
    if (!dispatchBlocks_ || dispatchBlocks_.size() < blocks.size())
        dispatchBlocks_ = gl::Buffer({"evaluate dispatch blocks", std::max(blocks.size(), 64 * stride), nullptr,
                                      GL_DYNAMIC_DRAW});
    dispatchBlocks_.update(0, blocks.size(), blocks.data());
}

std::size_t EvaluatePass::dispatchBlockStride() const {
    const std::size_t alignment = std::size_t(uniformAlignment_) * sizeof(glm::vec4);
    return (sizeof(DispatchBlock) + alignment - 1) / alignment * alignment;
}

void EvaluatePass::dispatch() {
    if (!uploadedNet_) throw Error("EvaluatePass::dispatch before any net was evaluated");
    dispatchPatches({PatchRect{0, 0, grid_.rows, grid_.cols}});
}

void EvaluatePass::dispatchPatches(const std::vector<PatchRect>& patches) {
    std::vector<BandDispatch> dispatches;
    for (const PatchRect& rect : patches) {
        const auto bands = bandDispatches(rect);
        dispatches.insert(dispatches.end(), bands.begin(), bands.end());
    }
    uploadDispatchBlocks(dispatches);
    // Everything the kernel reads and writes is bound here, every time:
    // nothing is assumed about what other passes left bound (docs/hardening.md).
    program_.use();
    outputs_.bindStorage();
    const auto blockBytes = GLsizeiptr(std::size_t(bands_.capacity) * sizeof(glm::vec4));
    for (std::size_t i = 0; i < dispatches.size(); ++i) {
        const BandDispatch& d = dispatches[i];
        const auto bandOffset = GLintptr(std::size_t(d.firstRow) * std::size_t(bands_.rowStride) * sizeof(glm::vec4));
        glBindBufferRange(GL_UNIFORM_BUFFER, BINDING_CONTROL_POINT_BAND, pointBands_.id(), bandOffset, blockBytes);
        glBindBufferRange(GL_UNIFORM_BUFFER, BINDING_EVALUATE_DISPATCH, dispatchBlocks_.id(),
                          GLintptr(i * dispatchBlockStride()), GLsizeiptr(sizeof(DispatchBlock)));
        glDispatchCompute(groupsFor(grid_.span(), d.rowsPerGroup), GLuint(d.bandRows), 1);
    }
    // Later passes read the arrays as storage buffers (vertex fetch) or copy them back.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    evaluated_ = true;
    lastDispatchedPatches_ = patchCount(patches);
}

SurfaceSamples EvaluatePass::readBack() const {
    SurfaceSamples samples;
    samples.grid = grid_;
    outputs_.readInto(samples);
    return samples;
}

}  // namespace donut
