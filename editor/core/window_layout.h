#pragma once
// Where the panel and the view go in the editor's window: the panel docks at
// the left, the full height, and the view (drawn, picked in, framed for) is
// what is left, so the panel never covers the donut. Framebuffer pixels,
// y down from the top row (as OrbitCamera's pixels). No GL, no ImGui: the
// session applies it (glViewport, the pointer's area, the panel's window)
// and tests compute where things land with it.
#include "render/pixel_box.h"

namespace donut::editor {

using donut::PixelBox;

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

struct HudDock {
    static constexpr float preferredUnits = 380.0f;  // its widest rows fit
    static constexpr float marginUnits = 10.0f;      // from the view's edges
    // Narrower than this, its lines would wrap a word or two each: not shown.
    static constexpr float minimumUnits = 160.0f;
};

// Where the HUD goes, in UI units: its top right corner `right`, `top` in the
// view's top right corner, within `maxWidth` x `maxHeight`, so that it stays
// inside the view and a small window's HUD wraps its lines instead of
// covering the panel. maxWidth 0: the view is too small to show it.
struct HudBox {
    float right = 0.0f, top = 0.0f;
    float maxWidth = 0.0f, maxHeight = 0.0f;
    bool shown() const { return maxWidth > 0.0f; }
};

HudBox placeHud(const PixelBox& view, float pixelsPerUnit);

}  // namespace donut::editor
