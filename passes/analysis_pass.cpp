#include "passes/analysis_pass.h"

#include "engine/surface/nurbs_grid.h"
#include "engine/surface/spline_direction.h"
#include "shaders/bindings.h"

#include <glm/mat4x4.hpp>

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

bool AnalysisPass::evaluate(const ControlNet& net, int level) {
    const SurfaceGrid grid = netGrid(net, level);
    const bool sameGrid = grid.rows == grid_.rows && grid.cols == grid_.cols && grid.level == grid_.level &&
                          grid.openRing == grid_.openRing && grid.openTube == grid_.openTube;
    if (sameGrid && net_ && *net_ == net) return false;
    if (!net_ || !(*net_ == net)) upload(net);
    if (!sameGrid || !curvature_) {
        curvature_ = {};  // released before the new one: the peak stays one buffer
        curvature_ = gl::Buffer({"analysis: curvature (K, H, k1, singular)", grid.vertexCount() * sizeof(glm::vec4),
                                 nullptr, GL_DYNAMIC_COPY});
        grid_ = grid;
    }
    const std::vector<glm::ivec4> block{{grid.rows, grid.cols, grid.level, rowStride_},
                                        {grid.openRing ? 1 : 0, grid.openTube ? 1 : 0, int(grid.vertexCount()), 0}};
    uploadVector(dispatch_, "analysis: dispatch (AnalysisDispatch)", block);
    // Everything the kernel reads and writes is bound here (docs/hardening.md's state rule).
    program_.use();
    dispatch_.bindBase(GL_UNIFORM_BUFFER, BINDING_ANALYSIS_DISPATCH);
    points_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ANALYSIS_POINTS);
    bases_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ANALYSIS_BASES);
    curvature_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_SURFACE_CURVATURE);
    glDispatchCompute(GLuint((grid.vertexCount() + EVALUATE_GROUP_SIZE - 1) / EVALUATE_GROUP_SIZE), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    return true;
}

void AnalysisPass::bindForDraw() const { curvature_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_SURFACE_CURVATURE); }

}  // namespace donut
