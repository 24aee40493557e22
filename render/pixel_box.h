#pragma once
// A box of the window in framebuffer pixels, y down from the top row (as
// OrbitCamera's pixels): what the editor's layout (editor/core/window_layout.h)
// places and the render layer's frame policies (layer_plan.h) redraw.
namespace donut {

struct PixelBox {
    int x = 0, y = 0;  // top left
    int width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    bool operator==(const PixelBox&) const = default;
};

}  // namespace donut
