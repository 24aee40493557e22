#pragma once
// Draws one editor frame: the surface (re-evaluated only when the net or N
// changed) and the control net overlay, from the Editor's state. Times the
// evaluation by the wall clock around the dispatch and a glFinish, only when
// it ran (llvmpipe's GL_TIME_ELAPSED does not see compute work).
#include "editor/core/editor.h"
#include "editor/core/surface_probe.h"
#include "render/scene_renderer.h"

#include "passes/overlay_pass.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace donut::editor {

struct EditorRendererDesc {
    std::string shaderDir;
    const HeightField* bump = nullptr;
    glm::vec3 background{0.12f, 0.12f, 0.14f};
    float drawEdgePixels = 2.0f;  // DrawTuning::drawEdgePixels
    std::int64_t editTriangleBudget = 0;  // DrawTuning::editTriangleBudget
};

class EditorRenderer {
public:
    explicit EditorRenderer(const EditorRendererDesc& desc);

    // Evaluates what changed; a level the GPU refuses goes back to the
    // Editor (levelRefused) and the previous surface stays.
    void prepare(Editor& editor);
    // Into the bound framebuffer, viewport set by the caller.
    void draw(const Editor& editor);

    // Of the last evaluation that ran (0 before the first).
    double evaluationMilliseconds() const { return scene_.evaluationMilliseconds(); }
    // Only one evaluation so far: its time includes compiling the kernel
    // (llvmpipe compiles at the first dispatch).
    bool evaluationIncludesCompile() const { return evaluations_ == 1; }
    std::size_t vertexCount() const { return adaptiveDrawn_ ? scene_.adaptiveStats().vertices : scene_.vertexCount(); }
    std::size_t triangleCount() const {
        return adaptiveDrawn_ ? scene_.adaptiveStats().triangles : scene_.triangleCount();
    }
    // "adaptive 0.5 px: levels 20 .. 24" after an adaptive frame, else empty
    // (the GPU's totals, read back once per adaptive evaluation).
    std::string adaptiveDescription() const;
    int evaluatedLevel() const { return evaluatedLevel_; }
    const DrawLevel& lastDraw() const { return scene_.lastDraw(); }
    int previewLevel() const { return scene_.previewLevel(); }  // 0: N itself is evaluated
    // The colour range of the last colour-mapped analysis draw (none after other modes).
    std::optional<AnalysisRange> analysisRange() const { return scene_.lastAnalysisRange(); }
    // The curvature probe while an analysis view is shown (docs/analysis.md), else none.
    const std::optional<SurfaceProbe>& probe() const { return probe_; }
    // The probe's principal directions: k1's magenta, k2's white (a black middle), this many pixels long.
    static constexpr glm::vec3 k1Colour{1.0f, 0.25f, 0.85f}, k2Colour{1.0f, 1.0f, 1.0f};
    static constexpr double probePixels = 64.0;

private:
    // The overlay's per-point marks: the selection, and the soft weights
    // while proportional editing is on (recomputed only when they can change).
    const std::vector<float>& marks(const Editor& editor);
    // The overlay's point size for this view (point_size.h), recomputed only
    // when the net, the camera or the viewport changed.
    float pointSize(const Editor& editor, float size);
    // The probe (analysis views only) and its principal directions over the scene.
    void drawProbe(const Editor& editor, const OverlayDrawParams& params);

    float adaptivePixels_ = 0.0f;
    bool adaptiveDrawn_ = false;
    SceneRenderer scene_;
    OverlayPass overlay_;
    ProbeTracker probeTracker_;
    std::optional<SurfaceProbe> probe_;
    glm::vec3 background_;
    int evaluations_ = 0;
    int evaluatedLevel_ = 0;
    struct MarksKey {
        std::uint64_t netRevision = 0;
        Selection selection;
        ProportionalSettings proportional;
        bool operator==(const MarksKey&) const = default;
    };
    std::optional<MarksKey> marksKey_;
    std::vector<float> marks_;
    struct PointSizeKey {
        std::uint64_t netRevision = 0;
        OrbitCamera camera;
        Viewport viewport;
        float size = 0.0f;
        bool operator==(const PointSizeKey&) const = default;
    };
    std::optional<PointSizeKey> pointSizeKey_;
    float pointSize_ = 0.0f;
};

}  // namespace donut::editor
