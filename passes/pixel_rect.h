#pragma once
// A rectangle of a GL framebuffer or window, in GL's pixels (y up).
namespace donut {

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // GL window pixels (y up), half-open
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};

}  // namespace donut
