#include "render/hud_pace.h"

#include <catch2/catch.hpp>

using donut::HudPace;
using donut::inputMovesPicture;
using donut::input::MouseState;

TEST_CASE("HUD pace: a held mouse button, a held timed input or a replay moves the picture, a free pointer does not",
          "[hud]") {
    MouseState mouse;
    mouse.position = {300.0f, 200.0f};
    mouse.delta = {3.0f, 0.0f};  // hovering: each motion may change a highlight, not the view
    CHECK_FALSE(inputMovesPicture(false, false, mouse));
    CHECK(inputMovesPicture(true, false, mouse));
    CHECK(inputMovesPicture(false, true, mouse));
    for (std::size_t button = 0; button < mouse.buttons.size(); ++button) {
        MouseState held = mouse;
        held.buttons[button] = true;  // an orbit (right), a pan (middle), a point dragged (left)
        CHECK(inputMovesPicture(false, false, held));
    }
}

TEST_CASE("HUD pace: while the picture moves its numbers follow 4 times a second, a single change at once, "
          "and the last frame before idle takes everything",
          "[hud]") {
    HudPace pace;
    // The first frame takes everything.
    HudPace::Refresh r = pace.next(10.0, true, false);
    CHECK(r.frameTime);
    CHECK(r.pictureNumbers);
    // An orbit at 60 frames a second: nothing new until a quarter second has passed.
    for (double t = 10.0 + 1.0 / 60.0; t < 10.0 + HudPace::intervalSeconds - 1e-9; t += 1.0 / 60.0) {
        r = pace.next(t, true, false);
        INFO("t = " << t);
        CHECK_FALSE(r.frameTime);
        CHECK_FALSE(r.pictureNumbers);
    }
    r = pace.next(10.0 + HudPace::intervalSeconds, true, false);
    CHECK(r.frameTime);
    CHECK(r.pictureNumbers);
    // A single change (a key tap, a wheel step) shows its numbers at once; the frame time keeps its pace.
    r = pace.next(10.3, false, false);
    CHECK_FALSE(r.frameTime);
    CHECK(r.pictureNumbers);
    // The last frame before the window sleeps: everything, even inside the quarter second.
    r = pace.next(10.31, true, true);
    CHECK(r.frameTime);
    CHECK(r.pictureNumbers);
    // The pace counts from there.
    CHECK_FALSE(pace.next(10.5, true, false).pictureNumbers);
    CHECK(pace.next(10.56, true, false).pictureNumbers);
}
