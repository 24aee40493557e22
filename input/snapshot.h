#pragma once
// What the devices look like at one instant, already normalised: the pure
// core maps these to actions, tests build them by hand, the GLFW backend and
// the trace player fill them.
#include "input/controls.h"

#include <glm/vec2.hpp>

#include <array>
#include <bitset>
#include <algorithm>
#include <string>
#include <vector>

namespace donut::input {

struct KeyboardState {
    std::bitset<kMaxKeys> down;
    void press(Key key, bool isDown = true) { down.set(key, isDown); }
    bool isDown(Key key) const { return down.test(key); }
    bool operator==(const KeyboardState&) const = default;
};

struct MouseState {
    bool present = true;           // a window with a cursor exists
    glm::vec2 position{0.0f};      // cursor, pixels from the view's top left (the window less a docked panel), y down
    glm::vec2 delta{0.0f};         // cursor motion since the previous snapshot, pixels
    glm::vec2 scroll{0.0f};        // wheel steps since the previous snapshot (y: away from the user > 0)
    glm::vec2 windowSize{1.0f};    // the view's size, for the pointer's normalised coordinates
    std::array<bool, kMouseButtonCount> buttons{};
    bool operator==(const MouseState&) const = default;
};

// One connected gamepad. Sticks are -1..1 with y up, triggers 0..1 at rest 0;
// a control whose `present` flag is false reads as released.
struct GamepadState {
    int id = 0;  // GLFW joystick id (0..15); stable while connected
    std::string name;
    std::array<bool, kGamepadButtonCount> buttons{};
    std::array<glm::vec2, 2> sticks{};   // GamepadStick::left, ::right
    std::array<float, 2> triggers{};     // GamepadTrigger::left, ::right
    std::array<bool, 2> stickPresent{true, true};
    std::array<bool, 2> triggerPresent{true, true};
    bool operator==(const GamepadState&) const = default;
};

// A gamepad missing from `gamepads` is disconnected.
struct InputSnapshot {
    KeyboardState keyboard;
    MouseState mouse;
    std::vector<GamepadState> gamepads;

    const GamepadState* gamepad(int id) const {
        for (const auto& g : gamepads)
            if (g.id == id) return &g;
        return nullptr;
    }
    GamepadState& connectGamepad(int id, std::string name = "Gamepad") {
        for (auto& g : gamepads)
            if (g.id == id) return g;
        gamepads.push_back(GamepadState{.id = id, .name = std::move(name)});
        return gamepads.back();
    }
    void disconnectGamepad(int id) { std::erase_if(gamepads, [id](const GamepadState& g) { return g.id == id; }); }
    bool operator==(const InputSnapshot&) const = default;
};

}  // namespace donut::input
