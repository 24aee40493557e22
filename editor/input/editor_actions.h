#pragma once
// The editor's vocabulary: the actions it reads, one row each, in one table.
// config/bindings.json names them (a row's name); the editor reads them by id
// (a row's place, input::ActionId), in O(1): the InputSystem it drives is
// built from editorActions(), these rows in this order, so
// input.state(actions::kGrab) is an index, never a search. A name is looked
// up only here, at compile time: a constant naming no row does not compile.
#include "input/action.h"

#include <array>
#include <cstddef>
#include <string_view>

namespace donut::editor {

struct EditorActionRow {
    std::string_view name;         // what the bindings file says
    input::ActionType type;
    std::string_view description;  // the legend's text
};

inline constexpr std::array kEditorActionRows = [] {
    using enum input::ActionType;
    return std::array{
        EditorActionRow{"pointer", pose, "pointer (aim for picking and dragging)"},
        EditorActionRow{"grab", button, "pick and drag the point under the pointer"},
        EditorActionRow{"pick", button, "select the point under the pointer"},
        EditorActionRow{"select_next", button, "select the next control point"},
        EditorActionRow{"select_previous", button, "select the previous control point"},
        EditorActionRow{"select_toggle", button, "add / remove the point under the pointer"},
        EditorActionRow{"select_box", button, "box select (hold, drag, release)"},
        EditorActionRow{"box_remove", button, "box deselects while held"},
        EditorActionRow{"select_row", button, "select the active point's row"},
        EditorActionRow{"select_column", button, "select the active point's column"},
        EditorActionRow{"select_all", button, "select all points"},
        EditorActionRow{"select_none", button, "select no points"},
        EditorActionRow{"select_invert", button, "invert the selection"},
        EditorActionRow{"select_more", button, "grow the selection by net neighbours"},
        EditorActionRow{"select_less", button, "shrink the selection by net neighbours"},
        EditorActionRow{"move", vector2, "move the selected points (camera-relative)"},
        EditorActionRow{"depth", axis, "move the selected points in depth"},
        EditorActionRow{"rotate", axis, "rotate the selection about the pivot"},
        EditorActionRow{"scale", axis, "scale the selection about the pivot"},
        EditorActionRow{"push", axis, "push the selection along the surface normal"},
        EditorActionRow{"weight", axis, "scale the selected points' weights"},
        EditorActionRow{"cycle_pivot", button, "pivot: median / active point / world origin"},
        EditorActionRow{"toggle_proportional", button, "toggle proportional (soft) editing"},
        EditorActionRow{"proportional_radius", axis, "proportional editing radius"},
        EditorActionRow{"cycle_falloff", button, "proportional falloff: next curve"},
        EditorActionRow{"refine_rows", button, "refine: double the rows (surface unchanged)"},
        EditorActionRow{"refine_columns", button, "refine: double the columns (surface unchanged)"},
        EditorActionRow{"insert_knot_u", button, "insert a knot in u at the pointer or the active point (a row)"},
        EditorActionRow{"insert_knot_v", button, "insert a knot in v at the pointer or the active point (a column)"},
        EditorActionRow{"axis_lock_x", button, "lock moves to the X axis"},
        EditorActionRow{"axis_lock_y", button, "lock moves to the Y axis"},
        EditorActionRow{"axis_lock_z", button, "lock moves to the Z axis"},
        EditorActionRow{"fine", button, "fine (slow) moves while held"},
        EditorActionRow{"orbit", vector2, "orbit the camera"},
        EditorActionRow{"pan", vector2, "pan the camera"},
        EditorActionRow{"zoom", axis, "zoom the camera"},
        EditorActionRow{"frame", button, "reset the camera to frame the donut"},
        EditorActionRow{"tessellation_up", button, "tessellation level up"},
        EditorActionRow{"tessellation_down", button, "tessellation level down"},
        EditorActionRow{"toggle_bump", button, "toggle bump mapping"},
        EditorActionRow{"toggle_wireframe", button, "toggle wireframe"},
        EditorActionRow{"toggle_control_net", button, "toggle the control net"},
        EditorActionRow{"cycle_shading", button, "shading: the next mode (Phong, ..., the analysis views)"},
        EditorActionRow{"cycle_shading_back", button, "shading: the previous mode"},
        EditorActionRow{"toggle_adaptive", button, "toggle adaptive tessellation"},
        EditorActionRow{"toggle_panel", button, "show / hide the panel (the view takes the window)"},
        EditorActionRow{"toggle_symmetry", button, "toggle symmetric editing"},
        EditorActionRow{"undo", button, "undo"},
        EditorActionRow{"redo", button, "redo"},
        EditorActionRow{"reset", button, "reset to the default net"},
        EditorActionRow{"save", button, "save the net"},
        EditorActionRow{"screenshot", button, "save a screenshot"},
        EditorActionRow{"cancel", button, "cancel the current grab"},
    };
}();

// The id of the row named `name`; consteval, so an unknown name is a compile error.
consteval input::ActionId editorAction(std::string_view name) {
    for (std::size_t i = 0; i < kEditorActionRows.size(); ++i)
        if (kEditorActionRows[i].name == name) return input::ActionId{int(i)};
    throw "not an editor action";  // not a constant expression: the constant below does not compile
}

consteval bool editorActionNamesUnique() {
    for (std::size_t i = 0; i < kEditorActionRows.size(); ++i)
        if (editorAction(kEditorActionRows[i].name).index != int(i)) return false;
    return true;
}
static_assert(editorActionNamesUnique(), "two rows of kEditorActionRows share a name");

namespace actions {

inline constexpr auto kPointer = editorAction("pointer");           // pose: where picking and dragging aim
inline constexpr auto kGrab = editorAction("grab");                 // button: press picks under the pointer, drag moves in the view plane
inline constexpr auto kPick = editorAction("pick");                 // button: select the point under the pointer
inline constexpr auto kSelectNext = editorAction("select_next");    // button (repeat)
inline constexpr auto kSelectPrevious = editorAction("select_previous");  // button (repeat)
inline constexpr auto kSelectToggle = editorAction("select_toggle");  // button: the point under the pointer joins / leaves the set
inline constexpr auto kSelectBox = editorAction("select_box");      // button, held: a box from the press to the pointer selects at release
inline constexpr auto kBoxRemove = editorAction("box_remove");      // button, held: the box deselects instead
inline constexpr auto kSelectRow = editorAction("select_row");      // button: the active point's row (around the tube) joins
inline constexpr auto kSelectColumn = editorAction("select_column");  // button: the active point's column (around the ring) joins
inline constexpr auto kSelectAll = editorAction("select_all");
inline constexpr auto kSelectNone = editorAction("select_none");
inline constexpr auto kSelectInvert = editorAction("select_invert");
inline constexpr auto kSelectMore = editorAction("select_more");    // button: net neighbours join
inline constexpr auto kSelectLess = editorAction("select_less");    // button: the border leaves
inline constexpr auto kMove = editorAction("move");                 // vector2: camera-relative move of the selected point, units this update
inline constexpr auto kDepth = editorAction("depth");               // axis: move towards (-) / away from (+) the camera, units this update
inline constexpr auto kRotate = editorAction("rotate");             // axis: degrees this update about the pivot (+: counter-clockwise)
inline constexpr auto kScale = editorAction("scale");               // axis: log of the factor this update, about the pivot
inline constexpr auto kPush = editorAction("push");                 // axis: units this update along the surface normal (+: out)
inline constexpr auto kWeight = editorAction("weight");             // axis: log of the weights' factor this update
inline constexpr auto kCyclePivot = editorAction("cycle_pivot");    // button: median -> active point -> world origin
inline constexpr auto kToggleProportional = editorAction("toggle_proportional");
inline constexpr auto kProportionalRadius = editorAction("proportional_radius");  // axis, read when it fires: steps (+: larger, x1.1 each)
inline constexpr auto kCycleFalloff = editorAction("cycle_falloff");  // button: smooth -> sphere -> root -> sharp -> linear -> constant
inline constexpr auto kRefineRows = editorAction("refine_rows");    // button: double the rows, surface unchanged
inline constexpr auto kRefineColumns = editorAction("refine_columns");  // button: double the columns
inline constexpr auto kInsertKnotU = editorAction("insert_knot_u");  // button: one knot in u under the pointer (else mid-span of the active point)
inline constexpr auto kInsertKnotV = editorAction("insert_knot_v");  // button: one knot in v
inline constexpr auto kAxisLockX = editorAction("axis_lock_x");     // button: constrain moves to world X (again: free)
inline constexpr auto kAxisLockY = editorAction("axis_lock_y");
inline constexpr auto kAxisLockZ = editorAction("axis_lock_z");
inline constexpr auto kFine = editorAction("fine");                 // button: while down, moves are slower
inline constexpr auto kOrbit = editorAction("orbit");               // vector2: radians this update (x: yaw, y: pitch)
inline constexpr auto kPan = editorAction("pan");                   // vector2: view-plane units this update
inline constexpr auto kZoom = editorAction("zoom");                 // axis: zoom steps this update (+: closer)
inline constexpr auto kFrame = editorAction("frame");               // button: reset the camera to frame the donut
inline constexpr auto kTessUp = editorAction("tessellation_up");    // button
inline constexpr auto kTessDown = editorAction("tessellation_down");  // button
inline constexpr auto kToggleBump = editorAction("toggle_bump");
inline constexpr auto kToggleWireframe = editorAction("toggle_wireframe");
inline constexpr auto kToggleControlNet = editorAction("toggle_control_net");
inline constexpr auto kCycleShading = editorAction("cycle_shading");          // button: the next shading mode a person chooses
inline constexpr auto kCycleShadingBack = editorAction("cycle_shading_back");  // button: the previous one
inline constexpr auto kToggleAdaptive = editorAction("toggle_adaptive");  // button: adaptive tessellation on / off
inline constexpr auto kTogglePanel = editorAction("toggle_panel");  // button: the docked panel shown / hidden (the view takes the window)
inline constexpr auto kToggleSymmetry = editorAction("toggle_symmetry");
inline constexpr auto kUndo = editorAction("undo");
inline constexpr auto kRedo = editorAction("redo");
inline constexpr auto kReset = editorAction("reset");               // button: back to the default net
inline constexpr auto kSave = editorAction("save");
inline constexpr auto kScreenshot = editorAction("screenshot");
inline constexpr auto kCancel = editorAction("cancel");             // button: abort the current grab

}  // namespace actions

// The rows as the input layer's catalog (ids are their places); built once.
const input::ActionCatalog& editorActions();
// The name of an editor action ("save"): what the legend and the events say.
std::string_view actionName(input::ActionId id);

}  // namespace donut::editor
