#pragma once
// Which mouse input the panel takes from the editor. A press is the panel's
// (the net never sees it) when ImGui wants the mouse or when the pointer is
// outside the view (over the docked panel: ImGui's hover state is the last
// frame's, and a fast click can arrive with the move that brought the
// pointer there), and it stays the panel's until released; a press in the
// view stays the editor's wherever the pointer goes while it is held (an
// orbit or a box drag may cross the panel). The wheel goes to the panel
// while ImGui wants the mouse or the pointer is outside the view. No GL, no
// ImGui: the session passes ImGui's WantCaptureMouse.
#include "input/snapshot.h"

#include <array>

namespace donut {

class UiMouseMask {
public:
    // Edits `mouse` (its position and windowSize are the view's, as
    // MouseState says) to what the editor may see.
    void apply(input::MouseState& mouse, bool uiWantsMouse);

private:
    std::array<bool, input::kMouseButtonCount> held_{};   // as the devices last had it
    std::array<bool, input::kMouseButtonCount> panel_{};  // held, and the panel's
};

}  // namespace donut
