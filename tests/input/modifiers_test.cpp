#include "input/modifiers.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

using namespace donut::input;

TEST_CASE("modifiers: radial dead zone boundaries keep direction", "[input][modifiers]") {
    const Modifier zone = DeadZone{DeadZone::Kind::radial, 0.2f, 0.9f};
    CHECK(applyModifier(zone, {0.2f, 0.0f}, true, 0.0f) == glm::vec2(0.0f));  // exactly at lower: off
    CHECK(applyModifier(zone, {0.12f, 0.16f}, true, 0.0f) == glm::vec2(0.0f));  // length 0.2
    const glm::vec2 justAbove = applyModifier(zone, {0.0f, 0.27f}, true, 0.0f);
    CHECK(justAbove.x == 0.0f);
    CHECK(justAbove.y == Approx(0.1f));  // (0.27 - 0.2) / 0.7
    const glm::vec2 atUpper = applyModifier(zone, {0.9f * 0.6f, -0.9f * 0.8f}, true, 0.0f);
    CHECK(glm::length(atUpper) == Approx(1.0f));
    CHECK(atUpper.x == Approx(0.6f));
    CHECK(atUpper.y == Approx(-0.8f));
    CHECK(glm::length(applyModifier(zone, {1.0f, 1.0f}, true, 0.0f)) == Approx(1.0f));  // beyond upper: clamped
    // A radial zone ignores a small x when y is large; an axial one does not.
    const glm::vec2 diagonal{0.15f, 0.5f};
    CHECK(applyModifier(zone, diagonal, true, 0.0f).x > 0.0f);
    CHECK(applyModifier(DeadZone{DeadZone::Kind::axial, 0.2f, 0.9f}, diagonal, true, 0.0f).x == 0.0f);
}

TEST_CASE("modifiers: axial dead zone works per component and keeps sign", "[input][modifiers]") {
    const Modifier zone = DeadZone{DeadZone::Kind::axial, 0.1f, 1.0f};
    CHECK(applyModifier(zone, {0.1f, 0.0f}, false, 0.0f).x == 0.0f);
    CHECK(applyModifier(zone, {0.55f, 0.0f}, false, 0.0f).x == Approx(0.5f));
    CHECK(applyModifier(zone, {-0.55f, 0.0f}, false, 0.0f).x == Approx(-0.5f));
    CHECK(applyModifier(zone, {1.0f, 0.0f}, false, 0.0f).x == 1.0f);
    // Radial on a single axis behaves axially.
    CHECK(applyModifier(DeadZone{DeadZone::Kind::radial, 0.1f, 1.0f}, {-0.55f, 0.0f}, false, 0.0f).x == Approx(-0.5f));
}

TEST_CASE("modifiers: scale invert swizzle delta time", "[input][modifiers]") {
    CHECK(applyModifier(Scale{{2.0f, -3.0f}}, {1.0f, 1.0f}, true, 0.0f) == glm::vec2(2.0f, -3.0f));
    CHECK(applyModifier(Invert{true, false}, {1.0f, 2.0f}, true, 0.0f) == glm::vec2(-1.0f, 2.0f));
    CHECK(applyModifier(Invert{}, {1.0f, 2.0f}, true, 0.0f) == glm::vec2(-1.0f, -2.0f));
    CHECK(applyModifier(Swizzle{}, {0.7f, 0.0f}, false, 0.0f) == glm::vec2(0.0f, 0.7f));
    CHECK(applyModifier(DeltaTime{}, {3.0f, -1.0f}, true, 0.5f) == glm::vec2(1.5f, -0.5f));
    CHECK(applyModifier(DeltaTime{}, {3.0f, -1.0f}, true, 0.0f) == glm::vec2(0.0f));
}

TEST_CASE("modifiers: exponent curves axes per component and vectors on length", "[input][modifiers]") {
    CHECK(applyModifier(Exponent{2.0f}, {-0.5f, 0.0f}, false, 0.0f).x == Approx(-0.25f));
    CHECK(applyModifier(Exponent{2.0f}, {1.0f, 0.0f}, false, 0.0f).x == 1.0f);
    const glm::vec2 v = applyModifier(Exponent{2.0f}, {0.3f, 0.4f}, true, 0.0f);  // length 0.5 -> 0.25
    CHECK(glm::length(v) == Approx(0.25f));
    CHECK(v.x / v.y == Approx(0.75f));
    CHECK(applyModifier(Exponent{3.0f}, {0.0f, 0.0f}, true, 0.0f) == glm::vec2(0.0f));
}

TEST_CASE("modifiers: order matters (dead zone before scale differs from after)", "[input][modifiers]") {
    const std::vector<Modifier> zoneFirst{DeadZone{DeadZone::Kind::axial, 0.2f, 1.0f}, Scale{glm::vec2(0.5f)}};
    const std::vector<Modifier> scaleFirst{Scale{glm::vec2(0.5f)}, DeadZone{DeadZone::Kind::axial, 0.2f, 1.0f}};
    CHECK(applyModifiers(zoneFirst, {0.3f, 0.0f}, false, 0.0f).x == Approx(0.0625f));
    CHECK(applyModifiers(scaleFirst, {0.3f, 0.0f}, false, 0.0f).x == 0.0f);  // 0.15 is inside the zone
}
