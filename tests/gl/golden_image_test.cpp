// Golden images of the seed's looks (tests/gl/golden.h says how they are kept).
#include "engine/base/error.h"
#include "engine/io/bump_file.h"
#include "tests/gl/golden.h"
#include "tests/gl/image_compare.h"
#include "tests/gl/render_scene.h"
#include "tests/support/scratch_dir.h"

#include <cstdlib>
#include <filesystem>

using namespace donut;
using test::checkGolden;
using test::compare;
using test::Comparison;

TEST_CASE("golden: the default gold donut, bump-mapped", "[golden]") {
    test::GlErrorGuard guard;
    test::RenderScene scene;
    const HeightField bump = loadBumpImage(test::sourcePath("assets/bump.png").string());
    scene.surface.setBumpMap(&bump);
    checkGolden("donut_bump", scene.render(scene.params(true, scene.config.bump.strength)));
}

TEST_CASE("golden: wireframe over the unbumped surface, from above", "[golden]") {
    test::GlErrorGuard guard;
    test::RenderScene scene(45.0f, 70.0f);
    scene.level = 9;
    auto params = scene.params(false);
    params.style.wireframe = true;
    checkGolden("donut_wire", scene.render(params));
}

TEST_CASE("golden: patch-id debug shading of an edited net", "[golden]") {
    test::GlErrorGuard guard;
    test::RenderScene scene(-60.0f, 25.0f);
    scene.net.setPoint(6, scene.net.point(6) + glm::vec3(0.0f, 0.0f, 3.0f));
    auto params = scene.params(false);
    params.style.shading = SurfaceShading::patchId;
    checkGolden("donut_patches", scene.render(params));
}

TEST_CASE("golden: a changed image is caught and written out for a person", "[golden]") {
    // The comparison itself must be able to fail: a darker render of the same
    // scene is far outside the thresholds.
    test::GlErrorGuard guard;
    test::RenderScene scene;
    auto params = scene.params(false);
    const Image a = scene.render(params);
    params.style.light.diffuse = glm::vec3(0.7f);
    const Image b = scene.render(params);
    const Comparison c = compare(a, b, 24);
    CHECK(c.meanDifference > 0.5);
}
