#include "input/glfw/glfw_keys.h"

#include <GLFW/glfw3.h>

#include <array>
#include <string_view>
#include <utility>

namespace donut::input {
namespace {

struct Named {
    std::string_view name;
    int code;
};

constexpr Named kNamed[] = {
    {"space", GLFW_KEY_SPACE}, {"enter", GLFW_KEY_ENTER}, {"escape", GLFW_KEY_ESCAPE}, {"tab", GLFW_KEY_TAB},
    {"backspace", GLFW_KEY_BACKSPACE}, {"insert", GLFW_KEY_INSERT}, {"delete", GLFW_KEY_DELETE},
    {"right", GLFW_KEY_RIGHT}, {"left", GLFW_KEY_LEFT}, {"down", GLFW_KEY_DOWN}, {"up", GLFW_KEY_UP},
    {"page_up", GLFW_KEY_PAGE_UP}, {"page_down", GLFW_KEY_PAGE_DOWN}, {"home", GLFW_KEY_HOME}, {"end", GLFW_KEY_END},
    {"f1", GLFW_KEY_F1}, {"f2", GLFW_KEY_F2}, {"f3", GLFW_KEY_F3}, {"f4", GLFW_KEY_F4}, {"f5", GLFW_KEY_F5},
    {"f6", GLFW_KEY_F6}, {"f7", GLFW_KEY_F7}, {"f8", GLFW_KEY_F8}, {"f9", GLFW_KEY_F9}, {"f10", GLFW_KEY_F10},
    {"f11", GLFW_KEY_F11}, {"f12", GLFW_KEY_F12},
    {"minus", GLFW_KEY_MINUS}, {"equal", GLFW_KEY_EQUAL}, {"left_bracket", GLFW_KEY_LEFT_BRACKET},
    {"right_bracket", GLFW_KEY_RIGHT_BRACKET}, {"backslash", GLFW_KEY_BACKSLASH}, {"semicolon", GLFW_KEY_SEMICOLON},
    {"apostrophe", GLFW_KEY_APOSTROPHE}, {"grave_accent", GLFW_KEY_GRAVE_ACCENT}, {"comma", GLFW_KEY_COMMA},
    {"period", GLFW_KEY_PERIOD}, {"slash", GLFW_KEY_SLASH},
    {"kp_0", GLFW_KEY_KP_0}, {"kp_1", GLFW_KEY_KP_1}, {"kp_2", GLFW_KEY_KP_2}, {"kp_3", GLFW_KEY_KP_3},
    {"kp_4", GLFW_KEY_KP_4}, {"kp_5", GLFW_KEY_KP_5}, {"kp_6", GLFW_KEY_KP_6}, {"kp_7", GLFW_KEY_KP_7},
    {"kp_8", GLFW_KEY_KP_8}, {"kp_9", GLFW_KEY_KP_9}, {"kp_add", GLFW_KEY_KP_ADD},
    {"kp_subtract", GLFW_KEY_KP_SUBTRACT}, {"kp_multiply", GLFW_KEY_KP_MULTIPLY}, {"kp_divide", GLFW_KEY_KP_DIVIDE},
    {"kp_enter", GLFW_KEY_KP_ENTER}, {"kp_decimal", GLFW_KEY_KP_DECIMAL},
    {"left_shift", GLFW_KEY_LEFT_SHIFT}, {"right_shift", GLFW_KEY_RIGHT_SHIFT},
    {"left_control", GLFW_KEY_LEFT_CONTROL}, {"right_control", GLFW_KEY_RIGHT_CONTROL},
    {"left_alt", GLFW_KEY_LEFT_ALT}, {"right_alt", GLFW_KEY_RIGHT_ALT},
    {"left_super", GLFW_KEY_LEFT_SUPER}, {"right_super", GLFW_KEY_RIGHT_SUPER},
};

}  // namespace

int glfwKeyCode(Key key) {
    const std::string_view name = keyName(key);
    // Letters and digits: GLFW uses their upper-case ASCII codes.
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
    for (const auto& n : kNamed)
        if (n.name == name) return n.code;
    return GLFW_KEY_UNKNOWN;
}

std::optional<Key> keyFromGlfw(int code) {
    static const auto table = [] {
        std::array<std::optional<Key>, GLFW_KEY_LAST + 1> t{};
        for (int k = 0; k < keyCount(); ++k)
            if (const int c = glfwKeyCode(Key(k)); c >= 0) t[std::size_t(c)] = Key(k);
        return t;
    }();
    if (code < 0 || code > GLFW_KEY_LAST) return std::nullopt;
    return table[std::size_t(code)];
}

}  // namespace donut::input
