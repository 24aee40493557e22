#pragma once
// The adaptive mesh on the GPU (docs/adaptive.md): per-patch levels in, then
// three compute dispatches and one GPU-driven draw, no per-patch CPU work:
//   adaptive_scan.comp      prefix sums of each patch's vertex and triangle
//                           counts, and the draw's indirect command;
//   adaptive_evaluate.comp  every packed vertex (position, t_u, t_v), one
//                           workgroup per patch (cols x rows of them), each
//                           shared-edge vertex once;
//   adaptive_index.comp     the triangles (interior quads, transition strips)
//                           into an index buffer;
//   draw()                  glDrawElementsIndirect from the command buffer.
// The CPU only sizes the buffers when the levels change (adaptive_topology.h).
#include "engine/adaptive_levels.h"
#include "engine/control_net.h"
#include "engine/surface_samples.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace donut {

struct AdaptivePassDesc {
    std::string shaderDir;
};

struct AdaptiveDrawParams {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec4 colour{1.0f};
    bool flat = false;  // one colour (silhouettes); else lit by the headlight
    bool cullBackFaces = true;
};

class AdaptivePass {
public:
    explicit AdaptivePass(const AdaptivePassDesc& desc);

    // Evaluates `net` at `levels`; `orientation` is netOrientation(net) (the
    // triangles are wound outward). Throws donut::Error for levels of another net.
    void evaluate(const ControlNet& net, const AdaptiveLevels& levels, float orientation);

    // Draws into the bound framebuffer with depth test on.
    void draw(const AdaptiveDrawParams& params) const;

    std::size_t vertexCount() const { return vertexCount_; }
    std::size_t triangleCount() const { return triangleCount_; }

    // Read-backs for tests (wait for the GPU).
    std::vector<glm::vec4> readPositions() const { return positions_.read<glm::vec4>(); }
    std::vector<std::uint32_t> readIndices() const { return indices_.read<std::uint32_t>(); }
    std::vector<std::uint32_t> readCommand() const { return command_.read<std::uint32_t>(); }

private:
    void resize(std::size_t patches, std::size_t vertices, std::size_t triangles);

    gl::Program scan_, evaluate_, index_, draw_;
    gl::VertexArrayName vertexArray_;
    gl::Buffer points_, levels_, offsets_, positions_, tangentsU_, tangentsV_, indices_, command_;
    int rows_ = 0, cols_ = 0;
    std::size_t vertexCount_ = 0, triangleCount_ = 0;
};

}  // namespace donut
