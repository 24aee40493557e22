#pragma once
// Draws one editor frame: the surface (re-evaluated only when the net or N
// changed) and the control net overlay, from the Editor's state. Times the
// evaluation with a GL timer query, read back a frame later so it never stalls.
#include "editor/core/editor.h"
#include "editor/scene/scene_renderer.h"

#include "passes/overlay_pass.h"

#include <optional>
#include <string>

namespace donut::editor {

struct EditorRendererDesc {
    std::string shaderDir;
    const HeightField* bump = nullptr;
    glm::vec3 background{0.12f, 0.12f, 0.14f};
};

class EditorRenderer {
public:
    explicit EditorRenderer(const EditorRendererDesc& desc);

    // Evaluates what changed; a level the GPU refuses goes back to the
    // Editor (levelRefused) and the previous surface stays.
    void prepare(Editor& editor);
    // Into the bound framebuffer, viewport set by the caller.
    void draw(const Editor& editor);

    double evaluationMilliseconds() const { return evaluationMs_; }
    std::size_t vertexCount() const { return scene_.vertexCount(); }
    std::size_t triangleCount() const { return scene_.triangleCount(); }
    int evaluatedLevel() const { return evaluatedLevel_; }

private:
    void collectTimer();

    SceneRenderer scene_;
    OverlayPass overlay_;
    glm::vec3 background_;
    gl::QueryName timer_;
    bool timerPending_ = false;
    double evaluationMs_ = 0.0;
    int evaluatedLevel_ = 0;
    int netRows_ = 0, netCols_ = 0;
};

}  // namespace donut::editor
