#pragma once
// The actions the donut editor reads. The editor refers to them by these
// constants; config/bindings.json refers to them by the same names.
#include "input/action.h"

namespace donut::input::actions {

inline constexpr const char* kPointer = "pointer";                 // pose: where picking and dragging aim
inline constexpr const char* kGrab = "grab";                       // button: press picks under the pointer, drag moves in the view plane
inline constexpr const char* kPick = "pick";                       // button: select the point under the pointer
inline constexpr const char* kSelectNext = "select_next";          // button (repeat)
inline constexpr const char* kSelectPrevious = "select_previous";  // button (repeat)
inline constexpr const char* kSelectToggle = "select_toggle";      // button: the point under the pointer joins / leaves the set
inline constexpr const char* kSelectBox = "select_box";            // button, held: a box from the press to the pointer selects at release
inline constexpr const char* kBoxRemove = "box_remove";            // button, held: the box deselects instead
inline constexpr const char* kSelectRow = "select_row";            // button: the active point's row (around the tube) joins
inline constexpr const char* kSelectColumn = "select_column";      // button: the active point's column (around the ring) joins
inline constexpr const char* kSelectAll = "select_all";
inline constexpr const char* kSelectNone = "select_none";
inline constexpr const char* kSelectInvert = "select_invert";
inline constexpr const char* kSelectMore = "select_more";          // button: net neighbours join
inline constexpr const char* kSelectLess = "select_less";          // button: the border leaves
inline constexpr const char* kMove = "move";                       // vector2: camera-relative move of the selected point, units this update
inline constexpr const char* kDepth = "depth";                     // axis: move towards (-) / away from (+) the camera, units this update
inline constexpr const char* kRotate = "rotate";                   // axis: degrees this update about the pivot (+: counter-clockwise)
inline constexpr const char* kScale = "scale";                     // axis: log of the factor this update, about the pivot
inline constexpr const char* kPush = "push";                       // axis: units this update along the surface normal (+: out)
inline constexpr const char* kCyclePivot = "cycle_pivot";          // button: median -> active point -> world origin
inline constexpr const char* kToggleProportional = "toggle_proportional";
inline constexpr const char* kCycleFalloff = "cycle_falloff";      // button: smooth -> sphere -> root -> sharp -> linear -> constant
inline constexpr const char* kProportionalRadius = "proportional_radius";  // axis, read when it fires: steps (+: larger, x1.1 each)
inline constexpr const char* kRefineRows = "refine_rows";          // button: double the rows, surface unchanged
inline constexpr const char* kRefineColumns = "refine_columns";    // button: double the columns
inline constexpr const char* kAxisLockX = "axis_lock_x";           // button: constrain moves to world X (again: free)
inline constexpr const char* kAxisLockY = "axis_lock_y";
inline constexpr const char* kAxisLockZ = "axis_lock_z";
inline constexpr const char* kFine = "fine";                       // button: while down, moves are slower
inline constexpr const char* kOrbit = "orbit";                     // vector2: radians this update (x: yaw, y: pitch)
inline constexpr const char* kPan = "pan";                         // vector2: view-plane units this update
inline constexpr const char* kZoom = "zoom";                       // axis: zoom steps this update (+: closer)
inline constexpr const char* kFrame = "frame";                     // button: reset the camera to frame the donut
inline constexpr const char* kTessUp = "tessellation_up";          // button
inline constexpr const char* kTessDown = "tessellation_down";      // button
inline constexpr const char* kToggleBump = "toggle_bump";
inline constexpr const char* kToggleWireframe = "toggle_wireframe";
inline constexpr const char* kToggleControlNet = "toggle_control_net";
inline constexpr const char* kToggleSymmetry = "toggle_symmetry";
inline constexpr const char* kToggleAdaptive = "toggle_adaptive";  // button: adaptive tessellation on / off
inline constexpr const char* kTogglePanel = "toggle_panel";  // button: the docked panel shown / hidden (the view takes the window)
inline constexpr const char* kUndo = "undo";
inline constexpr const char* kRedo = "redo";
inline constexpr const char* kReset = "reset";                     // button: back to the default net
inline constexpr const char* kSave = "save";
inline constexpr const char* kScreenshot = "screenshot";
inline constexpr const char* kCancel = "cancel";                   // button: abort the current grab

}  // namespace donut::input::actions

namespace donut::input {

const ActionCatalog& editorActions();

}  // namespace donut::input
