#include "editor/app/frame_pacer.h"

#include <algorithm>

namespace donut::editor {

std::optional<double> FramePacer::waitSeconds(bool busy, bool gamepadsConnected, std::optional<double> deadline,
                                              double now) const {
    if (busy || shouldDraw()) return std::nullopt;
    double wait = gamepadsConnected ? gamepadPollSeconds : idleWaitSeconds;
    if (deadline) wait = std::clamp(*deadline - now, 0.0, wait);
    return wait;
}

}  // namespace donut::editor
