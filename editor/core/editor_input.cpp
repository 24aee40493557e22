#include "editor/core/editor_input.h"

#include "editor/core/analysis_view.h"
#include "editor/input/editor_actions.h"

#include <glm/trigonometric.hpp>

#include <cmath>
#include <utility>

namespace donut::editor {

namespace a = actions;
using input::Phase;

namespace {

bool active(const input::ActionState& s) { return s.phase == Phase::started || s.phase == Phase::ongoing; }

}  // namespace

void EditorInput::attach(input::InputSystem& input, const Editor& editor) const {
    input.setPointerProjection([&editor](glm::vec2 screen) {
        return editor.view().pointerRay(screen);
    });
}

void EditorInput::apply(input::InputSystem& input, Editor& editor) {
    applySelection(input, editor);
    applyEditing(input, editor);
    applyCamera(input, editor);
    applyCommands(input, editor);
    input.setContextEnabled(dragContext, editor.gestures().grabbing());
    input.setContextEnabled(selectContext, !editor.gestures().grabbing());
}

void EditorInput::applyEditing(const input::InputSystem& input, Editor& editor) {
    GestureController& gestures = editor.gestures();
    const input::ActionState& pointer = input.state(a::kPointer);
    const input::ActionState& grab = input.state(a::kGrab);
    const bool fine = input.down(a::kFine);

    if (input.triggered(a::kAxisLockX)) gestures.toggleAxisLock(AxisLock::x);
    if (input.triggered(a::kAxisLockY)) gestures.toggleAxisLock(AxisLock::y);
    if (input.triggered(a::kAxisLockZ)) gestures.toggleAxisLock(AxisLock::z);
    if (input.triggered(a::kToggleSymmetry)) gestures.setSymmetric(!gestures.symmetric());

    // The grab: press picks and holds, moving drags, release finishes. A grab
    // whose device went away (canceled) ends too, keeping what moved.
    if (gestures.grabbing() && input.triggered(a::kCancel)) gestures.cancelGrab();
    if (grab.phase == Phase::started && pointer.posePresent) gestures.beginGrab(pointer.pose.screen);
    else if (grab.phase == Phase::ongoing && gestures.grabbing() && pointer.posePresent) gestures.dragTo(pointer.pose.screen, fine);
    else if (grab.phase == Phase::completed || grab.phase == Phase::canceled || grab.phase == Phase::idle) gestures.finishGrab();

    const input::ActionState& depth = input.state(a::kDepth);
    if (gestures.grabbing()) gestures.dragDepth(depth.axis, fine);

    // Held keys, a stick or a trigger: one undo step until they let go.
    const input::ActionState& move = input.state(a::kMove);
    const input::ActionState &rotate = input.state(a::kRotate), &scale = input.state(a::kScale), &push = input.state(a::kPush);
    const input::ActionState& weight = input.state(a::kWeight);
    if (!gestures.grabbing()) {
        if (active(move) || active(depth)) gestures.nudge({move.vector.x, move.vector.y, depth.axis}, fine);
        gestures.holdTransform(TransformKind::rotate, rotate.axis);
        gestures.holdTransform(TransformKind::scale, scale.axis);
        gestures.holdTransform(TransformKind::push, push.axis);
        gestures.holdWeight(weight.axis);
        if (!active(move) && !active(depth) && !active(rotate) && !active(scale) && !active(push) && !active(weight))
            gestures.endNudge();
    }
    // Steps when it fires: the wheel's, or one a key press and its repeats (Blender's Page Up / Down).
    if (const input::ActionState& radius = input.state(a::kProportionalRadius); radius.triggered)
        gestures.changeProportionalRadius(radius.axis);
    if (input.triggered(a::kCyclePivot)) gestures.cyclePivot();
    if (input.triggered(a::kToggleProportional)) gestures.toggleProportional();
    if (input.triggered(a::kCycleFalloff)) gestures.cycleFalloff();
    if (input.triggered(a::kRefineRows)) editor.refine(RefineDirection::rows);
    if (input.triggered(a::kRefineColumns)) editor.refine(RefineDirection::cols);
    const std::optional<glm::vec2> at = pointer.posePresent ? std::optional(pointer.pose.screen) : std::nullopt;
    if (input.triggered(a::kInsertKnotU)) editor.insertKnot(RefineDirection::rows, at);
    if (input.triggered(a::kInsertKnotV)) editor.insertKnot(RefineDirection::cols, at);

    // No hover while a drag or held gesture moves the net every frame: each
    // frame's pick would rebuild the occluder (a tessellation of the net).
    const bool moving = gestures.grabbing() || gestures.nudging();
    editor.selector().hoverAt(pointer.posePresent && !moving ? std::optional(pointer.pose.screen) : std::nullopt);
}

void EditorInput::applySelection(const input::InputSystem& input, Editor& editor) const {
    SelectionController& selector = editor.selector();
    const input::ActionState& pointer = input.state(a::kPointer);
    if (input.triggered(a::kPick) && pointer.posePresent) selector.pickAt(pointer.pose.screen);
    if (input.triggered(a::kSelectToggle) && pointer.posePresent) selector.toggleAt(pointer.pose.screen);
    if (input.triggered(a::kSelectNext)) selector.selectNext();
    if (input.triggered(a::kSelectPrevious)) selector.selectPrevious();
    static const std::pair<input::ActionId, SelectionCommand> commands[] = {
        {a::kSelectRow, SelectionCommand::row},       {a::kSelectColumn, SelectionCommand::column},
        {a::kSelectAll, SelectionCommand::all},       {a::kSelectNone, SelectionCommand::none},
        {a::kSelectInvert, SelectionCommand::invert}, {a::kSelectMore, SelectionCommand::more},
        {a::kSelectLess, SelectionCommand::less}};
    for (const auto& [action, command] : commands)
        if (input.triggered(action)) selector.change(command);

    // The box: from the press to the pointer, applied at the release; a
    // device that went away (canceled) selects nothing.
    const input::ActionState& box = input.state(a::kSelectBox);
    if (box.phase == Phase::started && pointer.posePresent) selector.beginBox(pointer.pose.screen);
    if (box.phase != Phase::idle && pointer.posePresent) selector.boxTo(pointer.pose.screen);
    if (box.phase == Phase::completed) selector.finishBox(input.down(a::kBoxRemove));
    if (box.phase == Phase::canceled) selector.cancelBox();
}

void EditorInput::applyCamera(const input::InputSystem& input, Editor& editor) const {
    OrbitCamera& camera = editor.view().camera();
    // Dragging or pushing right turns the donut right, as if held: the eye
    // goes the other way.
    const glm::vec2 orbit = input.state(a::kOrbit).vector;
    if (orbit != glm::vec2(0.0f)) camera.orbit(-glm::degrees(orbit.x), -glm::degrees(orbit.y));
    const glm::vec2 pan = input.state(a::kPan).vector;
    if (pan != glm::vec2(0.0f))
        camera.pan(glm::vec2(pan.x, -pan.y) * tuning_.panPixelsPerUnit, std::max(editor.view().viewport().height, 1));
    const float zoom = input.state(a::kZoom).axis;
    if (zoom != 0.0f) camera.zoom(std::pow(tuning_.zoomPerStep, zoom));
    if (input.triggered(a::kFrame)) editor.view().frame();
}

void EditorInput::applyCommands(const input::InputSystem& input, Editor& editor) const {
    if (input.triggered(a::kTessUp)) editor.levels().up();
    if (input.triggered(a::kTessDown)) editor.levels().down();
    DisplaySettings& display = editor.display();
    if (input.triggered(a::kToggleBump)) display.surface.bump = !display.surface.bump;
    if (input.triggered(a::kToggleWireframe))
        setSurfaceStyle(display.surface, nextStyle(surfaceStyle(display.surface)));
    if (input.triggered(a::kToggleControlNet)) display.controlNet = !display.controlNet;
    if (input.triggered(a::kCycleShading)) display.surface.shading = cycledShading(display.surface.shading, +1);
    if (input.triggered(a::kCycleShadingBack)) display.surface.shading = cycledShading(display.surface.shading, -1);
    if (input.triggered(a::kToggleAdaptive)) display.adaptive = !display.adaptive;
    if (input.triggered(a::kTogglePanel)) display.panel = !display.panel;
    if (input.triggered(a::kUndo)) editor.undo();
    if (input.triggered(a::kRedo)) editor.redo();
    if (input.triggered(a::kReset)) editor.resetNet();
    if (input.triggered(a::kSave)) editor.save();
    if (input.triggered(a::kScreenshot)) editor.requestScreenshot();
}

}  // namespace donut::editor
