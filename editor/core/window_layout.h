#pragma once
// Where the panel and the view go in the editor's window: the panel docks at
// the left, the full height, and the view (drawn, picked in, framed for) is
// what is left, so the panel never covers the donut. Framebuffer pixels,
// y down from the top row (as OrbitCamera's pixels). No GL, no ImGui: the
// session applies it (glViewport, the pointer's area, the panel's window)
// and tests compute where things land with it.
namespace donut::editor {

struct PixelBox {
    int x = 0, y = 0;  // top left
    int width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    bool operator==(const PixelBox&) const = default;
};

struct WindowLayout {
    PixelBox panel;  // empty when the panel is hidden
    PixelBox view;
};

struct PanelDock {
    // The panel's width in UI units (ImGui's, before the content scale):
    // its widest rows (the sliders, the controls list) fit in it.
    static constexpr float preferredUnits = 340.0f;
    // The view keeps at least this share of a narrow window's width.
    static constexpr float maxWidthFraction = 0.4f;
};

// `pixelsPerUnit`: framebuffer pixels per UI unit (a HiDPI window's scale).
WindowLayout layoutWindow(int width, int height, float pixelsPerUnit, bool panelShown);

}  // namespace donut::editor
