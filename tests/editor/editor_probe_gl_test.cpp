// The probe's principal directions as the editor's view draws them: on the
// exact torus seen from +x level with the ring, the pointer at the view's
// centre lies on the outer equator, where k1's direction is the parallel
// (world y: the screen's horizontal) and k2's the meridian (world z: its
// vertical). Headless, EditorRenderer alone.
#include "tests/gl/gl_fixture.h"

#include "editor/app/editor_renderer.h"
#include "editor/core/editor.h"
#include "engine/surface/net_presets.h"
#include "passes/offscreen_target.h"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace donut;

namespace {

constexpr int viewWidth = 640, viewHeight = 480;

bool near(const std::uint8_t* p, glm::vec3 colour) {
    for (int k = 0; k < 3; ++k)
        if (std::abs(int(p[k]) - int(std::lround(colour[k] * 255.0f))) > 3) return false;
    return true;
}

// Whether a pixel of `colour` lies within a pixel of (x, y), across the line.
bool lineColourAt(const Image& image, int x, int y, glm::vec3 colour, bool horizontal) {
    for (int d = -1; d <= 1; ++d)
        if (near(image.pixel(horizontal ? x : x + d, horizontal ? y + d : y), colour)) return true;
    return false;
}

}  // namespace

TEST_CASE("editor probe: the principal directions are drawn at the probe, k1 along the parallel, k2 the meridian",
          "[editor][probe]") {
    test::GlErrorGuard guard;
    editor::EditorSettings settings;
    settings.viewport = {viewWidth, viewHeight};
    editor::Editor editor(exactTorus(4.0, 1.5), settings, test::glLog().logger);
    editor.view().camera().setYaw(0.0f);  // from +x along -x: right is world +y, up is +z
    editor.view().camera().setPitch(0.0f);
    editor.display().controlNet = false;
    editor.selector().hoverAt(glm::vec2(0.0f));  // the pointer at the view's centre
    editor::EditorRenderer renderer({test::shaderDir(), nullptr, glm::vec3(0.0f), 24.0f});
    const OffscreenTarget target({"probe test", viewWidth, viewHeight, 1});
    const auto draw = [&] {
        renderer.prepare(editor);
        target.bind();
        renderer.draw(editor);
        return target.read();
    };
    const Image phong = draw();
    CHECK_FALSE(renderer.probe());  // only in the analysis views

    editor.display().surface.shading = SurfaceShading::gaussian;
    const Image gaussian = draw();
    REQUIRE(renderer.probe());
    REQUIRE(renderer.probe()->underPointer);
    const int cx = viewWidth / 2, cy = viewHeight / 2;
    // 64 px long: 20 px out from the centre either way is on both lines, 40 px is past their ends.
    for (const int s : {-20, 20}) {
        INFO("offset " << s);
        CHECK(lineColourAt(gaussian, cx + s, cy, editor::EditorRenderer::k1Colour, true));
        CHECK(lineColourAt(gaussian, cx, cy + s, editor::EditorRenderer::k2Colour, false));
        CHECK(lineColourAt(gaussian, cx, cy + s, glm::vec3(0.0f), false));  // k2's black middle
        CHECK_FALSE(lineColourAt(gaussian, cx, cy + s, editor::EditorRenderer::k1Colour, false));
        CHECK_FALSE(lineColourAt(gaussian, cx + 2 * s, cy, editor::EditorRenderer::k1Colour, true));
        CHECK_FALSE(lineColourAt(phong, cx + s, cy, editor::EditorRenderer::k1Colour, true));
    }
}
