#include "editor/app/editor_renderer.h"

#include "engine/error.h"

namespace donut::editor {

namespace {

gl::QueryName makeQuery() {
    GLuint id = 0;
    glGenQueries(1, &id);
    return gl::QueryName(id);
}

SurfaceShading toSurfaceShading(DebugShading shading) {
    switch (shading) {
        case DebugShading::normals: return SurfaceShading::normals;
        case DebugShading::patchId: return SurfaceShading::patchId;
        case DebugShading::phong: break;
    }
    return SurfaceShading::shaded;
}

}  // namespace

EditorRenderer::EditorRenderer(const EditorRendererDesc& desc)
    : scene_({desc.shaderDir, desc.bump}), overlay_({desc.shaderDir}), background_(desc.background), timer_(makeQuery()) {}

void EditorRenderer::collectTimer() {
    if (!timerPending_) return;
    GLint available = 0;
    glGetQueryObjectiv(timer_.id(), GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) return;
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(timer_.id(), GL_QUERY_RESULT, &nanoseconds);
    evaluationMs_ = double(nanoseconds) * 1e-6;
    timerPending_ = false;
}

void EditorRenderer::prepare(Editor& editor) {
    collectTimer();
    const ControlNet& net = editor.net();
    if (net.rows() != netRows_ || net.cols() != netCols_) {
        netRows_ = net.rows();
        netCols_ = net.cols();
        editor.setMaxLevel(scene_.maxLevel(net));
    }
    const bool timing = !timerPending_;
    if (timing) glBeginQuery(GL_TIME_ELAPSED, timer_.id());
    bool dispatched = false;
    try {
        dispatched = scene_.evaluate(net, editor.level());
        evaluatedLevel_ = editor.level();
    } catch (const Error& e) {
        editor.levelRefused(evaluatedLevel_ > 0 ? evaluatedLevel_ : Editor::minLevel, e.what());
    }
    if (timing) {
        glEndQuery(GL_TIME_ELAPSED);
        timerPending_ = dispatched;
    }
    overlay_.setNet(net);
}

void EditorRenderer::draw(const Editor& editor) {
    const DisplaySettings& d = editor.display();
    const Viewport& vp = editor.viewport();
    clearFrame(background_);
    SceneStyle style;
    style.shading = toSurfaceShading(d.shading);
    style.bump = d.bump;
    style.bumpStrength = d.bumpStrength;
    style.fill = d.style != SurfaceStyle::wire;
    style.wireframe = d.style != SurfaceStyle::shaded;
    style.light = d.light;
    style.material = d.material;
    scene_.draw(editor.camera(), vp.aspect(), style);
    if (!d.controlNet) return;
    OverlayDrawParams overlay;
    overlay.view = editor.camera().view();
    overlay.projection = editor.camera().projection(vp.aspect());
    overlay.selected = editor.selected().value_or(-1);
    overlay.hovered = editor.hovered().value_or(-1);
    overlay.xray = d.xray;
    overlay_.draw(overlay);
}

}  // namespace donut::editor
