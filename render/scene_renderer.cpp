#include "render/scene_renderer.h"

#include "engine/mesh/surface_mesh.h"

#include <algorithm>
#include <chrono>

namespace donut {

SceneRenderer::SceneRenderer(const SceneRendererDesc& desc)
    : shaderDir_(desc.shaderDir),
      evaluate_({desc.shaderDir}), preview_({desc.shaderDir}), surface_({desc.shaderDir}),
      drawEdgePixels_(desc.drawEdgePixels), editTriangleBudget_(desc.editTriangleBudget) {
    surface_.setBumpMap(desc.bump);
}

template <class Dispatch>
bool SceneRenderer::timed(Dispatch&& dispatch) {
    // What the GPU still has queued (the last frame's raster on llvmpipe) is not this dispatch's time.
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    if (!dispatch()) return false;
    // The wall clock to the dispatch's end: the compute pass's time, as
    // donut-bench's evaluate rows take it (GL_TIME_ELAPSED does not time
    // compute work on llvmpipe).
    glFinish();
    evaluationMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return true;
}

float SceneRenderer::orientationFor(const ControlNet& net, std::uint64_t revision) {
    if (orientationRevision_ != revision) {
        orientation_ = netOrientation(net);
        orientationRevision_ = revision;
    }
    return orientation_;
}

bool SceneRenderer::evaluate(const ControlNet& net, int level, std::uint64_t revision, int previewLevel) {
    // A preview has a pass of its own: the full one keeps its buffers (and
    // what it evaluated) for when the edit ends.
    const bool preview = previewLevel >= 2 && previewLevel < level;
    level_ = level;
    revision_ = revision;
    previewing_ = preview;
    EvaluatePass& pass = preview ? preview_ : evaluate_;
    const int passLevel = preview ? previewLevel : level;
    // Most frames change nothing: no GPU wait for them.
    if (pass.upToDate(net, passLevel, revision)) return false;
    if (!timed([&] { return pass.evaluate(net, passLevel, revision); })) return false;
    // The orientation (a CPU evaluation of the patch corners) only changes
    // with the net, and is not part of the time.
    orientationFor(net, revision);
    return true;
}

SurfaceDrawParams SceneRenderer::drawParams(const OrbitCamera& camera, int width, int height,
                                            const SceneStyle& style) const {
    const float aspect = float(std::max(width, 1)) / float(std::max(height, 1));
    SurfaceDrawParams params;
    params.view = camera.view();
    params.projection = camera.projection(aspect);
    params.style = style;
    params.wireColour = wireColour(style.fill);
    params.orientation = orientation_;
    return params;
}

DrawLevel SceneRenderer::draw(const ControlNet& net, const OrbitCamera& camera, int width, int height,
                              const SceneStyle& style, bool editing) {
    SurfaceDrawParams params = drawParams(camera, width, height, style);
    // The level of detail N's grid asks for; a preview draws all of its own
    // (coarser) grid, which the next evaluate() follows.
    lastDraw_ = style.exact ? DrawLevel{level_, level_, 0.0f}
                            : chooseDrawLevel(level_, longestPatchEdgePixels(net, params.projection * params.view, width, height),
                                              drawEdgePixels_);
    if (editing && !style.exact) lastDraw_ = withinTriangleBudget(lastDraw_, net.patchCount(), editTriangleBudget_);
    params.drawnLevel = previewing_ ? 0 : lastDraw_.drawn;
    const EvaluatePass& drawn = drawnPass();
    prepareAnalysis(net, style, editing, params);
    surface_.setDomain(net);  // texture coordinates along its knots (uploads only a change)
    surface_.draw(drawn.buffers(), drawn.grid(), params);
    return lastDraw_;
}

void SceneRenderer::prepareAnalysis(const ControlNet& net, const SceneStyle& style, bool editing,
                                    SurfaceDrawParams& params) {
    lastAnalysisRange_.reset();
    if (!style.fill || !analysisMode(style.shading)) return;
    if (!analysis_) analysis_ = std::make_unique<AnalysisPass>(shaderDir_);
    if (analysis_->evaluate(net, drawnPass().grid().level, revision_)) automaticRangesStale_ = true;
    // During a gesture the automatic range stays: no read-back (a wait for
    // the GPU) every frame, and a legend that holds still while the surface
    // moves under it. The first draw after the gesture forms it again.
    if (automaticRangesStale_ && !editing) {
        automaticRanges_ = {};
        automaticRangesStale_ = false;
    }
    params.analysis = analysis_.get();
    if (!colourMapMode(style.shading)) return;
    std::optional<AnalysisRange>& automatic = automaticRanges_[std::size_t(style.shading)];
    // Draft needs no values (its range is the angles' own): no read-back.
    if (!style.analysis.range && !automatic)
        automatic = automaticRange(style.shading,
                                   style.shading == SurfaceShading::draft ? std::vector<glm::vec4>{} : analysis_->readBack(),
                                   orientation_);
    params.analysisRange = style.analysis.range.value_or(*automatic);
    lastAnalysisRange_ = params.analysisRange;
}

bool SceneRenderer::drawAdaptive(const ControlNet& net, std::uint64_t revision, const OrbitCamera& camera, int width,
                                 int height, const SceneStyle& style, float pixels) {
    if (!adaptive_) adaptive_ = std::make_unique<AdaptivePass>(AdaptivePassDesc{shaderDir_});
    const float orientation = orientationFor(net, revision);
    // The analysis modes read the uniform grid's curvature (`render` refuses
    // --adaptive with them); the adaptive mesh is drawn in Phong instead.
    SceneStyle adaptiveStyle = style;
    if (analysisMode(style.shading)) adaptiveStyle.shading = SurfaceShading::shaded;
    SurfaceDrawParams params = drawParams(camera, width, height, adaptiveStyle);
    const ScreenView screen{params.view, params.projection, height, pixels, camera.nearPlane()};
    const bool evaluated = !adaptive_->upToDate(net, revision, screen) &&
                           timed([&] { return adaptive_->evaluate(net, revision, screen, orientation); });
    const bool open = net.uDirection().closure == Closure::clamped || net.vDirection().closure == Closure::clamped;
    surface_.drawAdaptive(*adaptive_, params, open);
    return evaluated;
}

glm::vec3 wireColour(bool overFill) { return overFill ? glm::vec3(0.08f) : glm::vec3(0.85f, 0.7f, 0.3f); }

void clearFrame(const glm::vec3& background) {
    glClearColor(background.x, background.y, background.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

}  // namespace donut
