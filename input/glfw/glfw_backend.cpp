#include "input/glfw/glfw_backend.h"

#include "input/glfw/glfw_keys.h"

#include "engine/atomic_file.h"
#include "engine/error.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <filesystem>
#include <map>

namespace donut::input {
namespace {

// GLFW's callbacks are plain functions with a window; this finds the backend
// without claiming the window's user pointer, which the app may need.
std::map<GLFWwindow*, GlfwInputBackend*>& scrollTargets() {
    static std::map<GLFWwindow*, GlfwInputBackend*> targets;
    return targets;
}
std::map<GLFWwindow*, void (*)(GLFWwindow*, double, double)>& chainedCallbacks() {
    static std::map<GLFWwindow*, void (*)(GLFWwindow*, double, double)> chained;
    return chained;
}

void onScroll(GLFWwindow* window, double x, double y) {
    if (auto it = scrollTargets().find(window); it != scrollTargets().end()) it->second->addScroll(x, y);
    if (auto it = chainedCallbacks().find(window); it != chainedCallbacks().end() && it->second) it->second(window, x, y);
}

}  // namespace

GlfwInputBackend::GlfwInputBackend(GLFWwindow* window, const Logger& logger, bool installScrollCallback)
    : window_(window), logger_(logger) {
    if (installScrollCallback) {
        scrollTargets()[window] = this;
        chainedCallbacks()[window] = glfwSetScrollCallback(window, onScroll);
        installed_ = true;
    }
}

GlfwInputBackend::~GlfwInputBackend() {
    if (!installed_) return;
    glfwSetScrollCallback(window_, chainedCallbacks()[window_]);
    scrollTargets().erase(window_);
    chainedCallbacks().erase(window_);
}

bool GlfwInputBackend::loadGamepadMappings(const std::string& path) {
    if (!std::filesystem::exists(path)) return true;
    try {
        const std::string text = readFile(path);
        if (glfwUpdateGamepadMappings(text.c_str()) != GLFW_TRUE) {
            logger_.error(fmt::format("{}: GLFW refused the gamepad mappings (SDL_GameControllerDB format expected)", path));
            return false;
        }
        logger_.info(fmt::format("{}: gamepad mappings loaded", path));
        return true;
    } catch (const Error& e) {
        logger_.error(e.what());
        return false;
    }
}

void GlfwInputBackend::addScroll(double x, double y) { scroll_ += glm::vec2(float(x), float(y)); }

InputSnapshot GlfwInputBackend::poll() {
    InputSnapshot s;
    for (int k = 0; k < keyCount(); ++k) {
        const int code = glfwKeyCode(Key(k));
        if (code != GLFW_KEY_UNKNOWN) s.keyboard.press(Key(k), glfwGetKey(window_, code) == GLFW_PRESS);
    }

    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window_, &x, &y);
    int width = 0, height = 0;
    glfwGetWindowSize(window_, &width, &height);
    // Minimised: no pointer (and no stale clicks).
    s.mouse.present = width > 0 && height > 0 && glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_FALSE;
    s.mouse.position = {float(x), float(y)};
    s.mouse.windowSize = {float(std::max(width, 1)), float(std::max(height, 1))};
    s.mouse.delta = first_ ? glm::vec2(0.0f) : s.mouse.position - previous_.mouse.position;
    s.mouse.scroll = scroll_;
    scroll_ = glm::vec2(0.0f);
    for (int b = 0; b < int(kMouseButtonCount); ++b)
        s.mouse.buttons[std::size_t(b)] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_1 + b) == GLFW_PRESS;

    // Polling every id finds pads present at start-up and those that come and
    // go, without a global joystick callback.
    for (int id = GLFW_JOYSTICK_1; id <= GLFW_JOYSTICK_LAST; ++id) {
        if (!glfwJoystickPresent(id)) continue;
        if (!glfwJoystickIsGamepad(id)) {
            if (!warnedNoMapping_[std::size_t(id)]) {
                const char* guid = glfwGetJoystickGUID(id);
                logger_.warning(fmt::format("joystick {} ({}, GUID {}) has no gamepad mapping: add one to the gamepad mapping file",
                                            id, glfwGetJoystickName(id) ? glfwGetJoystickName(id) : "?", guid ? guid : "?"));
                warnedNoMapping_[std::size_t(id)] = true;
            }
            continue;
        }
        GLFWgamepadstate state;
        if (!glfwGetGamepadState(id, &state)) continue;
        RawGamepad raw;
        raw.id = id;
        const char* name = glfwGetGamepadName(id);
        raw.name = name ? name : "Gamepad";
        for (std::size_t b = 0; b < kGamepadButtonCount; ++b) raw.buttons[b] = state.buttons[b] == GLFW_PRESS;
        for (std::size_t a = 0; a < raw.axes.size(); ++a) raw.axes[a] = state.axes[a];
        s.gamepads.push_back(normalizer_.normalize(raw));
    }
    for (const auto& pad : s.gamepads)
        if (!previous_.gamepad(pad.id)) logger_.info(fmt::format("gamepad {} connected: {}", pad.id, pad.name));
    for (const auto& pad : previous_.gamepads) {
        if (s.gamepad(pad.id)) continue;
        logger_.info(fmt::format("gamepad {} disconnected: {}", pad.id, pad.name));
        normalizer_.forget(pad.id);
        warnedNoMapping_[std::size_t(pad.id)] = false;
    }
    previous_ = s;
    first_ = false;
    return s;
}

}  // namespace donut::input
