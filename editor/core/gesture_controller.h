#pragma once
// The transforms of the selection: the grab (press, drag in the plane through
// the point parallel to the screen, depth, release), held nudges, rotations,
// scales and pushes, typed values and typed coordinates, each one undo step
// of the document; with their settings: the pivot, proportional (soft)
// editing, the axis lock and symmetric editing. A Gesture (gesture.h) does
// the arithmetic; this says when one begins and ends and what it did.
#include "editor/core/editor_document.h"
#include "editor/core/editor_view.h"
#include "editor/core/gesture.h"
#include "editor/core/proportional.h"
#include "editor/core/selection_controller.h"
#include "editor/core/status_line.h"
#include "editor/core/symmetry.h"
#include "editor/core/transform.h"
#include "editor/core/view_geometry.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace donut::editor {

class GestureController {
public:
    // `fineFactor`: moves while "fine" is held; `finishEdits`: the Editor's
    // (ends this one's gesture and the selection's box), before a new edit.
    GestureController(EditorDocument& document, SelectionController& selection, const EditorView& view,
                      StatusLine& status, float fineFactor, std::function<void()> finishEdits);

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
    bool nudging() const { return (gesture_.has_value() && !grab_) || weight_.has_value(); }
    // Ends a grab or held edit in progress, keeping what moved.
    void finish();

    // --- weights: the selected points' weights (and their symmetric images')
    // times e^amount, multiplicative like Rhino's weight editing; a result
    // the net rule refuses (a weight not above 0, a spread past
    // ControlNet::maxWeightSpread) stops the edit with a message, the net as
    // it was before that step. Held: calls until endNudge() are one undo step.
    void holdWeight(float logAmount);
    // Typed: the selection's weights times `factor` (> 0), one undo step.
    bool scaleWeights(double factor);
    // Typed: point's weight set to `weight` (> 0, finite), one undo step.
    bool setPointWeight(int point, double weight);
    bool weighting() const { return weight_.has_value(); }

    // Typed values (the panel): each one undo step.
    bool transformSelection(TransformKind kind, const glm::vec3& vector, double amount);
    // Typed coordinates: one undo step; symmetric when that is on.
    bool setPointPosition(int point, const glm::vec3& position);

    Pivot pivot() const { return pivot_; }
    void cyclePivot();
    const ProportionalSettings& proportional() const { return proportional_; }
    void setProportional(const ProportionalSettings& settings);
    void toggleProportional() { setProportional(proportional_.toggled()); }
    void changeProportionalRadius(float steps) { if (steps != 0.0f) setProportional(proportional_.widened(steps)); }
    void cycleFalloff() { setProportional(proportional_.withNextFalloff()); }
    // The points a transform would move now, with their weights.
    std::vector<WeightedPoint> softWeights() const;

    AxisLock axisLock() const { return axisLock_; }
    void toggleAxisLock(AxisLock axis);  // the same axis again frees it

    bool symmetric() const { return symmetry_.has_value(); }
    const NetSymmetry* symmetry() const { return symmetry_ ? &*symmetry_ : nullptr; }
    // Turning it on is refused (false, with a message) for a net that has
    // none of the donut's symmetries.
    bool setSymmetric(bool on);
    // The net was replaced: its symmetries are found again (off, with a message, when it has none).
    void netReplaced();

private:
    void sayMoved(const Gesture& gesture);  // "moved point P to (x, y, z)": the end of a gesture
    // Finds the net's symmetries; off with the message `refusal` + why when it has none.
    bool findSymmetry(const char* refusal);
    // A gesture of `kind` over the selection (ending one of another kind);
    // false with nothing selected.
    bool beginGesture(TransformKind kind, const char* verb);
    // The net for `transform`; false (a message, the net as it was) when refused.
    bool advanceGesture(const Transform& transform);
    void finishGesture();
    // The weight edit: one over `points` from the net now, its step, its end.
    struct WeightEdit {
        ControlNet before;
        std::vector<int> points;
        double amount = 0.0;  // the log of the factor applied so far
        std::string label, refusal;
    };
    bool beginWeight(std::vector<int> points, const std::string& label);
    bool advanceWeight(double amount);
    void finishWeight();
    // One step of a held gesture (a move's delta, or the others' amount).
    void holdStep(TransformKind kind, const glm::dvec3& delta, double amount);
    // A whole gesture in one step (typed values): one undo step.
    bool runGesture(Gesture gesture, const Transform& transform);
    std::string pointsLabel() const;  // "point 3" or "5 points"
    const ControlNet& net() const { return document_.net(); }
    const Selection& selected() const { return selection_.current(); }

    EditorDocument& document_;
    SelectionController& selection_;
    const EditorView& view_;
    StatusLine& status_;
    float fineFactor_;
    std::function<void()> finishEdits_;
    std::string moveRefusal_;  // of the move in progress, for sayMoved
    bool saidNothingSelected_ = false;  // since the transform keys were last let go
    std::optional<PointerDrag> grab_;  // the mouse's part of a grab; the points' part is gesture_
    std::optional<Gesture> gesture_;
    Pivot pivot_ = Pivot::median;
    ProportionalSettings proportional_;
    double loggedRadius_ = proportional_.radius;  // the radius the log last gave
    AxisLock axisLock_ = AxisLock::none;
    std::optional<NetSymmetry> symmetry_;
    std::optional<WeightEdit> weight_;
};

}  // namespace donut::editor
