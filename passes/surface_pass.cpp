#include "passes/surface_pass.h"

#include "shaders/bindings.h"

#include <glm/gtc/type_ptr.hpp>

#include <vector>

namespace donut {

namespace {

constexpr int modeFlatColour = 3;  // surface.frag's MODE_FLAT_COLOUR

gl::VertexArrayName makeVertexArray() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    gl::setLabel(GL_VERTEX_ARRAY, id, "surface (vertex pulling, no attributes)");
    return gl::VertexArrayName(id);
}

}  // namespace

SurfacePass::SurfacePass(const SurfacePassDesc& desc)
    : program_({"surface", desc.shaderDir,
                {{GL_VERTEX_SHADER, "surface.vert", ""}, {GL_FRAGMENT_SHADER, "surface.frag", ""}}}),
      vertexArray_(makeVertexArray()) {}

void SurfacePass::setBumpMap(const HeightField* field) {
    if (field == nullptr || field->empty()) {
        bump_ = {};
        return;
    }
    bump_ = gl::Texture2D({"bump map", field->width, field->height, GL_R32F, GL_RED, GL_FLOAT, field->values.data(),
                           GL_LINEAR, GL_REPEAT});
}

void SurfacePass::ensureGridIndices(int level) {
    if (level == indexedLevel_) return;
    // One N x N grid, vertex id i * N + j (i along u, j along v); triangles
    // wound (u, then v) so that t_u x t_v is their front.
    std::vector<std::uint32_t> indices;
    const auto id = [level](int i, int j) { return std::uint32_t(i * level + j); };
    indices.reserve(std::size_t(level - 1) * std::size_t(level - 1) * 6);
    for (int i = 0; i + 1 < level; ++i)
        for (int j = 0; j + 1 < level; ++j) {
            indices.insert(indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            indices.insert(indices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    gridIndices_ = gl::Buffer({"surface grid indices", indices.size() * sizeof(std::uint32_t), indices.data(), GL_STATIC_DRAW});
    indexCount_ = GLsizei(indices.size());
    indexedLevel_ = level;
}

void SurfacePass::setUniforms(const SurfaceGrid& grid, const SurfaceDrawParams& p) const {
    const auto& u = program_;
    glUniform3i(u.uniform("uGrid"), grid.rows, grid.cols, grid.level);
    glUniformMatrix4fv(u.uniform("uView"), 1, GL_FALSE, glm::value_ptr(p.view));
    glUniformMatrix4fv(u.uniform("uProjection"), 1, GL_FALSE, glm::value_ptr(p.projection));
    glUniform3fv(u.uniform("uLight.direction"), 1, glm::value_ptr(p.light.direction));
    glUniform3fv(u.uniform("uLight.ambient"), 1, glm::value_ptr(p.light.ambient));
    glUniform3fv(u.uniform("uLight.diffuse"), 1, glm::value_ptr(p.light.diffuse));
    glUniform3fv(u.uniform("uLight.specular"), 1, glm::value_ptr(p.light.specular));
    glUniform3fv(u.uniform("uMaterial.ambient"), 1, glm::value_ptr(p.material.ambient));
    glUniform3fv(u.uniform("uMaterial.diffuse"), 1, glm::value_ptr(p.material.diffuse));
    glUniform3fv(u.uniform("uMaterial.specular"), 1, glm::value_ptr(p.material.specular));
    glUniform1f(u.uniform("uMaterial.shininess"), p.material.shininess);
    glUniform1f(u.uniform("uOrientation"), p.orientation);
    glUniform1f(u.uniform("uBumpStrength"), p.bump && bump_ ? p.bumpStrength : 0.0f);
    glUniform3fv(u.uniform("uFlatColour"), 1, glm::value_ptr(p.wireColour));
}

void SurfacePass::draw(const EvaluatePass& surface, const SurfaceDrawParams& params) {
    const SurfaceGrid& grid = surface.grid();
    ensureGridIndices(grid.level);
    program_.use();
    setUniforms(grid, params);
    surface.bindOutputs();
    if (bump_) bump_.bind(TEXTURE_UNIT_BUMP);
    glBindVertexArray(vertexArray_.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gridIndices_.id());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    const GLsizei instances = GLsizei(grid.rows * grid.cols);
    if (params.fill) {
        glUniform1i(program_.uniform("uMode"), int(params.shading));
        // Push the fill back a little so wire lines on it win the depth test.
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
        glDrawElementsInstanced(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr, instances);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    if (params.wireframe) {
        glUniform1i(program_.uniform("uMode"), modeFlatColour);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glDrawElementsInstanced(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr, instances);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    glBindVertexArray(0);
}

}  // namespace donut
