#include "passes/adaptive_pass.h"

#include "engine/adaptive_topology.h"
#include "engine/error.h"
#include "shaders/bindings.h"

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

namespace donut {

namespace {

gl::Program computeProgram(const AdaptivePassDesc& desc, const char* file) {
    return gl::Program({std::string("adaptive: ") + file, desc.shaderDir, {{GL_COMPUTE_SHADER, file, ""}}});
}

gl::VertexArrayName makeVertexArray() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    gl::setLabel(GL_VERTEX_ARRAY, id, "adaptive surface (vertex pulling, computed indices)");
    return gl::VertexArrayName(id);
}

gl::Buffer storage(const std::string& label, std::size_t bytes, const void* data = nullptr) {
    return gl::Buffer({label, std::max<std::size_t>(bytes, 16), data, GL_DYNAMIC_DRAW});
}

}  // namespace

AdaptivePass::AdaptivePass(const AdaptivePassDesc& desc)
    : scan_(computeProgram(desc, "adaptive_scan.comp")),
      evaluate_(computeProgram(desc, "adaptive_evaluate.comp")),
      index_(computeProgram(desc, "adaptive_index.comp")),
      draw_({"adaptive: draw", desc.shaderDir,
             {{GL_VERTEX_SHADER, "adaptive_surface.vert", ""}, {GL_FRAGMENT_SHADER, "adaptive_surface.frag", ""}}}),
      vertexArray_(makeVertexArray()),
      command_(storage("adaptive draw command (DrawElementsIndirectCommand)", 5 * sizeof(std::uint32_t))) {}

void AdaptivePass::resize(std::size_t patches, std::size_t vertices, std::size_t triangles) {
    if (vertices != vertexCount_ || !positions_) {
        const std::size_t bytes = vertices * sizeof(glm::vec4);
        positions_ = storage("adaptive positions", bytes);
        tangentsU_ = storage("adaptive t_u", bytes);
        tangentsV_ = storage("adaptive t_v", bytes);
    }
    if (triangles != triangleCount_ || !indices_)
        indices_ = storage("adaptive indices", triangles * 3 * sizeof(std::uint32_t));
    if (!offsets_ || offsets_.size() != patches * sizeof(glm::uvec4))
        offsets_ = storage("adaptive patch offsets", patches * sizeof(glm::uvec4));
    vertexCount_ = vertices;
    triangleCount_ = triangles;
}

void AdaptivePass::evaluate(const ControlNet& net, const AdaptiveLevels& levels, float orientation) {
    if (levels.rows != net.rows() || levels.cols != net.cols())
        throw Error(fmt::format("adaptive levels for a {} x {} net used on a {} x {} net", levels.rows, levels.cols,
                                net.rows(), net.cols()));
    const auto patches = std::size_t(levels.patchCount());
    // Only the totals, to size the buffers: the offsets themselves are the scan's.
    resize(patches, adaptiveVertexOffsets(levels).back(), adaptiveTriangleCount(levels));
    rows_ = net.rows();
    cols_ = net.cols();

    std::vector<glm::vec4> points;
    for (const glm::vec3& p : net.points()) points.emplace_back(p, 1.0f);
    points_ = storage("adaptive control points", points.size() * sizeof(glm::vec4), points.data());
    std::vector<glm::ivec4> packed;
    for (std::size_t p = 0; p < patches; ++p)
        packed.emplace_back(levels.interior[p], levels.edgeU[p], levels.edgeV[p], 0);
    levels_ = storage("adaptive patch levels", packed.size() * sizeof(glm::ivec4), packed.data());

    points_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_CONTROL_POINTS);
    levels_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_LEVELS);
    offsets_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_OFFSETS);
    command_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_COMMAND);
    positions_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSITIONS);
    tangentsU_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_U);
    tangentsV_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_V);
    indices_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_INDICES);

    scan_.use();
    glUniform2i(scan_.uniform("uGrid"), rows_, cols_);
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    evaluate_.use();
    glUniform2i(evaluate_.uniform("uGrid"), rows_, cols_);
    glDispatchCompute(GLuint(cols_), GLuint(rows_), 1);
    index_.use();
    glUniform2i(index_.uniform("uGrid"), rows_, cols_);
    glUniform1i(index_.uniform("uFlip"), orientation < 0.0f ? 1 : 0);
    glDispatchCompute(GLuint(cols_), GLuint(rows_), 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_ELEMENT_ARRAY_BARRIER_BIT | GL_COMMAND_BARRIER_BIT |
                    GL_BUFFER_UPDATE_BARRIER_BIT);
}

void AdaptivePass::draw(const AdaptiveDrawParams& params) const {
    if (triangleCount_ == 0) return;
    draw_.use();
    glUniformMatrix4fv(draw_.uniform("uView"), 1, GL_FALSE, glm::value_ptr(params.view));
    glUniformMatrix4fv(draw_.uniform("uProjection"), 1, GL_FALSE, glm::value_ptr(params.projection));
    glUniform4fv(draw_.uniform("uColour"), 1, glm::value_ptr(params.colour));
    glUniform1i(draw_.uniform("uMode"), params.flat ? 0 : 1);
    positions_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSITIONS);
    tangentsU_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_U);
    tangentsV_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_V);
    glBindVertexArray(vertexArray_.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, command_.id());
    glEnable(GL_DEPTH_TEST);
    if (params.cullBackFaces) glEnable(GL_CULL_FACE);
    else glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    glBindVertexArray(0);
    glDisable(GL_CULL_FACE);
}

}  // namespace donut
