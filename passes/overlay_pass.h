#pragma once
// The control net overlay: every control point as a round sprite and every
// net edge (r, c)-(r+1, c), (r, c)-(r, c+1) as a line (wrapping around in a
// periodic direction only: a clamped one's last row is an edge), with the selected and
// hovered points highlighted, the rest of the selection in its own colour
// and the points a soft edit moves shaded by weight; a rational net's points
// are sized by their own weight (1 + 0.25 log2 w, within 0.5 .. 2). Drawn
// after the surface: the depth test hides what the surface covers; x-ray
// draws the hidden part too, dimmed.
#include "engine/surface/control_net.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <array>
#include <vector>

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
    glm::vec3 selectedColour{1.0f, 0.15f, 0.55f};  // the active point
    glm::vec3 setColour{1.0f, 0.6f, 0.1f};         // the other selected points
    glm::vec3 softColour{1.0f, 0.95f, 0.3f};       // a soft weight of 1 (near 0: 0.45 of it)
    glm::vec3 lineColour{0.3f, 0.6f, 0.9f};
};

// A short line drawn over everything (the probe's principal directions).
struct OverlaySegment {
    glm::vec3 a{0.0f}, b{0.0f};
    glm::vec3 colour{1.0f};
};

struct OverlayPassDesc {
    std::string shaderDir;
};

class OverlayPass {
public:
    explicit OverlayPass(const OverlayPassDesc& desc);
    // Its two programs, lines then points (program_test compiles them).
    static std::array<gl::ProgramDesc, 2> programDescs(const OverlayPassDesc& desc);

    // Uploads the points (and the edges when the net's size changed); the
    // revision (engine/surface/net_revision.h) of the last upload costs nothing.
    // 0 is no revision: always uploads. Returns whether it uploaded.
    bool setNet(const ControlNet& net, std::uint64_t revision);
    // Per point: 2 in the selection, a soft weight in (0, 1], 0 plain
    // (overlay_marks in bindings.h); uploaded only when they changed. Empty: all plain.
    void setMarks(const std::vector<float>& marks);
    void draw(const OverlayDrawParams& params) const;
    // Lines with no depth test, so the surface never hides them (uploaded
    // each call: a few vertices); needs no net. The params' matrices only.
    void drawSegments(const OverlayDrawParams& params, const std::vector<OverlaySegment>& segments);
    // The net's edges as point index pairs (GL_LINES), what setNet uploads.
    static std::vector<std::uint32_t> netEdges(const ControlNet& net);
    GLsizei edgeIndexCount() const { return edgeIndexCount_; }

private:
    void drawAll(const OverlayDrawParams& params, bool hiddenPass) const;
    void setUniforms(const gl::Program& program, const OverlayDrawParams& params, bool hiddenPass) const;

    // Lines and points apart (OVERLAY_POINTS): a line's fragments skip the
    // disc's discard, so the depth test rejects hidden lines before shading.
    gl::Program lines_, pointSprites_;
    gl::VertexArrayName vertexArray_;
    gl::Buffer points_, edges_, marks_;
    gl::Buffer segments_;  // drawSegments' endpoints, pulled as the points are
    std::vector<float> uploadedMarks_;
    GLsizei pointCount_ = 0, edgeIndexCount_ = 0;
    int rows_ = 0, cols_ = 0;          // of the uploaded net
    bool openRows_ = false, openCols_ = false;
    std::uint64_t uploadedRevision_ = 0;
};

}  // namespace donut
