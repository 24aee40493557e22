#include "render/hud_pace.h"

#include <algorithm>

namespace donut {

bool inputMovesPicture(bool replaying, bool timedInputHeld, const input::MouseState& mouse) {
    return replaying || timedInputHeld || std::any_of(mouse.buttons.begin(), mouse.buttons.end(), [](bool down) { return down; });
}

HudPace::Refresh HudPace::next(double now, bool pictureMoving, bool lastBeforeIdle) {
    const bool due = !frameTimeTaken_ || now - *frameTimeTaken_ >= intervalSeconds || lastBeforeIdle;
    if (due) frameTimeTaken_ = now;
    return {due, due || !pictureMoving};
}

}  // namespace donut
