#pragma once
// The control net overlay: every control point as a round sprite and every
// net edge (r, c)-(r+1, c), (r, c)-(r, c+1) as a line, with the selected and
// hovered points highlighted. Drawn after the surface: the depth test hides
// what the surface covers; x-ray draws the hidden part too, dimmed.
#include "engine/control_net.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>

namespace donut {

struct OverlayDrawParams {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    int selected = -1;  // point index, -1: none
    int hovered = -1;
    bool xray = false;
    float pointSize = 9.0f;  // pixels
    glm::vec3 pointColour{0.35f, 0.75f, 1.0f};
    glm::vec3 hoverColour{1.0f, 1.0f, 1.0f};
    glm::vec3 selectedColour{1.0f, 0.15f, 0.55f};
    glm::vec3 lineColour{0.3f, 0.6f, 0.9f};
};

struct OverlayPassDesc {
    std::string shaderDir;
};

class OverlayPass {
public:
    explicit OverlayPass(const OverlayPassDesc& desc);

    // Uploads the points (and the edges when the net's size changed); the
    // revision (engine/net_revision.h) of the last upload costs nothing.
    // 0 is no revision: always uploads. Returns whether it uploaded.
    bool setNet(const ControlNet& net, std::uint64_t revision);
    void draw(const OverlayDrawParams& params) const;

private:
    void drawAll(bool hiddenPass) const;

    gl::Program program_;
    gl::VertexArrayName vertexArray_;
    gl::Buffer points_, edges_;
    GLsizei pointCount_ = 0, edgeIndexCount_ = 0;
    int rows_ = 0, cols_ = 0;          // of the uploaded net
    std::uint64_t uploadedRevision_ = 0;
};

}  // namespace donut
