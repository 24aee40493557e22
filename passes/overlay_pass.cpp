#include "passes/overlay_pass.h"

#include "shaders/bindings.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace donut {

namespace {

}  // namespace

std::vector<std::uint32_t> OverlayPass::netEdges(const ControlNet& net) {
    // A clamped direction's last row (column) does not join its first.
    const bool openRows = net.uDirection().closure == Closure::clamped;
    const bool openCols = net.vDirection().closure == Closure::clamped;
    std::vector<std::uint32_t> indices;
    indices.reserve(std::size_t(net.pointCount()) * 4);
    for (int r = 0; r < net.rows(); ++r)
        for (int c = 0; c < net.cols(); ++c) {
            const auto here = std::uint32_t(net.index(r, c));
            if (!openRows || r + 1 < net.rows()) indices.insert(indices.end(), {here, std::uint32_t(net.index(r + 1, c))});
            if (!openCols || c + 1 < net.cols()) indices.insert(indices.end(), {here, std::uint32_t(net.index(r, c + 1))});
        }
    return indices;
}

std::array<gl::ProgramDesc, 2> OverlayPass::programDescs(const OverlayPassDesc& desc) {
    return {gl::ProgramDesc{"overlay lines", desc.shaderDir,
                            {{GL_VERTEX_SHADER, "overlay.vert", ""}, {GL_FRAGMENT_SHADER, "overlay.frag", ""}}},
            gl::ProgramDesc{"overlay points", desc.shaderDir,
                            {{GL_VERTEX_SHADER, "overlay.vert", "#define OVERLAY_POINTS"},
                             {GL_FRAGMENT_SHADER, "overlay.frag", "#define OVERLAY_POINTS"}}}};
}

OverlayPass::OverlayPass(const OverlayPassDesc& desc)
    : lines_(programDescs(desc)[0]), pointSprites_(programDescs(desc)[1]), vertexArray_(gl::emptyVertexArray("overlay (vertex pulling)")) {}

bool OverlayPass::setNet(const ControlNet& net, std::uint64_t revision) {
    if (revision != 0 && revision == uploadedRevision_) return false;
    std::vector<glm::vec4> points;
    points.reserve(net.points().size());
    // w: the point's weight (overlay.vert sizes the point by it).
    for (int i = 0; i < net.pointCount(); ++i) points.emplace_back(net.point(i), net.weight(i));
    const std::size_t bytes = points.size() * sizeof(glm::vec4);
    if (!points_ || points_.size() != bytes)
        points_ = gl::Buffer({"overlay control points", bytes, points.data(), GL_DYNAMIC_DRAW});
    else
        points_.update(0, bytes, points.data());
    const bool openRows = net.uDirection().closure == Closure::clamped;
    const bool openCols = net.vDirection().closure == Closure::clamped;
    if (!edges_ || rows_ != net.rows() || cols_ != net.cols() || openRows_ != openRows || openCols_ != openCols) {
        const auto edges = netEdges(net);
        edges_ = gl::Buffer({"overlay net edges", edges.size() * sizeof(std::uint32_t), edges.data(), GL_STATIC_DRAW});
        edgeIndexCount_ = GLsizei(edges.size());
    }
    if (pointCount_ != GLsizei(points.size())) {
        uploadedMarks_.assign(points.size(), 0.0f);
        marks_ = gl::Buffer({"overlay point marks", points.size() * sizeof(float), uploadedMarks_.data(), GL_DYNAMIC_DRAW});
    }
    pointCount_ = GLsizei(points.size());
    rows_ = net.rows();
    cols_ = net.cols();
    openRows_ = openRows;
    openCols_ = openCols;
    uploadedRevision_ = revision;
    return true;
}

void OverlayPass::setMarks(const std::vector<float>& marks) {
    std::vector<float> wanted = marks;
    wanted.resize(std::size_t(pointCount_), 0.0f);
    if (wanted == uploadedMarks_ || !marks_) return;
    uploadedMarks_ = std::move(wanted);
    marks_.update(0, uploadedMarks_.size() * sizeof(float), uploadedMarks_.data());
}

void OverlayPass::setUniforms(const gl::Program& program, const OverlayDrawParams& p, bool hiddenPass) const {
    program.use();
    const glm::mat4 viewProjection = p.projection * p.view;
    glUniformMatrix4fv(program.uniform("uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    glUniform1i(program.uniform("uHiddenPass"), hiddenPass ? 1 : 0);
    glUniform1i(program.uniform("uSelected"), p.selected);
    glUniform1i(program.uniform("uHovered"), p.hovered);
    glUniform1f(program.uniform("uPointSize"), p.pointSize);
    glUniform3fv(program.uniform("uPointColour"), 1, glm::value_ptr(p.pointColour));
    glUniform3fv(program.uniform("uHoverColour"), 1, glm::value_ptr(p.hoverColour));
    glUniform3fv(program.uniform("uSelectedColour"), 1, glm::value_ptr(p.selectedColour));
    glUniform3fv(program.uniform("uLineColour"), 1, glm::value_ptr(p.lineColour));
    glUniform3fv(program.uniform("uSetColour"), 1, glm::value_ptr(p.setColour));
    glUniform3fv(program.uniform("uSoftColour"), 1, glm::value_ptr(p.softColour));
}

void OverlayPass::drawAll(const OverlayDrawParams& p, bool hiddenPass) const {
    setUniforms(lines_, p, hiddenPass);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edges_.id());
    glDrawElements(GL_LINES, edgeIndexCount_, GL_UNSIGNED_INT, nullptr);
    setUniforms(pointSprites_, p, hiddenPass);
    glDrawArrays(GL_POINTS, 0, pointCount_);
}

void OverlayPass::draw(const OverlayDrawParams& p) const {
    if (pointCount_ == 0) return;
    points_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_OVERLAY_POINTS);
    marks_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_OVERLAY_MARKS);
    glBindVertexArray(vertexArray_.id());
    glEnable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);  // the overlay never hides the surface or itself
    if (p.xray) {
        glDepthFunc(GL_GREATER);
        drawAll(p, true);
    }
    glDepthFunc(GL_LEQUAL);
    drawAll(p, false);
    glDepthMask(GL_TRUE);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glBindVertexArray(0);
}

void OverlayPass::drawSegments(const OverlayDrawParams& p, const std::vector<OverlaySegment>& segments) {
    if (segments.empty()) return;
    std::vector<glm::vec4> ends;
    for (const OverlaySegment& s : segments) ends.insert(ends.end(), {glm::vec4(s.a, 1.0f), glm::vec4(s.b, 1.0f)});
    const std::size_t bytes = ends.size() * sizeof(glm::vec4);
    if (!segments_ || segments_.size() < bytes)
        segments_ = gl::Buffer({"overlay segments", bytes, ends.data(), GL_DYNAMIC_DRAW});
    else
        segments_.update(0, bytes, ends.data());
    // The lines program pulls segment ends by gl_VertexID from the points' binding.
    segments_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_OVERLAY_POINTS);
    glBindVertexArray(vertexArray_.id());
    const GLboolean depthTest = glIsEnabled(GL_DEPTH_TEST);
    glDisable(GL_DEPTH_TEST);
    for (std::size_t k = 0; k < segments.size(); ++k) {
        OverlayDrawParams one = p;
        one.lineColour = segments[k].colour;
        setUniforms(lines_, one, false);
        glDrawArrays(GL_LINES, GLint(2 * k), 2);
    }
    if (depthTest) glEnable(GL_DEPTH_TEST);
    glBindVertexArray(0);
}

}  // namespace donut
