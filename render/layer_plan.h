#pragma once
// Which windows of a cached UI layer (the editor's UiLayer, editor/app/ui_layer.h) to render again
// when some changed: only those, after clearing the area each covered before
// and covers now, as long as no window that stayed the same overlaps that
// area (it would have to be drawn again, in order); otherwise all of them.
// On a software rasteriser the panel's thousands of glyph triangles cost
// about 3 ms, and the HUD beside it changes on most frames of an edit (the
// point's coordinates, the evaluation time). No GL, no ImGui: boxes are in
// framebuffer pixels, y down (render/pixel_box.h).
#include "render/pixel_box.h"

#include <cstdint>
#include <vector>

namespace donut {

struct LayerWindow {
    std::uint64_t content = 0;  // a hash of what it draws
    PixelBox box;               // where it draws
    bool operator==(const LayerWindow&) const = default;
};

struct LayerPlan {
    bool everything = false;      // clear the layer and render every window
    std::vector<int> windows;     // else: render these (in the layer's order)...
    std::vector<PixelBox> clear;  // ...after clearing these
    bool nothing() const { return !everything && windows.empty(); }
};

// `cached`: the windows as the layer holds them (empty: it holds nothing).
LayerPlan planLayerRedraw(const std::vector<LayerWindow>& cached, const std::vector<LayerWindow>& now);
// Whether the plan changes any pixel outside `inside` (a plan of everything
// may change any pixel): the session then presents the whole window, not
// only its view (render/window_present.h).
bool changesOutside(const LayerPlan& plan, const PixelBox& inside);

bool overlaps(const PixelBox& a, const PixelBox& b);
PixelBox boundingBox(const PixelBox& a, const PixelBox& b);  // of the non-empty ones
PixelBox intersection(const PixelBox& a, const PixelBox& b);  // empty when they do not overlap
// The parts of `box` outside `hole`: at most four boxes, none empty.
std::vector<PixelBox> subtract(const PixelBox& box, const PixelBox& hole);
// Boxes that cover each pixel of the union of `boxes` outside `hole` once:
// the layer holds the windows already composed, so a pixel where two of
// them overlap (a tooltip over the HUD) is blended into the frame once.
std::vector<PixelBox> coverOnce(const std::vector<PixelBox>& boxes, const PixelBox& hole);

}  // namespace donut
