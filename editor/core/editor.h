#pragma once
// The editor's document and commands, with no GL and no devices: the net,
// selection and hover, the grab (drag in the plane through the point parallel
// to the screen, axis lock, depth, fine), camera-relative nudges, typed
// coordinates, symmetric editing, undo / redo, reset, save / load, the
// tessellation level, display switches and the camera. EditorInput drives it
// from the input layer's actions; the panel calls it directly; tests do both.
#include "editor/core/display_settings.h"
#include "editor/core/edit_history.h"
#include "editor/core/gesture.h"
#include "editor/core/picking.h"
#include "editor/core/proportional.h"
#include "editor/core/selection.h"
#include "editor/core/symmetry.h"
#include "editor/core/transform.h"
#include "editor/core/view_geometry.h"

#include "engine/control_net.h"
#include "engine/log.h"
#include "engine/net_refine.h"
#include "engine/net_revision.h"
#include "engine/orbit_camera.h"
#include "engine/render_config.h"
#include "engine/surface_raycast.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace donut::editor {

struct EditorSettings {
    int level = 33;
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
    static constexpr int minLevel = 2;

    Editor(ControlNet net, EditorSettings settings, const Logger& log);

    // --- the net
    const ControlNet& net() const { return net_; }
    // New on every change, drags included: when the GPU re-evaluates. Unique
    // in the process (engine/net_revision.h), so a renderer that outlives
    // one editor never mistakes the next one's net for what it holds.
    std::uint64_t netRevision() const { return netRevision_; }
    // Bumped per finished edit, undo, redo, reset and load: when autosave writes.
    std::uint64_t editRevision() const { return editRevision_; }
    const EditHistory& history() const { return history_; }

    // --- selection: one active point plus a set (selection.h)
    std::optional<int> selected() const { return selection_.active(); }  // the active point
    const Selection& selection() const { return selection_; }
    std::optional<int> hovered() const { return hovered_; }
    void select(std::optional<int> point);  // the point alone (active), or nothing
    void selectNext() { select(selection_.stepped(+1)); }
    void selectPrevious() { select(selection_.stepped(-1)); }
    // The point under a screen position (normalised device coordinates).
    std::optional<int> pointUnder(glm::vec2 screen) const;
    void hoverAt(std::optional<glm::vec2> screen);  // empty: no pointer
    // Selects the point under the pointer, or clears the selection.
    bool pickAt(glm::vec2 screen);
    // The point under the pointer joins or leaves the set.
    void toggleAt(glm::vec2 screen);
    void changeSelection(SelectionCommand command);
    // Box selection: from where it began (anchored in the scene, so a gamepad
    // crosshair spans a box as the view moves) to the pointer; the points
    // inside that picking could see join, or leave with `remove`.
    void beginBox(glm::vec2 screen);
    void boxTo(glm::vec2 screen) { if (box_) box_->now = screen; }
    void finishBox(bool remove);
    void cancelBox() { box_.reset(); }
    // Pixels, while a box is drawn.
    std::optional<ScreenRect> boxRect() const { return box_ ? box_->rect(camera_, settings_.viewport) : std::nullopt; }

    // --- grab: press, drag, release (one undo step)
    bool beginGrab(glm::vec2 screen);  // picks; true when a point is now held
    void dragTo(glm::vec2 screen, bool fine);
    void dragDepth(float units, bool fine);  // + away from the camera
    void finishGrab();
    void cancelGrab();  // puts the points back; no undo step
    bool grabbing() const { return grab_.has_value(); }

    // --- held edits of the selection: calls until endNudge() are one undo
    // step (a held key or stick); another kind ends the one before.
    // Moves are camera-relative (right, up, away) world units.
    void nudge(const glm::vec3& cameraRelative, bool fine);
    // rotate: degrees about the locked axis, else the view axis
    // (counter-clockwise on screen), about the pivot; scale: the natural
    // logarithm of the factor (+a then -a is no change) along the locked
    // axis, else in all three, about the pivot; push: world units along each
    // point's surface normal (+: out).
    void holdTransform(TransformKind kind, float amount);
    void endNudge();
    bool nudging() const { return gesture_.has_value() && !grab_; }

    // Typed values (the panel): each one undo step.
    bool transformSelection(TransformKind kind, const glm::vec3& vector, double amount);

    Pivot pivot() const { return pivot_; }
    void cyclePivot();
    const ProportionalSettings& proportional() const { return proportional_; }
    void setProportional(const ProportionalSettings& settings);
    void toggleProportional() { setProportional(proportional_.toggled()); }
    void changeProportionalRadius(float steps) { if (steps != 0.0f) setProportional(proportional_.widened(steps)); }
    void cycleFalloff() { setProportional(proportional_.withNextFalloff()); }
    // The points a transform would move now, with their weights.
    std::vector<WeightedPoint> softWeights() const;

    // --- exact refinement (engine/net_refine.h): one undo step
    bool refine(RefineDirection direction);
    // The largest sampled surface difference of the last refinement, relative to the extent.
    std::optional<double> lastRefinementDifference() const { return refineDifference_; }

    // Typed coordinates: one undo step; symmetric when that is on.
    bool setPointPosition(int point, const glm::vec3& position);

    AxisLock axisLock() const { return axisLock_; }
    void toggleAxisLock(AxisLock axis);  // the same axis again frees it

    bool symmetric() const { return symmetry_.has_value(); }
    const NetSymmetry* symmetry() const { return symmetry_ ? &*symmetry_ : nullptr; }
    // Turning it on is refused (false, with a message) for a net that has
    // none of the donut's symmetries.
    bool setSymmetric(bool on);

    void undo();
    void redo();
    void resetNet();  // back to the seed's donut, as an undoable step
    bool save();      // to settings.savePath
    bool saveAs(const std::string& path);
    // A bad file is refused with a message and the current net kept.
    bool load(const std::string& path);
    // Replaces the net (restore from autosave) as one undo step; `savePathBefore`:
    // the step also changed the save path (a load), and undo restores it.
    void replaceNet(ControlNet net, const std::string& label, std::optional<std::string> savePathBefore = std::nullopt);
    const std::string& savePath() const { return settings_.savePath; }
    bool unsavedChanges() const { return editRevision_ != savedRevision_; }

    // --- tessellation level N, minLevel .. maxLevel
    int level() const { return level_; }
    int maxLevel() const { return settings_.maxLevel; }
    void setMaxLevel(int level);  // lowers N to it; raises N back towards the chosen N
    bool setLevel(int level);  // false (and a message) when clamped
    void levelUp() { setLevel(level_ + 1); }
    void levelDown() { setLevel(level_ - 1); }
    // The GPU refused `level_`; `kept` stays.
    void levelRefused(int kept, const std::string& reason);

    // --- display and camera
    DisplaySettings& display() { return display_; }
    const DisplaySettings& display() const { return display_; }
    void resetLightAndMaterial();
    OrbitCamera& camera() { return camera_; }
    const OrbitCamera& camera() const { return camera_; }
    void frameCamera();  // the config's yaw / pitch, whole donut in view
    const Viewport& viewport() const { return settings_.viewport; }
    // A camera not moved since it was framed is framed again for a new shape
    // (a resized window, the panel shown or hidden); one the person moved stays.
    void setViewport(const Viewport& viewport);

    void requestScreenshot() { screenshotRequested_ = true; }
    bool takeScreenshotRequest() { return std::exchange(screenshotRequested_, false); }
    bool screenshotRequested() const { return screenshotRequested_; }

    // The last thing the editor said (also logged), for the HUD.
    const std::string& status() const { return status_; }
    const EditorSettings& settings() const { return settings_; }

private:
    void say(LogLevel level, const std::string& message);
    void sayMoved(const Gesture& gesture);  // "moved point P to (x, y, z)": the end of a gesture
    std::string moveRefusal_;  // of the move in progress, for sayMoved
    bool saidNothingSelected_ = false;  // since the transform keys were last let go
    // Finds the net's symmetries; off with the message `refusal` + why when it has none.
    bool findSymmetry(const char* refusal);
    // A gesture of `kind` over the selection (ending one of another kind);
    // false with nothing selected.
    bool beginGesture(TransformKind kind, const char* verb);
    // The net for `transform`; false (a message, the net as it was) when refused.
    bool advanceGesture(const Transform& transform);
    void finishGesture();
    // One step of a held gesture (a move's delta, or the others' amount).
    void holdStep(TransformKind kind, const glm::dvec3& delta, double amount);
    // A whole gesture in one step (typed values): one undo step.
    bool runGesture(Gesture gesture, const Transform& transform);
    std::string pointsLabel() const;  // "point 3" or "5 points"
    void commit(ControlNet before, const std::string& label);
    void netReplaced();  // after undo / redo / reset / load: checks selection and symmetry
    void finishEdits();  // ends a grab or nudge in progress, keeping it
    Ray pointerRay(glm::vec2 screen) const;
    const SurfaceRaycaster* occluder() const;

    const Logger& log_;
    EditorSettings settings_;
    ControlNet net_;
    std::uint64_t netRevision_ = nextNetRevision(), editRevision_ = 1, savedRevision_ = 1;
    EditHistory history_;
    Selection selection_;
    std::optional<int> hovered_;
    struct HoverKey {  // what hovered_ was picked for
        glm::vec2 screen;
        std::uint64_t netRevision;
        glm::mat4 view;
        float fov;
        int width, height;
        bool xray;
        bool operator==(const HoverKey&) const = default;
    };
    std::optional<HoverKey> hoverKey_;
    std::optional<PointerDrag> grab_;  // the mouse's part of a grab; the points' part is gesture_
    std::optional<Gesture> gesture_;
    std::optional<SelectionBox> box_;
    Pivot pivot_ = Pivot::median;
    ProportionalSettings proportional_;
    double loggedRadius_ = proportional_.radius;  // the radius the log last gave
    std::optional<double> refineDifference_;
    AxisLock axisLock_ = AxisLock::none;
    std::optional<NetSymmetry> symmetry_;
    int level_;
    int chosenLevel_;  // the N last asked for (setLevel, --tess): level_ when the net allows it
    DisplaySettings display_;
    OrbitCamera camera_;
    OrbitCamera framedCamera_;  // camera_ as frameCamera() left it
    bool screenshotRequested_ = false;
    std::string status_;
    // The surface for occlusion tests, rebuilt lazily when the net changed.
    mutable std::unique_ptr<SurfaceRaycaster> occluder_;
    mutable std::uint64_t occluderRevision_ = 0;
};

}  // namespace donut::editor
