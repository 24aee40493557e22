#pragma once
// The core's key names to GLFW key codes (the only place that knows both).
#include "input/controls.h"

namespace donut::input {

int glfwKeyCode(Key key);  // GLFW_KEY_UNKNOWN (-1) if the core has a key GLFW lacks
std::optional<Key> keyFromGlfw(int code);  // none for a key the core does not name

}  // namespace donut::input
