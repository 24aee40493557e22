#pragma once
// The donut's scene set-up, shared by `donut render` and the editor: the
// compute pass, the surface pass with its bump map, the adaptive mesh, and
// the mapping from a camera plus a style to the surface pass's draw parameters.
#include "engine/scene/bump_image.h"
#include "engine/scene/draw_level.h"
#include "engine/scene/orbit_camera.h"
#include "engine/scene/scene_style.h"
#include "engine/surface/control_net.h"
#include "engine/surface/net_revision.h"
#include "passes/adaptive_pass.h"
#include "passes/analysis_pass.h"
#include "passes/evaluate_pass.h"
#include "passes/surface_pass.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace donut {

struct SceneRendererDesc {
    std::string shaderDir;
    const HeightField* bump = nullptr;  // empty or nullptr: no bump
    // The draw's level of detail (engine/scene/draw_level.h): drawn edges of at most
    // about this many pixels (DrawTuning::drawEdgePixels), unless the style
    // is `exact`.
    float drawEdgePixels = 2.0f;
    // While `editing` (draw()), at most this many triangles (DrawTuning::editTriangleBudget); 0: no limit.
    std::int64_t editTriangleBudget = 0;
};

class SceneRenderer {
public:
    explicit SceneRenderer(const SceneRendererDesc& desc);

    // Re-evaluates only when the net's revision (engine/surface/net_revision.h) or
    // the level changed; returns whether it dispatched. A caller without an
    // editor hands nextNetRevision() for a net it has not evaluated. Throws
    // donut::Error for a level the GPU refuses, keeping the previous
    // surface. A `previewLevel` below `level` (the editor passes
    // the drawn level while a drag or nudge runs) evaluates only that many
    // vertices per patch edge, into a pass of its own, and draws all of them:
    // an edit at N = 725 costs what one at N = 17 does, and the full level is
    // evaluated again when the edit ends.
    bool evaluate(const ControlNet& net, int level, std::uint64_t revision, int previewLevel = 0);
    bool previewing() const { return previewing_; }
    float orientation() const { return orientation_; }  // of the last evaluated net (netOrientation)
    int previewLevel() const { return previewing_ ? preview_.grid().level : 0; }
    // Wall clock of the last dispatch to its end (glFinish), ms.
    double evaluationMilliseconds() const { return evaluationMs_; }
    // Into the bound framebuffer of width x height pixels (depth test on);
    // clears nothing. `net` is the one evaluated last, for the level of
    // detail; `editing` (a drag or nudge runs) keeps the grid within the
    // triangle budget. Returns the level it drew.
    DrawLevel draw(const ControlNet& net, const OrbitCamera& camera, int width, int height, const SceneStyle& style,
                   bool editing = false);

    // The adaptive mesh (docs/adaptive.md) instead: per-patch levels the GPU
    // chooses for `pixels` pixels from this camera, evaluated only when the
    // net's revision, the camera, the viewport height or the tolerance
    // changed (then timed as evaluate() is), drawn GPU-driven in `style`
    // (its `exact` has no meaning here; an analysis mode is drawn in Phong:
    // analysis reads the uniform grid). Needs no evaluate() first. Returns
    // whether it evaluated; throws donut::Error for a tolerance that is not
    // positive.
    bool drawAdaptive(const ControlNet& net, std::uint64_t revision, const OrbitCamera& camera, int width, int height,
                      const SceneStyle& style, float pixels);
    // Of the last adaptive evaluation (reads the GPU's totals back once per evaluation).
    AdaptiveStats adaptiveStats() const { return adaptive_ ? adaptive_->stats() : AdaptiveStats{}; }

    // The highest N the compute pass takes for this net (its patches, and the closing rows where clamped).
    int maxLevel(const ControlNet& net) const { return evaluate_.maxLevel(net); }
    std::size_t vertexCount() const { return drawnPass().grid().vertexCount(); }  // evaluated
    // Of the last draw, before back faces are culled.
    std::size_t triangleCount() const {
        return SurfacePass::triangleCount(drawnPass().grid(), previewing_ ? preview_.grid().level : lastDraw_.drawn);
    }
    // The level of detail N asks for (a preview draws its whole grid).
    const DrawLevel& lastDraw() const { return lastDraw_; }
    // The colour range the last draw in a colour-mapped analysis mode used
    // (typed, or from the surface: automaticRange), for a legend; none after
    // other modes. The automatic one is kept while `editing` (a gesture) and
    // formed from the surface on the first draw after it.
    std::optional<AnalysisRange> lastAnalysisRange() const { return lastAnalysisRange_; }

private:
    const EvaluatePass& drawnPass() const { return previewing_ ? preview_ : evaluate_; }
    SurfaceDrawParams drawParams(const OrbitCamera& camera, int width, int height, const SceneStyle& style) const;
    // netOrientation(net), computed once per revision.
    float orientationFor(const ControlNet& net, std::uint64_t revision);
    // Runs `dispatch` (callers first make sure there is work: it waits for the GPU);
    // when it returns true, the wall clock to its end (glFinish) becomes evaluationMs_.
    template <class Dispatch>
    bool timed(Dispatch&& dispatch);
    // In an analysis mode: the curvature of the drawn grid (evaluated when the
    // net's revision or the grid changed) and the colour range, into params.
    // While `editing` the automatic range is kept (formed again after).
    void prepareAnalysis(const ControlNet& net, const SceneStyle& style, bool editing, SurfaceDrawParams& params);

    std::string shaderDir_;

    EvaluatePass evaluate_;
    EvaluatePass preview_;
    SurfacePass surface_;
    std::unique_ptr<AdaptivePass> adaptive_;  // created on first use
    std::unique_ptr<AnalysisPass> analysis_;  // created when an analysis mode is first drawn
    // The automatic range of the last analysis evaluation, per mode (none: not formed yet).
    std::array<std::optional<AnalysisRange>, SURFACE_MODE_COUNT> automaticRanges_;
    bool automaticRangesStale_ = false;  // evaluated since they were formed (during a gesture)
    std::optional<AnalysisRange> lastAnalysisRange_;
    int level_ = 0;  // N
    std::uint64_t revision_ = 0;  // of the net evaluated last
    bool previewing_ = false;
    float drawEdgePixels_;
    std::int64_t editTriangleBudget_;
    float orientation_ = 1.0f;
    std::optional<std::uint64_t> orientationRevision_;
    double evaluationMs_ = 0.0;
    DrawLevel lastDraw_;
};

// The wire colour that reads over the fill, or alone.
glm::vec3 wireColour(bool overFill);
void clearFrame(const glm::vec3& background);

}  // namespace donut
