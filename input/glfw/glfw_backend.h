#pragma once
// Fills InputSnapshots from GLFW: keyboard, mouse and every joystick that has
// a gamepad mapping (GLFW's built-in SDL_GameControllerDB plus an optional
// user file). Call poll() once per frame after glfwPollEvents().
#include "input/gamepad_normalize.h"
#include "input/snapshot.h"

#include "engine/log.h"

#include <array>
#include <string>

struct GLFWwindow;

namespace donut::input {

class GlfwInputBackend {
public:
    // Installs a scroll callback on `window` that chains to any callback set
    // before (so install it before ImGui's, or forward with addScroll).
    GlfwInputBackend(GLFWwindow* window, const Logger& logger, bool installScrollCallback = true);
    ~GlfwInputBackend();
    GlfwInputBackend(const GlfwInputBackend&) = delete;
    GlfwInputBackend& operator=(const GlfwInputBackend&) = delete;

    // SDL_GameControllerDB-format mappings (glfwUpdateGamepadMappings). A
    // missing file is fine (nothing to add); a bad one is logged, false.
    bool loadGamepadMappings(const std::string& path);

    void addScroll(double x, double y);  // wheel steps, from a scroll callback
    InputSnapshot poll();                // also logs gamepads that come and go

private:
    GLFWwindow* window_;
    const Logger& logger_;
    GamepadNormalizer normalizer_;
    InputSnapshot previous_;
    glm::vec2 scroll_{0.0f};
    bool first_ = true;
    std::array<bool, 16> warnedNoMapping_{};
    bool installed_ = false;
};

}  // namespace donut::input
