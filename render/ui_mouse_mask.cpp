#include "render/ui_mouse_mask.h"

namespace donut {

void UiMouseMask::apply(input::MouseState& mouse, bool uiWantsMouse) {
    const glm::vec2 p = mouse.position;
    const bool outside = !mouse.present || p.x < 0.0f || p.y < 0.0f || p.x >= mouse.windowSize.x || p.y >= mouse.windowSize.y;
    const bool panel = uiWantsMouse || outside;
    for (std::size_t b = 0; b < mouse.buttons.size(); ++b) {
        const bool down = mouse.buttons[b];
        if (down && !held_[b]) panel_[b] = panel;  // a new press: whose it is
        if (!down) panel_[b] = false;
        held_[b] = down;
        if (panel_[b]) mouse.buttons[b] = false;
    }
    if (panel) mouse.scroll = glm::vec2(0.0f);
}

}  // namespace donut
