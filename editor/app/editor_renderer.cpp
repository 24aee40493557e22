#include "editor/app/editor_renderer.h"

#include "editor/core/point_size.h"
#include "engine/base/error.h"

#include <fmt/format.h>

namespace donut::editor {

EditorRenderer::EditorRenderer(const EditorRendererDesc& desc)
    : scene_({desc.shaderDir, desc.bump, desc.drawEdgePixels, desc.editTriangleBudget}),
      overlay_({desc.shaderDir}), background_(desc.background) {}

void EditorRenderer::prepare(Editor& editor) {
    const ControlNet& net = editor.net();
    // Cheap (arithmetic on the GPU's limits), and an editor may be new.
    if (const int max = scene_.maxLevel(net); max != editor.levels().maxLevel()) editor.levels().setMaxLevel(max);
    overlay_.setNet(net, editor.document().netRevision());
    // The adaptive draw evaluates its own mesh (draw()); the grid waits until it is drawn again.
    if (editor.display().adaptive) return;
    try {
        // While a drag or nudge runs, only what the draw uses (SceneRenderer).
        const bool editing = editor.gestures().grabbing() || editor.gestures().nudging();
        const DrawLevel& drawn = scene_.lastDraw();
        const int preview = editing && !editor.display().surface.exact && drawn.coarsened() ? drawn.drawn : 0;
        if (scene_.evaluate(net, editor.levels().level(), editor.document().netRevision(), preview)) ++evaluations_;
        evaluatedLevel_ = editor.levels().level();
    } catch (const Error& e) {
        editor.levels().refused(evaluatedLevel_ > 0 ? evaluatedLevel_ : minTessellationLevel, e.what());
    }
}

void EditorRenderer::draw(const Editor& editor) {
    const DisplaySettings& d = editor.display();
    const Viewport& vp = editor.view().viewport();
    clearFrame(background_);
    adaptiveDrawn_ = d.adaptive;
    if (d.adaptive) {
        // The panel's slider keeps the tolerance positive; the pass refuses any other.
        if (scene_.drawAdaptive(editor.net(), editor.document().netRevision(), editor.view().camera(), vp.width, vp.height, d.surface,
                                d.adaptivePixels))
            ++evaluations_;
        adaptivePixels_ = d.adaptivePixels;
    } else {
        scene_.draw(editor.net(), editor.view().camera(), vp.width, vp.height, d.surface, editor.gestures().grabbing() || editor.gestures().nudging());
    }
    // Each finished pass goes to the GPU at once, to be drawn while this
    // thread prepares the next (llvmpipe rasterises a flushed scene on its
    // threads while this one bins the next: the 64 x 64 orbit's draw and
    // swap took 0.16 .. 0.75 ms less in four runs, frames alternating).
    glFlush();
    OverlayDrawParams overlay;
    overlay.view = editor.view().camera().view();
    overlay.projection = editor.view().camera().projection(vp.aspect());
    if (d.controlNet) {
        overlay.selected = editor.selection().active().value_or(-1);
        overlay.hovered = editor.selector().hovered().value_or(-1);
        overlay.xray = d.xray;
        overlay.pointSize = pointSize(editor, overlay.pointSize);
        overlay_.setMarks(marks(editor));
        overlay_.draw(overlay);
    }
    drawProbe(editor, overlay);  // over the net too
    glFlush();  // the panel's ImGui frame is built on the CPU next
}

void EditorRenderer::drawProbe(const Editor& editor, const OverlayDrawParams& params) {
    probe_.reset();
    if (!analysisMode(editor.display().surface.shading)) return;
    probe_ = probeTracker_.update(editor);
    if (!probe_) return;
    const double length = worldLength(editor.view().camera(), editor.view().viewport(), probe_->position, probePixels);
    const std::vector<ProbeSegment> lines = principalSegments(*probe_, length);
    // Each line three times, a pixel apart across it: lines wider than one
    // pixel are not in a forward-compatible core context.
    const double pixel = length / probePixels;
    std::vector<OverlaySegment> segments;
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const glm::dvec3 across = k == 0 ? probe_->curvature.direction2 : probe_->curvature.direction1;
        for (const double offset : {-pixel, 0.0, pixel}) {
            const glm::vec3 shift(across * offset);
            // k2's white has a black middle, which reads over zebra's white stripes too.
            const glm::vec3 colour = k == 0 ? k1Colour : (offset == 0.0 ? glm::vec3(0.0f) : k2Colour);
            segments.push_back({lines[k].a + shift, lines[k].b + shift, colour});
        }
    }
    overlay_.drawSegments(params, segments);
}

const std::vector<float>& EditorRenderer::marks(const Editor& editor) {
    MarksKey key{editor.document().netRevision(), editor.selection(), editor.gestures().proportional()};
    if (marksKey_ && *marksKey_ == key) return marks_;
    marks_.assign(std::size_t(editor.net().pointCount()), 0.0f);
    if (editor.gestures().proportional().on)
        for (const WeightedPoint& p : editor.gestures().softWeights()) marks_[std::size_t(p.point)] = float(p.weight);
    for (int p : editor.selection().points()) marks_[std::size_t(p)] = 2.0f;
    marksKey_ = std::move(key);
    return marks_;
}

float EditorRenderer::pointSize(const Editor& editor, float size) {
    PointSizeKey key{editor.document().netRevision(), editor.view().camera(), editor.view().viewport(), size};
    if (pointSizeKey_ && *pointSizeKey_ == key) return pointSize_;
    pointSize_ = crowdedPointSize(editor.net(), editor.view().camera(), editor.view().viewport(), size);
    pointSizeKey_ = std::move(key);
    return pointSize_;
}

std::string EditorRenderer::adaptiveDescription() const {
    if (!adaptiveDrawn_) return {};
    const AdaptiveStats stats = scene_.adaptiveStats();
    return fmt::format("adaptive {:g} px, bounded: levels {} .. {}", adaptivePixels_, stats.lowestLevel, stats.highestLevel);
}

}  // namespace donut::editor
