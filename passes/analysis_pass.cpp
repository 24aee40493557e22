#include "passes/analysis_pass.h"

#include "engine/surface/nurbs_grid.h"
#include "engine/surface/spline_direction.h"
#include "passes/evaluate_pass.h"
#include "shaders/bindings.h"

#include <glm/mat4x4.hpp>

#include <algorithm>

namespace donut {

namespace {

// analysis_evaluate.comp's SpanBasisBezier, std430.
struct SpanBasisBezier {
    glm::mat4 bezier;
    glm::ivec4 span;
};
static_assert(sizeof(SpanBasisBezier) == 80, "std430 layout of analysis_evaluate.comp's SpanBasisBezier");

template <class T>
void uploadVector(gl::Buffer& buffer, const char* label, const std::vector<T>& data) {
    const std::size_t bytes = data.size() * sizeof(T);
    if (buffer && buffer.size() == bytes) buffer.update(0, bytes, data.data());
    else buffer = gl::Buffer({label, bytes, data.data(), GL_DYNAMIC_DRAW});
}

}  // namespace

gl::ProgramDesc AnalysisPass::programDesc(const std::string& shaderDir) {
    return {"analysis: analysis_evaluate.comp", shaderDir, {{GL_COMPUTE_SHADER, "analysis_evaluate.comp", ""}}};
}

AnalysisPass::AnalysisPass(const std::string& shaderDir) : program_(programDesc(shaderDir)) {}

void AnalysisPass::upload(const ControlNet& net) {
    // Rows and columns padded with 3 wrapped points (a periodic span's last
    // points are the first ones again); homogeneous (s w P, s w: ControlNet::homogeneousPoint).
    rowStride_ = net.cols() + 3;
    std::vector<glm::vec4> points;
    points.reserve(std::size_t((net.rows() + 3) * rowStride_));
    for (int r = 0; r < net.rows() + 3; ++r)
        for (int c = 0; c < rowStride_; ++c) points.push_back(net.homogeneousPoint(net.index(r, c)));
    std::vector<SpanBasisBezier> bases;
    for (int r = 0; r < net.patchRows(); ++r)
        bases.push_back({bezierBasisMatrix(spanBasis(net.uDirection(), net.rows(), net.patchRowSpan(r))),
                         glm::ivec4(net.patchRowSpan(r), 0, 0, 0)});
    for (int c = 0; c < net.patchCols(); ++c)
        bases.push_back({bezierBasisMatrix(spanBasis(net.vDirection(), net.cols(), net.patchColSpan(c))),
                         glm::ivec4(net.patchColSpan(c), 0, 0, 0)});
    uploadVector(points_, "analysis: homogeneous points", points);
    uploadVector(bases_, "analysis: span bases", bases);
    net_ = net;
}

std::optional<std::vector<PatchRun>> AnalysisPass::partialRuns(const ControlNet& net,
                                                               const std::vector<int>& moved) const {
    // New knots or closures are other bases; a new weight scale changes every homogeneous point.
    if (!net_ || !curvature_ || net_->rows() != net.rows() || net_->cols() != net.cols() ||
        net_->uDirection() != net.uDirection() || net_->vDirection() != net.vDirection() ||
        net_->weightScale() != net.weightScale())
        return std::nullopt;
    return patchRunsToEvaluate(net, moved);
}

void AnalysisPass::uploadMovedPoints(const ControlNet& net, const std::vector<int>& moved) {
    if (moved.size() > EvaluatePass::maxPointUploads) {
        upload(net);  // one buffer update instead of up to 4 per point
        return;
    }
    // A point of the first 3 rows or columns is also in the padding after the last: up to 4 copies.
    for (const int i : moved) {
        const glm::vec4 point = net.homogeneousPoint(i);
        for (int r = i / net.cols(); r < net.rows() + 3; r += net.rows())
            for (int c = i % net.cols(); c < rowStride_; c += net.cols())
                points_.update(std::size_t(r * rowStride_ + c) * sizeof(glm::vec4), sizeof(point), &point);
    }
    net_ = net;
}

bool AnalysisPass::evaluate(const ControlNet& net, int level, std::uint64_t revision) {
    const SurfaceGrid grid = netGrid(net, level);
    const bool sameGrid = grid.rows == grid_.rows && grid.cols == grid_.cols && grid.level == grid_.level &&
                          grid.openRing == grid_.openRing && grid.openTube == grid_.openTube && bool(curvature_);
    // Most frames change nothing: the revision says so without comparing the nets.
    if (sameGrid && revision != 0 && revision == revision_) return false;
    revision_ = revision;
    const std::vector<int> moved =
        net_ && net_->rows() == net.rows() && net_->cols() == net.cols()
            ? movedPoints(*net_, net, std::size_t(net.pointCount()))
            : std::vector<int>{};
    const bool netChanged = !net_ || !moved.empty() || !(*net_ == net);
    if (sameGrid && !netChanged) return false;
    if (sameGrid) {
        if (auto runs = partialRuns(net, moved)) {
            uploadMovedPoints(net, moved);
            dispatchRuns(*runs);
            writeCreaseSides(net, creaseSides(net, grid_));
            return true;
        }
    }
    if (netChanged) upload(net);
    const CreaseSides sides = creaseSides(net, grid);
    const std::size_t bytes = (grid.vertexCount() + sides.vertices.size()) * sizeof(glm::vec4);
    if (!sameGrid || curvature_.size() != bytes) {
        curvature_ = {};  // released before the new one: the peak stays one buffer
        curvature_ = gl::Buffer({"analysis: curvature (K, H, k1, singular)", bytes, nullptr, GL_DYNAMIC_COPY});
        grid_ = grid;
    }
    dispatchRuns(allPatchRuns(grid.rows, grid.cols));
    writeCreaseSides(net, sides);
    return true;
}

void AnalysisPass::writeCreaseSides(const ControlNet& net, const CreaseSides& sides) {
    sideCount_ = sides.vertices.size();
    if (sides.empty()) return;
    const std::vector<glm::vec4> values = creaseSideCurvature(net, grid_, sides);
    curvature_.update(grid_.vertexCount() * sizeof(glm::vec4), values.size() * sizeof(glm::vec4), values.data());
}

std::vector<glm::vec4> AnalysisPass::readBack() const {
    std::vector<glm::vec4> values = curvature_.read<glm::vec4>();
    values.resize(grid_.vertexCount());
    return values;
}

std::vector<glm::vec4> AnalysisPass::readBackCreaseSides() const {
    std::vector<glm::vec4> values = curvature_.read<glm::vec4>();
    values.erase(values.begin(), values.begin() + std::ptrdiff_t(grid_.vertexCount()));
    return values;
}

void AnalysisPass::dispatchRuns(const std::vector<PatchRun>& runs) {
    const SurfaceGrid& grid = grid_;
    const int span = grid.span();
    // Each run's vertices as the grid owns them: the last patch of an open
    // direction also has the closing row (column).
    std::vector<glm::ivec4> regions;
    int largest = 0;
    for (const PatchRun& run : runs) {
        const int rows = span + (grid.openRing && run.row == grid.rows - 1 ? 1 : 0);
        const int cols = run.patchCount() * span + (grid.openTube && run.endCol == grid.cols ? 1 : 0);
        regions.emplace_back(run.row * span, rows, run.firstCol * span, cols);
        largest = std::max(largest, rows * cols);
    }
    const std::vector<glm::ivec4> block{{grid.rows, grid.cols, grid.level, rowStride_},
                                        {grid.openRing ? 1 : 0, grid.openTube ? 1 : 0, int(grid.vertexCount()), 0}};
    uploadVector(dispatch_, "analysis: dispatch (AnalysisDispatch)", block);
    uploadVector(regions_, "analysis: regions of the dispatch (AnalysisRegions)", regions);
    // Everything the kernel reads and writes is bound here (docs/hardening.md's state rule).
    program_.use();
    dispatch_.bindBase(GL_UNIFORM_BUFFER, BINDING_ANALYSIS_DISPATCH);
    points_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ANALYSIS_POINTS);
    bases_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ANALYSIS_BASES);
    regions_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ANALYSIS_REGIONS);
    curvature_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_SURFACE_CURVATURE);
    glDispatchCompute(GLuint((largest + EVALUATE_GROUP_SIZE - 1) / EVALUATE_GROUP_SIZE), GLuint(regions.size()), 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    lastDispatchedPatches_ = patchCount(runs);
}

void AnalysisPass::bindForDraw() const { curvature_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_SURFACE_CURVATURE); }

}  // namespace donut
