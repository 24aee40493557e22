#pragma once
// The Dear ImGui panel and HUD of the windowed editor: statistics, display
// switches, light and material, the selected point's typed coordinates,
// undo / save / load, the autosave restore offer and the binding legend. It
// only calls Editor commands, like the input actions do.
#include "editor/core/autosave.h"
#include "editor/core/editor.h"
#include "editor/core/surface_probe.h"
#include "editor/core/window_layout.h"
#include "engine/scene/draw_level.h"

#include "input/input_system.h"

#include <array>
#include <string>
#include <optional>

namespace donut::editor {

// What the HUD reports about the frames, from the session.
struct HudNumbers {
    double frameMilliseconds = 0.0;  // moving median of real frame-to-frame intervals
    double framesPerSecond = 0.0;
    double evaluationMilliseconds = 0.0;  // wall clock + glFinish of the last evaluation
    bool evaluationIncludesCompile = false;
    std::size_t vertices = 0;             // evaluated
    std::size_t triangles = 0;            // drawn, before culling
    DrawLevel drawLevel;
    std::string adaptive;  // EditorRenderer::adaptiveDescription(): empty unless adaptive
    int previewLevel = 0;  // evaluated at this level while an edit runs; 0: at N
    bool idle = false;     // the last frame before the window sleeps until something changes
    std::optional<AnalysisRange> analysisRange;  // EditorRenderer::analysisRange(): the colour map's, as drawn
    std::optional<SurfaceProbe> probe;           // EditorRenderer::probe(): analysis views only
};

// ImGui::SameLine() when an item `width` wide (window units) still fits on
// this row of the window, else nothing: the item starts the next row. Rows
// of buttons wrap in a narrow window instead of running past its edge.
void sameLineIfFits(float width);
// An item's width on this row, at most `preferred`, that leaves its `label` room.
float widthBeforeLabel(float preferred, const char* label);
// A button's width for `label` (SmallButton: the same width, less height).
float buttonWidth(const char* label);

class EditorPanel {
public:
    // `restorable`: an autosaved net to offer (never in replays).
    EditorPanel(const Editor& editor, std::optional<ControlNet> restorable);

    bool offerPending() const { return restorable_.has_value(); }

    // Between ImGui::NewFrame() and ImGui::Render(). The panel fills the
    // layout's panel box (framebuffer pixels; window_layout.h), none when it
    // is empty; the HUD sits at the view's top right.
    void draw(Editor& editor, const input::InputSystem& input, const HudNumbers& stats, const Autosave& autosave,
              const Logger& log, const WindowLayout& layout, float pixelsPerUnit);

private:
    void drawHud(const Editor& editor, const HudNumbers& stats, const PixelBox& view, float unit, const Logger& log) const;
    // The HUD's shading line (the analysis view's mode and range) and the
    // probe's; the shading line is logged once each time the mode changes.
    void drawHudShading(const Editor& editor, const HudNumbers& stats, const Logger& log) const;
    // The colour legend over the view's left side (render/analysis_legend.h's painter).
    void drawLegendOverView(const Editor& editor, const HudNumbers& stats, const PixelBox& view, float unit) const;
    // The analysis view's parameters, shown while one is on.
    void drawAnalysis(Editor& editor, const HudNumbers& stats);
    // The colour map's range: automatic, or typed low / high (refused with a line when not low < high).
    void drawAnalysisRange(AnalysisStyle& style, const HudNumbers& stats);
    void drawRestoreOffer(Editor& editor, const Autosave& autosave, const Logger& log);
    void drawDisplay(Editor& editor);
    void drawSelection(Editor& editor);
    // The selection, transforms with typed values, soft edits and
    // refinement (editor_panel_editing.cpp).
    void drawEditing(Editor& editor);
    void drawFile(Editor& editor, const input::InputSystem& input);
    void drawLighting(Editor& editor);
    void drawLegend(const input::InputSystem& input) const;

    std::optional<ControlNet> restorable_;
    std::array<char, 1024> savePath_{}, loadPath_{};
    std::string fieldSavePath_;  // the editor's save path when the Save field last took it
    // A point's position as shown: while a gesture moves the net, refreshed
    // 4 times a second, as the HUD's frame time (each change renders that
    // ImGui window again, UiLayer: about 4 ms for the panel and 1 ms for the
    // HUD a frame on a software rasteriser); else every frame.
    struct ShownPoint {
        glm::vec3 position{0.0f};
        float weight = 1.0f;
        std::optional<int> point;
        double at = -1.0;  // ImGui's clock when it last followed the point
        // Follows `point` now unless a gesture moves it and the last refresh is recent.
        void follow(const Editor& editor, int point, bool hold = false);
    };
    ShownPoint typed_;     // the panel's position field (held while the user types in it)
    mutable ShownPoint hudPoint_;
    mutable std::optional<SurfaceShading> loggedShading_;  // the mode whose HUD line was logged last
    struct Typed {  // the typed transform values
        glm::vec3 move{0.0f};
        float degrees = 30.0f;
        int axis = 0;  // 0: view, 1..3: X, Y, Z
        float factor = 1.5f;
        float push = 0.1f;
        float weightFactor = 2.0f;
    } typedTransform_;
    int preset_ = 0;  // the "New" choice, an index of netPresets()
    AnalysisRange typedRange_;  // the colour range's fields
    std::string rangeProblem_;  // why the last typed range was refused; empty: it was taken
};

}  // namespace donut::editor
