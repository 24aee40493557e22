#pragma once
// The named controls of each device kind, as they appear in binding paths,
// traces and the legend. Keys have a dense index of their own (not GLFW's
// codes) so the pure core needs no GLFW header.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace donut::input {

using Key = std::uint16_t;
inline constexpr std::size_t kMaxKeys = 128;

int keyCount();                                       // real keys only (no either-side aliases)
std::optional<Key> keyFromName(std::string_view name);  // "w", "left_shift", "page_up", ...
std::string_view keyName(Key key);
std::string_view keyDisplayName(Key key);  // "W", "Left Shift", "Page Up"

// "shift", "control", "alt", "super" mean either side: they are read as the
// OR of two real keys.
struct KeyAlias {
    std::string_view name, display;
    Key left, right;
};
std::optional<KeyAlias> keyAlias(std::string_view name);

enum class MouseButton { left, right, middle };
inline constexpr std::size_t kMouseButtonCount = 3;

// Same order as GLFW_GAMEPAD_BUTTON_*, so the backend copies the array.
enum class GamepadButton {
    a, b, x, y, left_bumper, right_bumper, back, start, guide, left_thumb, right_thumb,
    dpad_up, dpad_right, dpad_down, dpad_left
};
inline constexpr std::size_t kGamepadButtonCount = 15;
enum class GamepadStick { left, right };
enum class GamepadTrigger { left, right };

std::optional<int> mouseButtonFromName(std::string_view name);
std::string_view mouseButtonName(int button);
std::string_view mouseButtonDisplayName(int button);
std::optional<int> gamepadButtonFromName(std::string_view name);
std::string_view gamepadButtonName(int button);
std::string_view gamepadButtonDisplayName(int button);

}  // namespace donut::input
