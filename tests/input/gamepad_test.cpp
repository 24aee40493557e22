#include "input/gamepad_normalize.h"
#include "input/glfw/glfw_keys.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <set>

using namespace donut::input;

TEST_CASE("gamepad: triggers go from GLFW's -1..1 to 0..1", "[input][gamepad]") {
    CHECK(normalizeTrigger(-1.0f) == 0.0f);
    CHECK(normalizeTrigger(0.0f) == 0.5f);
    CHECK(normalizeTrigger(1.0f) == 1.0f);
    CHECK(normalizeTrigger(1.2f) == 1.0f);
    CHECK(normalizeTrigger(-1.5f) == 0.0f);
}

TEST_CASE("gamepad: sticks flip y to up drop drift and stay in the unit disc", "[input][gamepad]") {
    CHECK(normalizeStick(0.0f, -1.0f, 0.1f) == glm::vec2(0.0f, 1.0f));  // GLFW: up is -1
    CHECK(normalizeStick(0.05f, 0.05f, 0.1f) == glm::vec2(0.0f));
    CHECK(normalizeStick(0.1f, 0.0f, 0.1f) == glm::vec2(0.0f));  // at the edge dead zone
    CHECK(normalizeStick(0.55f, 0.0f, 0.1f).x == Approx(0.5f));
    CHECK(glm::length(normalizeStick(1.0f, 1.0f, 0.1f)) == Approx(1.0f));  // square gates clamp
}

TEST_CASE("gamepad: a trigger that only ever reads exactly 0 is absent not half pressed", "[input][gamepad]") {
    GamepadNormalizer normalizer(0.05f);
    RawGamepad raw;
    raw.id = 1;
    raw.axes = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, -1.0f};  // left trigger unmapped, right at rest
    GamepadState g = normalizer.normalize(raw);
    CHECK_FALSE(g.triggerPresent[0]);
    CHECK(g.triggers[0] == 0.0f);
    CHECK(g.triggerPresent[1]);
    CHECK(g.triggers[1] == 0.0f);
    raw.axes[4] = 0.5f;  // it moved: it exists
    g = normalizer.normalize(raw);
    CHECK(g.triggerPresent[0]);
    CHECK(g.triggers[0] == 0.75f);
    raw.axes[4] = 0.0f;
    CHECK(normalizer.normalize(raw).triggers[0] == 0.5f);  // now a real half press
    normalizer.forget(1);
    CHECK_FALSE(normalizer.normalize(raw).triggerPresent[0]);
}

TEST_CASE("gamepad: every core key has its own GLFW key code", "[input][gamepad]") {
    std::set<int> codes;
    for (int k = 0; k < keyCount(); ++k) {
        INFO(keyName(Key(k)));
        const int code = glfwKeyCode(Key(k));
        CHECK(code != -1);
        CHECK(codes.insert(code).second);
    }
}
