#include "editor/app/editor_renderer.h"

#include "engine/adaptive_screen.h"
#include "engine/error.h"

#include <fmt/format.h>

namespace donut::editor {

EditorRenderer::EditorRenderer(const EditorRendererDesc& desc)
    : shaderDir_(desc.shaderDir), scene_({desc.shaderDir, desc.bump, desc.drawEdgePixels}),
      overlay_({desc.shaderDir}), background_(desc.background) {}

void EditorRenderer::prepare(Editor& editor) {
    const ControlNet& net = editor.net();
    // Cheap (arithmetic on the GPU's limits), and an editor may be new.
    if (const int max = scene_.maxLevel(net); max != editor.maxLevel()) editor.setMaxLevel(max);
    try {
        // While a drag or nudge runs, only what the draw uses (SceneRenderer).
        const bool editing = editor.grabbing() || editor.nudging();
        const DrawLevel& drawn = scene_.lastDraw();
        const int preview = editing && !editor.display().surface.exact && drawn.coarsened() ? drawn.drawn : 0;
        if (scene_.evaluate(net, editor.level(), editor.netRevision(), preview)) ++evaluations_;
        evaluatedLevel_ = editor.level();
    } catch (const Error& e) {
        editor.levelRefused(evaluatedLevel_ > 0 ? evaluatedLevel_ : Editor::minLevel, e.what());
    }
    overlay_.setNet(net, editor.netRevision());
}

void EditorRenderer::draw(const Editor& editor) {
    const DisplaySettings& d = editor.display();
    const Viewport& vp = editor.viewport();
    clearFrame(background_);
    adaptiveDrawn_ = d.adaptive;
    if (d.adaptive) drawAdaptive(editor);
    else scene_.draw(editor.net(), editor.camera(), vp.width, vp.height, d.surface);
    if (!d.controlNet) return;
    OverlayDrawParams overlay;
    overlay.view = editor.camera().view();
    overlay.projection = editor.camera().projection(vp.aspect());
    overlay.selected = editor.selected().value_or(-1);
    overlay.hovered = editor.hovered().value_or(-1);
    overlay.xray = d.xray;
    overlay_.draw(overlay);
}

void EditorRenderer::drawAdaptive(const Editor& editor) {
    const DisplaySettings& d = editor.display();
    const Viewport& vp = editor.viewport();
    const OrbitCamera& camera = editor.camera();
    AdaptiveKey key{editor.netRevision(), camera.view(), camera.projection(vp.aspect()), vp.height, d.adaptivePixels};
    if (!adaptive_) adaptive_ = std::make_unique<AdaptivePass>(AdaptivePassDesc{shaderDir_});
    if (!(key == adaptiveKey_)) {
        adaptiveLevels_ =
            screenLevels(editor.net(), key.view, key.projection, key.height, key.pixels, camera.nearPlane());
        // prepare() evaluated this net: its orientation is the scene's, not recomputed per camera move.
        adaptive_->evaluate(editor.net(), adaptiveLevels_, scene_.orientation());
        adaptiveKey_ = std::move(key);
        adaptivePixels_ = d.adaptivePixels;
    }
    AdaptiveDrawParams params;
    params.view = adaptiveKey_.view;
    params.projection = adaptiveKey_.projection;
    params.colour = glm::vec4(d.surface.material.diffuse, 1.0f);
    adaptive_->draw(params);
}

std::string EditorRenderer::adaptiveDescription() const {
    if (!adaptiveDrawn_ || !adaptive_) return {};
    return fmt::format("adaptive {:g} px: levels {} .. {}", adaptivePixels_, adaptiveLevels_.minLevel(),
                       adaptiveLevels_.maxLevel());
}

}  // namespace donut::editor
