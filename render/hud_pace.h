#pragma once
// When the HUD takes its numbers (the editor's window front end, editor/app/window_front_end.cpp). The HUD's
// window is rendered again whenever a number on it changes (UiLayer: about
// 1 ms a frame on llvmpipe), and while input moves the picture frame after
// frame most of them change on every frame. So then the numbers that follow
// the picture (evaluation time, vertices, triangles, levels) change at the
// frame time's pace, 4 times a second; a single change shows at once; the
// last frame before the window sleeps takes everything, so no number is
// left unshown. No GL, no clock of its own: the session passes the time in.
#include "input/snapshot.h"

#include <optional>

namespace donut {

// The picture moves with the input frame after frame: a replay, a held key
// or stick (InputSystem::continuous: time moves it), or a mouse button held
// (an orbit, a pan, a point dragged: each motion event moves it).
bool inputMovesPicture(bool replaying, bool timedInputHeld, const input::MouseState& mouse);

class HudPace {
public:
    static constexpr double intervalSeconds = 0.25;

    struct Refresh {
        bool frameTime = false;       // the frame time and frames per second
        bool pictureNumbers = false;  // what follows the picture
    };
    // For the frame drawn at `now` (seconds).
    Refresh next(double now, bool pictureMoving, bool lastBeforeIdle);

private:
    std::optional<double> frameTimeTaken_;
};

}  // namespace donut
