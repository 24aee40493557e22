#include "passes/evaluate_pass.h"

#include "engine/error.h"
#include "passes/gpu_limits.h"
#include "shaders/bindings.h"

#include <fmt/format.h>
#include <glm/vec4.hpp>

namespace donut {

EvaluatePass::EvaluatePass(const EvaluatePassDesc& desc)
    : program_(gl::ProgramDesc{"evaluate: " + desc.kernel, desc.shaderDir, {{GL_COMPUTE_SHADER, desc.kernel, ""}}}),
      limits_(queryGpuLimits(desc.memoryBudgetBytes)) {}

void EvaluatePass::uploadNet(const ControlNet& net) {
    std::vector<glm::vec4> points;
    points.reserve(net.points().size());
    for (const auto& p : net.points()) points.emplace_back(p, 1.0f);
    const bool sameTopology = uploadedNet_ && uploadedNet_->rows() == net.rows() && uploadedNet_->cols() == net.cols();
    if (sameTopology) {
        controlPoints_.update(0, points.size() * sizeof(glm::vec4), points.data());
    } else {
        controlPoints_ = gl::Buffer({"control points", points.size() * sizeof(glm::vec4), points.data(), GL_DYNAMIC_DRAW});
        const auto conn = net.connectivity();
        connectivity_ = gl::Buffer({"connectivity", conn.size() * sizeof(std::int32_t), conn.data(), GL_STATIC_DRAW});
    }
    uploadedNet_ = net;
}

void EvaluatePass::allocate(const SurfaceGrid& grid) {
    const std::size_t bytes = grid.vertexCount() * sizeof(glm::vec4);
    // Release the old arrays first so the peak stays within the budget.
    positions_ = {};
    tangentsU_ = {};
    tangentsV_ = {};
    positions_ = gl::Buffer({"surface positions", bytes, nullptr, GL_DYNAMIC_COPY});
    tangentsU_ = gl::Buffer({"surface tangents u", bytes, nullptr, GL_DYNAMIC_COPY});
    tangentsV_ = gl::Buffer({"surface tangents v", bytes, nullptr, GL_DYNAMIC_COPY});
    grid_ = grid;
}

bool EvaluatePass::evaluate(const ControlNet& net, int level) {
    if (auto problem = checkTessellationLevel(level, net.rows(), net.cols(), limits_); !problem.empty())
        throw Error(problem);
    const SurfaceGrid grid{net.rows(), net.cols(), level};
    const bool gridChanged = grid.rows != grid_.rows || grid.cols != grid_.cols || grid.level != grid_.level;
    const bool netChanged = !uploadedNet_ || !(*uploadedNet_ == net);
    if (evaluated_ && !gridChanged && !netChanged) return false;
    if (netChanged) uploadNet(net);
    if (gridChanged) allocate(grid);
    dispatch();
    return true;
}

void EvaluatePass::dispatch() {
    if (!uploadedNet_) throw Error("EvaluatePass::dispatch before any net was evaluated");
    program_.use();
    glUniform3i(program_.uniform("uGrid"), grid_.rows, grid_.cols, grid_.level);
    controlPoints_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_CONTROL_POINTS);
    connectivity_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_CONNECTIVITY);
    bindOutputs();
    const std::int64_t invocations = std::int64_t(grid_.ringCount()) * grid_.cols;
    glDispatchCompute(GLuint((invocations + EVALUATE_GROUP_SIZE - 1) / EVALUATE_GROUP_SIZE), 1, 1);
    // Later passes read the arrays as storage buffers (vertex fetch) or copy them back.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    evaluated_ = true;
}

void EvaluatePass::bindOutputs() const {
    positions_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSITIONS);
    tangentsU_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_U);
    tangentsV_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_V);
}

SurfaceSamples EvaluatePass::readBack() const {
    SurfaceSamples samples;
    samples.grid = grid_;
    samples.positions = positions_.read<glm::vec4>();
    samples.tangentsU = tangentsU_.read<glm::vec4>();
    samples.tangentsV = tangentsV_.read<glm::vec4>();
    return samples;
}

}  // namespace donut
