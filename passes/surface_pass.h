#pragma once
// Draws the evaluated surface: one index buffer for a single N x N grid,
// glDrawElementsInstanced with one instance per patch, vertices pulled from
// the EvaluatePass's storage buffers, shaded with the seed's bump-mapped Phong.
#include "engine/bump_image.h"
#include "engine/shading.h"
#include "passes/evaluate_pass.h"
#include "passes/gl/texture.h"

#include <glm/mat4x4.hpp>

namespace donut {

enum class SurfaceShading { shaded = 0, normals = 1, patchId = 2 };

struct SurfaceDrawParams {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    Light light;
    Material material;
    SurfaceShading shading = SurfaceShading::shaded;
    bool bump = true;
    float bumpStrength = 0.0f;
    bool fill = true;        // the shaded surface
    bool wireframe = false;  // grid lines, over the fill or alone
    glm::vec3 wireColour{0.1f, 0.1f, 0.1f};
    float orientation = 1.0f;  // outwardOrientation() of the surface
};

struct SurfacePassDesc {
    std::string shaderDir;
};

class SurfacePass {
public:
    explicit SurfacePass(const SurfacePassDesc& desc);

    // nullptr (or an empty field) draws without bump.
    void setBumpMap(const HeightField* field);
    bool hasBumpMap() const { return bool(bump_); }

    // Draws into the bound framebuffer with depth test on.
    void draw(const EvaluatePass& surface, const SurfaceDrawParams& params);

    std::size_t triangleCount(const SurfaceGrid& grid) const {
        return std::size_t(grid.span()) * std::size_t(grid.span()) * 2 * std::size_t(grid.rows * grid.cols);
    }

private:
    void ensureGridIndices(int level);
    void setUniforms(const SurfaceGrid& grid, const SurfaceDrawParams& params) const;

    gl::Program program_;
    gl::VertexArrayName vertexArray_;
    gl::Buffer gridIndices_;
    int indexedLevel_ = 0;
    GLsizei indexCount_ = 0;
    gl::Texture2D bump_;
};

}  // namespace donut
