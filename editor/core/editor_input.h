#pragma once
// Drives the Editor from its actions (editor/input/editor_actions.h),
// once per update: the only place that knows which action does what. It also
// switches the "drag" context on while a mouse grab is held (the wheel then
// moves the point in depth and Escape / the right button cancel), and the
// "select" context off then (Shift and Ctrl pressed during a drag are not
// shift-click or a box).
#include "editor/core/editor.h"

#include "input/input_system.h"

namespace donut::editor {

struct EditorInputTuning {
    float zoomPerStep = 0.9f;           // camera distance factor per zoom step
    float panPixelsPerUnit = 100.0f;    // "pan" units are 100 pixels of drag
};

class EditorInput {
public:
    static constexpr const char* dragContext = "drag";
    static constexpr const char* selectContext = "select";  // off while a grab is held

    explicit EditorInput(EditorInputTuning tuning = {}) : tuning_(tuning) {}

    // Installs the pointer projection (screen -> ray from the editor's camera).
    void attach(input::InputSystem& input, const Editor& editor) const;
    // Applies this update's actions.
    void apply(input::InputSystem& input, Editor& editor);

private:
    void applySelection(const input::InputSystem& input, Editor& editor) const;
    void applyEditing(const input::InputSystem& input, Editor& editor);
    void applyCamera(const input::InputSystem& input, Editor& editor) const;
    void applyCommands(const input::InputSystem& input, Editor& editor) const;

    EditorInputTuning tuning_;
};

}  // namespace donut::editor
