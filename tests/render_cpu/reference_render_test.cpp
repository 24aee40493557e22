#include "testing/reference_render.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <cmath>

using namespace donut;

namespace {

// Eye on the -x axis looking at the origin, z up. The centre ray meets the
// outer equator at (-385/72, 0, 0), patch (0, 0) at u = v = 1/2, with t_u =
// (0, -35/4, 0) and t_v = (0, 0, 3) (hand-derived in surface_raycast_test).
// Eye axes: right = forward x up = x x z = -y, up = z, back = -x, so in eye
// space t_u = (35/4, 0, 0), t_v = (0, 3, 0), N = t_u x t_v = (0, 0, 105/4).
OrbitCamera sideCamera() {
    OrbitCamera c = OrbitCamera::framing(surfaceBounds(ControlNet::defaultDonut()), 180.0f, 0.0f, 40.0f, 4.0f / 3.0f);
    c.setTarget(glm::vec3(0.0f));
    return c;
}

HeightField constantField(float value) {
    return {bumpWidth, bumpHeight, std::vector<float>(std::size_t(bumpWidth) * bumpHeight, value)};
}

}  // namespace

TEST_CASE("reference render: the centre pixel facing the headlight is ambient + diffuse + specular", "[reference]") {
    const RenderConfig config;
    const ReferenceRenderer renderer(ControlNet::defaultDonut(), config, nullptr);
    const auto s = renderer.shadePixel(sideCamera(), {320.0f, 240.0f}, 640, 480);
    REQUIRE(s);
    CHECK(s->hit.position.x == Approx(-385.0 / 72.0).epsilon(1e-9));
    CHECK(glm::length(s->normalEye - glm::vec3(0, 0, 1)) < 1e-5f);
    // N = L = V = (0, 0, 1): everything at full strength.
    const glm::vec3 want = 0.1f * config.material.ambient + config.material.diffuse + config.material.specular;
    CHECK(glm::length(s->colour - want) < 1e-4f);
}

TEST_CASE("reference render: a slope along u tilts the normal as formula (4) says", "[reference]") {
    // T = x / W: dT/ds = 1 away from the wrap, so dT/du = k / rows = k / 4.
    // k = 105 gives dT/du = 105/4 = |N|: N' = (0,0,105/4) + (105/4)(-1,0,0)
    // -> (-1, 0, 1)/sqrt2. Then N.L = 1/sqrt2, R = 2 (N.L) N - L = (-1, 0, 0),
    // R.V = 0: colour = 0.1 ka + kd / sqrt2.
    HeightField ramp = constantField(0.0f);
    for (int y = 0; y < bumpHeight; ++y)
        for (int x = 0; x < bumpWidth; ++x) ramp.values[std::size_t(y) * bumpWidth + std::size_t(x)] = float(x) / bumpWidth;
    RenderConfig config;
    config.bump.strength = 105.0f;
    const ReferenceRenderer renderer(ControlNet::defaultDonut(), config, &ramp);
    const auto s = renderer.shadePixel(sideCamera(), {320.0f, 240.0f}, 640, 480);
    REQUIRE(s);
    const float h = 1.0f / std::sqrt(2.0f);
    CHECK(glm::length(s->normalEye - glm::vec3(-h, 0.0f, h)) < 1e-3f);
    const glm::vec3 want = 0.1f * config.material.ambient + h * config.material.diffuse;
    CHECK(glm::length(s->colour - want) < 1e-3f);
    // Bump switched off in the config: back to the unbumped normal.
    config.bump.enabled = false;
    const ReferenceRenderer off(ControlNet::defaultDonut(), config, &ramp);
    CHECK(glm::length(off.shadePixel(sideCamera(), {320.0f, 240.0f}, 640, 480)->normalEye - glm::vec3(0, 0, 1)) < 1e-5f);
}

TEST_CASE("reference render: a constant bump texture gives exactly the unbumped image", "[reference]") {
    const ControlNet net = ControlNet::defaultDonut();
    const HeightField flat = constantField(0.7f);
    const RenderConfig config;
    const OrbitCamera camera = OrbitCamera::framing(surfaceBounds(net), 30.0f, 35.0f, 40.0f, 4.0f / 3.0f);
    const auto bumped = ReferenceRenderer(net, config, &flat).renderRgb8(camera, 64, 48);
    const auto plain = ReferenceRenderer(net, config, nullptr).renderRgb8(camera, 64, 48);
    CHECK(bumped == plain);
    // And the image is not just background: the donut's gold is in it
    // (red > blue, unlike the grey-blue background).
    int gold = 0;
    for (std::size_t i = 0; i < plain.size(); i += 3) gold += plain[i] > plain[i + 2] + 40;
    CHECK(gold > 64 * 48 / 5);
}
