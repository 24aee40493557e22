#include "editor/app/frame_loop.h"

#include <utility>

namespace donut::editor {

void FrameLoop::framebufferSized(int width, int height) {
    if (width != width_ || height != height_) invalidate();
    width_ = width;
    height_ = height;
}

void FrameLoop::invalidate() {
    pacer_.noteActivity();
    present_.invalidate();
}

bool FrameLoop::presented(bool whole) {
    present_.presented(whole);
    pacer_.drew();
    return std::exchange(slept_, false);
}

}  // namespace donut::editor
