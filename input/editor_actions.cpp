#include "input/editor_actions.h"

namespace donut::input {

const ActionCatalog& editorActions() {
    using namespace actions;
    using T = ActionType;
    static const ActionCatalog catalog{
        {kPointer, T::pose, "pointer (aim for picking and dragging)"},
        {kGrab, T::button, "pick and drag the point under the pointer"},
        {kPick, T::button, "select the point under the pointer"},
        {kSelectNext, T::button, "select the next control point"},
        {kSelectPrevious, T::button, "select the previous control point"},
        {kSelectToggle, T::button, "add / remove the point under the pointer"},
        {kSelectBox, T::button, "box select (hold, drag, release)"},
        {kBoxRemove, T::button, "box deselects while held"},
        {kSelectRow, T::button, "select the active point's row"},
        {kSelectColumn, T::button, "select the active point's column"},
        {kSelectAll, T::button, "select all points"},
        {kSelectNone, T::button, "select no points"},
        {kSelectInvert, T::button, "invert the selection"},
        {kSelectMore, T::button, "grow the selection by net neighbours"},
        {kSelectLess, T::button, "shrink the selection by net neighbours"},
        {kMove, T::vector2, "move the selected points (camera-relative)"},
        {kDepth, T::axis, "move the selected points in depth"},
        {kRotate, T::axis, "rotate the selection about the pivot"},
        {kScale, T::axis, "scale the selection about the pivot"},
        {kPush, T::axis, "push the selection along the surface normal"},
        {kCyclePivot, T::button, "pivot: median / active point / world origin"},
        {kToggleProportional, T::button, "toggle proportional (soft) editing"},
        {kProportionalRadius, T::axis, "proportional editing radius"},
        {kCycleFalloff, T::button, "proportional falloff: next curve"},
        {kRefineRows, T::button, "refine: double the rows (surface unchanged)"},
        {kRefineColumns, T::button, "refine: double the columns (surface unchanged)"},
        {kAxisLockX, T::button, "lock moves to the X axis"},
        {kAxisLockY, T::button, "lock moves to the Y axis"},
        {kAxisLockZ, T::button, "lock moves to the Z axis"},
        {kFine, T::button, "fine (slow) moves while held"},
        {kOrbit, T::vector2, "orbit the camera"},
        {kPan, T::vector2, "pan the camera"},
        {kZoom, T::axis, "zoom the camera"},
        {kFrame, T::button, "reset the camera to frame the donut"},
        {kTessUp, T::button, "tessellation level up"},
        {kTessDown, T::button, "tessellation level down"},
        {kToggleBump, T::button, "toggle bump mapping"},
        {kToggleWireframe, T::button, "toggle wireframe"},
        {kToggleControlNet, T::button, "toggle the control net"},
        {kToggleAdaptive, T::button, "toggle adaptive tessellation"},
        {kTogglePanel, T::button, "show / hide the panel (the view takes the window)"},
        {kToggleSymmetry, T::button, "toggle symmetric editing"},
        {kUndo, T::button, "undo"},
        {kRedo, T::button, "redo"},
        {kReset, T::button, "reset to the default net"},
        {kSave, T::button, "save the net"},
        {kScreenshot, T::button, "save a screenshot"},
        {kCancel, T::button, "cancel the current grab"},
    };
    return catalog;
}

}  // namespace donut::input
