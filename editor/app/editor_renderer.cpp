#include "editor/app/editor_renderer.h"

#include "editor/core/point_size.h"
#include "engine/error.h"

#include <fmt/format.h>

namespace donut::editor {

EditorRenderer::EditorRenderer(const EditorRendererDesc& desc)
    : scene_({desc.shaderDir, desc.bump, desc.drawEdgePixels, desc.editTriangleBudget}),
      overlay_({desc.shaderDir}), background_(desc.background) {}

void EditorRenderer::prepare(Editor& editor) {
    const ControlNet& net = editor.net();
    // Cheap (arithmetic on the GPU's limits), and an editor may be new.
    if (const int max = scene_.maxLevel(net); max != editor.maxLevel()) editor.setMaxLevel(max);
    overlay_.setNet(net, editor.netRevision());
    // The adaptive draw evaluates its own mesh (draw()); the grid waits until it is drawn again.
    if (editor.display().adaptive) return;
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
}

void EditorRenderer::draw(const Editor& editor) {
    const DisplaySettings& d = editor.display();
    const Viewport& vp = editor.viewport();
    clearFrame(background_);
    adaptiveDrawn_ = d.adaptive;
    if (d.adaptive) {
        // The panel's slider keeps the tolerance positive; the pass refuses any other.
        if (scene_.drawAdaptive(editor.net(), editor.netRevision(), editor.camera(), vp.width, vp.height, d.surface,
                                d.adaptivePixels))
            ++evaluations_;
        adaptivePixels_ = d.adaptivePixels;
    } else {
        scene_.draw(editor.net(), editor.camera(), vp.width, vp.height, d.surface, editor.grabbing() || editor.nudging());
    }
    // Each finished pass goes to the GPU at once, to be drawn while this
    // thread prepares the next (llvmpipe rasterises a flushed scene on its
    // threads while this one bins the next: the 64 x 64 orbit's draw and
    // swap took 0.16 .. 0.75 ms less in four runs, frames alternating).
    glFlush();
    if (!d.controlNet) return;
    OverlayDrawParams overlay;
    overlay.view = editor.camera().view();
    overlay.projection = editor.camera().projection(vp.aspect());
    overlay.selected = editor.selected().value_or(-1);
    overlay.hovered = editor.hovered().value_or(-1);
    overlay.xray = d.xray;
    overlay.pointSize = pointSize(editor, overlay.pointSize);
    overlay_.setMarks(marks(editor));
    overlay_.draw(overlay);
    glFlush();  // the panel's ImGui frame is built on the CPU next
}

const std::vector<float>& EditorRenderer::marks(const Editor& editor) {
    MarksKey key{editor.netRevision(), editor.selection(), editor.proportional()};
    if (marksKey_ && *marksKey_ == key) return marks_;
    marks_.assign(std::size_t(editor.net().pointCount()), 0.0f);
    if (editor.proportional().on)
        for (const WeightedPoint& p : editor.softWeights()) marks_[std::size_t(p.point)] = float(p.weight);
    for (int p : editor.selection().points()) marks_[std::size_t(p)] = 2.0f;
    marksKey_ = std::move(key);
    return marks_;
}

float EditorRenderer::pointSize(const Editor& editor, float size) {
    PointSizeKey key{editor.netRevision(), editor.camera(), editor.viewport(), size};
    if (pointSizeKey_ && *pointSizeKey_ == key) return pointSize_;
    pointSize_ = crowdedPointSize(editor.net(), editor.camera(), editor.viewport(), size);
    pointSizeKey_ = std::move(key);
    return pointSize_;
}

std::string EditorRenderer::adaptiveDescription() const {
    if (!adaptiveDrawn_) return {};
    const AdaptiveStats stats = scene_.adaptiveStats();
    return fmt::format("adaptive {:g} px, bounded: levels {} .. {}", adaptivePixels_, stats.lowestLevel, stats.highestLevel);
}

}  // namespace donut::editor
