#include "store_roof.h"

#include "shaders/bindings.h"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

namespace donut::bench {

namespace {

gl::Program roofProgram(const std::string& shaderDir, int run) {
    return gl::Program(gl::ProgramDesc{fmt::format("store roof: runs of {}", run), shaderDir,
                                       {{GL_COMPUTE_SHADER, "evaluate_store_roof.comp", fmt::format("#define ROOF_RUN {}", run)}}});
}

}  // namespace

GlStoreRoof::GlStoreRoof(const std::string& shaderDir) : shaderDir_(shaderDir), perVertex_(roofProgram(shaderDir, 1)) {}

void GlStoreRoof::prepare(const SurfaceGrid& grid) {
    if (grid.span() != sweepRun_) {
        sweep_ = roofProgram(shaderDir_, grid.span());
        sweepRun_ = grid.span();
    }
    if (grid.vertexCount() != grid_.vertexCount() || !positions_) {
        const std::size_t bytes = grid.vertexCount() * sizeof(glm::vec4);
        positions_ = {};
        tangentsU_ = {};
        tangentsV_ = {};
        positions_ = gl::Buffer({"roof positions", bytes, nullptr, GL_DYNAMIC_COPY});
        tangentsU_ = gl::Buffer({"roof tangents u", bytes, nullptr, GL_DYNAMIC_COPY});
        tangentsV_ = gl::Buffer({"roof tangents v", bytes, nullptr, GL_DYNAMIC_COPY});
    }
    grid_ = grid;
    for (int pattern = 0; pattern < patternCount; ++pattern) runPattern(pattern);  // JIT + first touch
}

void GlStoreRoof::runPattern(int pattern) {
    const gl::Program& program = pattern == 0 ? perVertex_ : sweep_;
    const int run = pattern == 0 ? 1 : sweepRun_;
    program.use();
    glUniform2i(program.uniform("uRoofGrid"), grid_.ringCount(), grid_.tubeCount());
    positions_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSITIONS);
    tangentsU_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_U);
    tangentsV_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_V);
    glDispatchCompute(GLuint((grid_.tubeCount() + EVALUATE_GROUP_SIZE - 1) / EVALUATE_GROUP_SIZE),
                      GLuint((grid_.ringCount() + run - 1) / run), 1);
    glFinish();
}

int CpuStoreRoof::threads() const { return std::max(1, int(std::thread::hardware_concurrency())); }

void CpuStoreRoof::prepare(std::size_t vertexCount) {
    positions_.assign(vertexCount, glm::vec4(0.0f));
    tangentsU_.assign(vertexCount, glm::vec4(0.0f));
    tangentsV_.assign(vertexCount, glm::vec4(0.0f));
}

void CpuStoreRoof::run() {
    const std::size_t count = positions_.size();
    const int workers = threads();
    auto fillRange = [&](std::size_t first, std::size_t end, float value) {
        std::fill(positions_.begin() + std::ptrdiff_t(first), positions_.begin() + std::ptrdiff_t(end), glm::vec4(value));
        std::fill(tangentsU_.begin() + std::ptrdiff_t(first), tangentsU_.begin() + std::ptrdiff_t(end), glm::vec4(value));
        std::fill(tangentsV_.begin() + std::ptrdiff_t(first), tangentsV_.begin() + std::ptrdiff_t(end), glm::vec4(value));
    };
    std::vector<std::jthread> pool;
    for (int w = 1; w < workers; ++w)
        pool.emplace_back([&, w] { fillRange(count * std::size_t(w) / std::size_t(workers), count * std::size_t(w + 1) / std::size_t(workers), float(w)); });
    fillRange(0, count / std::size_t(workers), 0.0f);
}

}  // namespace donut::bench
