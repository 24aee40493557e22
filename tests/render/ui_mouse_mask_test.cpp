// Which mouse input the docked panel takes from the editor (render/ui_mouse_mask.h).
#include "render/ui_mouse_mask.h"

#include <catch2/catch.hpp>

using donut::UiMouseMask;
using donut::input::MouseState;

namespace {

// The view is 940 x 720; x < 0 is over the panel docked at its left.
MouseState at(float x, float y, bool left, glm::vec2 scroll = glm::vec2(0.0f)) {
    MouseState m;
    m.position = {x, y};
    m.windowSize = {940.0f, 720.0f};
    m.buttons[0] = left;
    m.scroll = scroll;
    return m;
}

bool leftSeen(UiMouseMask& mask, MouseState m, bool uiWants = false) {
    mask.apply(m, uiWants);
    return m.buttons[0];
}

}  // namespace

TEST_CASE("ui mouse mask: a press over the panel is the panel's, even before ImGui knows the pointer is there") {
    UiMouseMask mask;
    CHECK_FALSE(leftSeen(mask, at(400, 300, false)));
    // The move and the click arrive together: ImGui's last frame still had the pointer over the view.
    CHECK_FALSE(leftSeen(mask, at(-220, 519, true), false));
    // Held, it stays the panel's when the pointer comes into the view (a slider dragged past its end).
    CHECK_FALSE(leftSeen(mask, at(300, 519, true)));
    CHECK_FALSE(leftSeen(mask, at(300, 519, false)));
    // The next press in the view is the editor's.
    CHECK(leftSeen(mask, at(300, 519, true)));
}

TEST_CASE("ui mouse mask: a press in the view stays the editor's wherever the pointer goes while held") {
    UiMouseMask mask;
    CHECK(leftSeen(mask, at(500, 300, true)));
    CHECK(leftSeen(mask, at(-100, 300, true)));         // an orbit dragged across the panel
    CHECK(leftSeen(mask, at(-100, 300, true), true));   // ImGui hovering does not take it either
    CHECK_FALSE(leftSeen(mask, at(-100, 300, false)));  // released
}

TEST_CASE("ui mouse mask: a press while ImGui wants the mouse is the panel's, the wheel goes to the panel there") {
    UiMouseMask mask;
    CHECK_FALSE(leftSeen(mask, at(900, 40, true), true));  // on the HUD or a popup over the view
    CHECK_FALSE(leftSeen(mask, at(500, 300, true)));       // still held: the panel's
    MouseState wheelInView = at(500, 300, false, {0.0f, 1.0f});
    mask.apply(wheelInView, false);
    CHECK(wheelInView.scroll.y == 1.0f);
    MouseState wheelOverPanel = at(-50, 300, false, {0.0f, 1.0f});
    mask.apply(wheelOverPanel, false);
    CHECK(wheelOverPanel.scroll.y == 0.0f);
    MouseState wheelOverPopup = at(500, 300, false, {0.0f, 1.0f});
    mask.apply(wheelOverPopup, true);
    CHECK(wheelOverPopup.scroll.y == 0.0f);
}
