#include "input/controls.h"

#include <array>
#include <vector>

namespace donut::input {
namespace {

struct Named {
    std::string_view name, display;
};

std::vector<Named> buildKeyTable() {
    // Letters and digits are generated; their names are themselves.
    static const std::string letters = "abcdefghijklmnopqrstuvwxyz";
    static const std::string upper = "ABCDEFGHIJKLMNOPQRSTUVWXYZ";
    static const std::string digits = "0123456789";
    std::vector<Named> table;
    for (std::size_t i = 0; i < letters.size(); ++i)
        table.push_back({std::string_view(letters).substr(i, 1), std::string_view(upper).substr(i, 1)});
    for (std::size_t i = 0; i < digits.size(); ++i)
        table.push_back({std::string_view(digits).substr(i, 1), std::string_view(digits).substr(i, 1)});
    static const Named rest[] = {
        {"space", "Space"}, {"enter", "Enter"}, {"escape", "Esc"}, {"tab", "Tab"}, {"backspace", "Backspace"},
        {"insert", "Insert"}, {"delete", "Delete"}, {"right", "Right"}, {"left", "Left"}, {"down", "Down"},
        {"up", "Up"}, {"page_up", "Page Up"}, {"page_down", "Page Down"}, {"home", "Home"}, {"end", "End"},
        {"f1", "F1"}, {"f2", "F2"}, {"f3", "F3"}, {"f4", "F4"}, {"f5", "F5"}, {"f6", "F6"}, {"f7", "F7"},
        {"f8", "F8"}, {"f9", "F9"}, {"f10", "F10"}, {"f11", "F11"}, {"f12", "F12"},
        {"minus", "-"}, {"equal", "="}, {"left_bracket", "["}, {"right_bracket", "]"}, {"backslash", "\\"},
        {"semicolon", ";"}, {"apostrophe", "'"}, {"grave_accent", "`"}, {"comma", ","}, {"period", "."},
        {"slash", "/"},
        {"kp_0", "Keypad 0"}, {"kp_1", "Keypad 1"}, {"kp_2", "Keypad 2"}, {"kp_3", "Keypad 3"},
        {"kp_4", "Keypad 4"}, {"kp_5", "Keypad 5"}, {"kp_6", "Keypad 6"}, {"kp_7", "Keypad 7"},
        {"kp_8", "Keypad 8"}, {"kp_9", "Keypad 9"}, {"kp_add", "Keypad +"}, {"kp_subtract", "Keypad -"},
        {"kp_multiply", "Keypad *"}, {"kp_divide", "Keypad /"}, {"kp_enter", "Keypad Enter"},
        {"kp_decimal", "Keypad ."},
        {"left_shift", "Left Shift"}, {"right_shift", "Right Shift"}, {"left_control", "Left Ctrl"},
        {"right_control", "Right Ctrl"}, {"left_alt", "Left Alt"}, {"right_alt", "Right Alt"},
        {"left_super", "Left Super"}, {"right_super", "Right Super"},
    };
    for (const auto& n : rest) table.push_back(n);
    return table;
}

const std::vector<Named>& keyTable() {
    static const std::vector<Named> table = buildKeyTable();
    return table;
}

constexpr std::array<Named, kMouseButtonCount> kMouseButtons{{
    {"left", "Left Mouse"}, {"right", "Right Mouse"}, {"middle", "Middle Mouse"}}};

constexpr std::array<Named, kGamepadButtonCount> kGamepadButtons{{
    {"a", "A"}, {"b", "B"}, {"x", "X"}, {"y", "Y"}, {"left_bumper", "LB"}, {"right_bumper", "RB"},
    {"back", "Back"}, {"start", "Start"}, {"guide", "Guide"}, {"left_thumb", "L3"}, {"right_thumb", "R3"},
    {"dpad_up", "D-pad Up"}, {"dpad_right", "D-pad Right"}, {"dpad_down", "D-pad Down"},
    {"dpad_left", "D-pad Left"}}};

template <std::size_t N>
std::optional<int> indexOf(const std::array<Named, N>& table, std::string_view name) {
    for (std::size_t i = 0; i < N; ++i)
        if (table[i].name == name) return int(i);
    return std::nullopt;
}

}  // namespace

int keyCount() { return int(keyTable().size()); }

std::optional<Key> keyFromName(std::string_view name) {
    const auto& table = keyTable();
    for (std::size_t i = 0; i < table.size(); ++i)
        if (table[i].name == name) return Key(i);
    return std::nullopt;
}

std::string_view keyName(Key key) { return key < keyTable().size() ? keyTable()[key].name : "?"; }
std::string_view keyDisplayName(Key key) { return key < keyTable().size() ? keyTable()[key].display : "?"; }

std::optional<KeyAlias> keyAlias(std::string_view name) {
    static const std::array<Named, 4> aliases{{{"shift", "Shift"}, {"control", "Ctrl"}, {"alt", "Alt"}, {"super", "Super"}}};
    for (const auto& a : aliases) {
        if (a.name != name) continue;
        const std::string left = "left_" + std::string(name), right = "right_" + std::string(name);
        return KeyAlias{a.name, a.display, *keyFromName(left), *keyFromName(right)};
    }
    return std::nullopt;
}

std::optional<int> mouseButtonFromName(std::string_view name) { return indexOf(kMouseButtons, name); }
std::string_view mouseButtonName(int b) { return b >= 0 && b < int(kMouseButtonCount) ? kMouseButtons[std::size_t(b)].name : "?"; }
std::string_view mouseButtonDisplayName(int b) {
    return b >= 0 && b < int(kMouseButtonCount) ? kMouseButtons[std::size_t(b)].display : "?";
}
std::optional<int> gamepadButtonFromName(std::string_view name) { return indexOf(kGamepadButtons, name); }
std::string_view gamepadButtonName(int b) {
    return b >= 0 && b < int(kGamepadButtonCount) ? kGamepadButtons[std::size_t(b)].name : "?";
}
std::string_view gamepadButtonDisplayName(int b) {
    return b >= 0 && b < int(kGamepadButtonCount) ? kGamepadButtons[std::size_t(b)].display : "?";
}

}  // namespace donut::input
