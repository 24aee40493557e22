#pragma once
// The editor, with no GL and no devices: a thin façade over its parts, each
// its own class in editor/core/, reached through an accessor:
//   document()  EditorDocument: the net, revisions, undo history, save path
//   selector()  SelectionController: the selection, picks, boxes, hover
//   gestures()  GestureController: grab, nudges, transforms, typed values,
//               pivot, proportional editing, axis lock, symmetry
//   levels()    LevelPolicy: the tessellation level chosen / allowed / used
//   view()      EditorView: the camera and the viewport
//   display()   DisplaySettings: what is drawn and how
// The façade itself does what spans parts: undo / redo, reset, save / load
// and refinement (each ends the edit in progress and tells the selection
// and symmetry that the net was replaced). EditorInput drives it from the
// input layer's actions; the panel calls it directly; tests do both.
#include "editor/core/display_settings.h"
#include "editor/core/editor_document.h"
#include "editor/core/editor_view.h"
#include "editor/core/gesture_controller.h"
#include "editor/core/level_policy.h"
#include "editor/core/picking.h"
#include "editor/core/selection.h"
#include "editor/core/selection_controller.h"
#include "editor/core/status_line.h"

#include "engine/base/log.h"
#include "engine/scene/render_config.h"
#include "engine/surface/control_net.h"
#include "engine/surface/net_refine.h"
#include "engine/surface/tessellation_limits.h"

#include <optional>
#include <string>
#include <utility>

namespace donut::editor {

struct EditorSettings {
    int level = defaultTessellationLevel;
    // The GPU's limit for the net; the host sets the real one once it has a
    // context (until then any requested level is kept, not clamped).
    int maxLevel = 1 << 20;
    std::string savePath = "donut_net.json";
    RenderConfig config;     // the defaults that the reset buttons return to
    float fineFactor = 0.1f; // moves while "fine" is held
    float pickRadiusPixels = 12.0f;
    Viewport viewport;
    bool exactDraw = false;  // the display's "draw every vertex" at start
};

class Editor {
public:
    Editor(ControlNet net, EditorSettings settings, const Logger& log);
    Editor(const Editor&) = delete;  // the parts refer to each other
    Editor& operator=(const Editor&) = delete;

    const EditorDocument& document() const { return document_; }
    const ControlNet& net() const { return document_.net(); }
    const Selection& selection() const { return selector_.current(); }
    SelectionController& selector() { return selector_; }
    const SelectionController& selector() const { return selector_; }
    GestureController& gestures() { return gestures_; }
    const GestureController& gestures() const { return gestures_; }
    LevelPolicy& levels() { return levels_; }
    const LevelPolicy& levels() const { return levels_; }
    EditorView& view() { return view_; }
    const EditorView& view() const { return view_; }
    DisplaySettings& display() { return display_; }
    const DisplaySettings& display() const { return display_; }
    void resetLightAndMaterial();  // the config's light, material and bump

    void undo();
    void redo();
    void resetNet();  // back to the seed's donut, as an undoable step
    // The panel's "New": the preset of that name (net_presets.h) as an undoable step; false for no such preset.
    bool newNet(const std::string& preset);
    bool save();      // to document().savePath()
    bool saveAs(const std::string& path);
    // A bad file is refused with a message and the current net kept.
    bool load(const std::string& path);
    // Replaces the net (restore from autosave) as one undo step; `savePathBefore`:
    // the step also changed the save path (a load), and undo restores it.
    void replaceNet(ControlNet net, const std::string& label, std::optional<std::string> savePathBefore = std::nullopt);
    // Exact refinement, "refine all" (engine/surface/net_refine.h): every
    // span of the direction halved, one undo step.
    bool refine(RefineDirection direction);
    // One knot (Rhino's InsertKnot) in u (rows) or v (cols): at the parameter
    // under `pointer` (normalised device coordinates) when it is on the
    // surface, else at the middle of the span of the active point (the one
    // holding its Greville abscissa); one undo step, surface unchanged.
    bool insertKnot(RefineDirection direction, std::optional<glm::vec2> pointer);
    // The largest sampled surface difference of the last refinement, relative to the extent.
    std::optional<double> lastRefinementDifference() const { return refineDifference_; }

    void requestScreenshot() { screenshotRequested_ = true; }
    bool takeScreenshotRequest() { return std::exchange(screenshotRequested_, false); }
    bool screenshotRequested() const { return screenshotRequested_; }

    // The last thing the editor said (also logged), for the HUD.
    const std::string& status() const { return status_.text(); }

private:
    void finishEdits();  // ends a grab, nudge or box in progress, keeping what moved
    void netReplaced();  // after undo / redo / reset / load: checks selection and symmetry
    // A refined net in place of the current one, the selection following it.
    void takeRefined(TrackedNet refined, RefineDirection direction, const std::string& label);

    RenderConfig config_;  // the defaults that the reset buttons return to
    StatusLine status_;
    EditorDocument document_;
    EditorView view_;
    DisplaySettings display_;
    LevelPolicy levels_;
    SelectionController selector_;
    GestureController gestures_;
    std::optional<double> refineDifference_;
    bool screenshotRequested_ = false;
};

}  // namespace donut::editor
