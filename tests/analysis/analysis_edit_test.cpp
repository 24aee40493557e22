// The analysis pass during edits (issue 37): keyed by the net's revision it
// skips a frame that changed nothing without looking at the net; an edit
// re-evaluates only the patches that use the moved points, and that partial
// pass equals a fresh full one bit for bit (the full pass is judged against
// the CPU by analysis_pass_test.cpp). SceneRenderer keeps the automatic
// colour range during a gesture and forms it again after, judged by the
// scaling law: a net scaled by s has K / s^2 and H / s, so their ranges too.
#include "engine/surface/edit_region.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/net_revision.h"
#include "engine/scene/orbit_camera.h"
#include "engine/mesh/surface_mesh.h"
#include "passes/analysis_pass.h"
#include "passes/offscreen_target.h"
#include "render/scene_renderer.h"
#include "testing/sample_nets.h"
#include "tests/gl/gl_fixture.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace donut;

namespace {

constexpr int level = 9;

std::vector<glm::vec4> fullPass(const ControlNet& net) {
    AnalysisPass fresh(test::shaderDir());
    fresh.evaluate(net, level);
    return fresh.readBack();
}

bool sameBits(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec4)) == 0;
}

ControlNet scaled(const ControlNet& net, float s) {
    ControlNet out = net;
    for (int i = 0; i < net.pointCount(); ++i) out.setPoint(i, net.point(i) * s);
    return out;
}

// A net with a moved point: `point` pushed by (0.3, -0.2, 0.25) and, on a rational net, its weight x 1.5.
ControlNet moved(const ControlNet& net, int point) {
    ControlNet out = net;
    out.setPoint(point, net.point(point) + glm::vec3(0.3f, -0.2f, 0.25f));
    if (net.rational()) out.setWeight(point, net.weight(point) * 1.5f);
    return out;
}

}  // namespace

TEST_CASE("analysis pass: a revision it evaluated dispatches nothing, and a new one only what moved",
          "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisPass pass(test::shaderDir());
    const ControlNet net = wobblyTorus(8, 8);
    const std::uint64_t first = nextNetRevision();
    CHECK(pass.evaluate(net, level, first));
    CHECK(pass.lastDispatchedPatches() == 64);
    CHECK_FALSE(pass.evaluate(net, level, first));
    // The revision is the caller's word that nothing changed: the net is not looked at.
    const ControlNet edited = moved(net, 27);
    CHECK_FALSE(pass.evaluate(edited, level, first));
    CHECK(sameBits(pass.readBack(), fullPass(net)));
    // A new revision of the same net: compared, nothing moved, nothing dispatched.
    CHECK_FALSE(pass.evaluate(net, level, nextNetRevision()));
    // One point of a periodic net is used by 4 x 4 patches.
    CHECK(pass.evaluate(edited, level, nextNetRevision()));
    CHECK(pass.lastDispatchedPatches() == 16);
    CHECK(sameBits(pass.readBack(), fullPass(edited)));
    // Another level is another grid: a full pass.
    CHECK(pass.evaluate(edited, level + 4, nextNetRevision()));
    CHECK(pass.lastDispatchedPatches() == 64);
}

TEST_CASE("analysis pass: an edit's partial pass equals a full one bit for bit, on every kind of net",
          "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    std::vector<ControlNet> nets{wobblyTorus(12, 12), *presetNet("sheet"), *presetNet("crease"), *presetNet("tube")};
    unsigned seed = 3790;
    for (const NurbsKind kind : allNurbsKinds())
        if (seed++ % 4 == 0) nets.push_back(randomNurbsNet(kind, seed));
    for (const ControlNet& net : nets) {
        // The first point, one in the middle and the last: the padding's
        // copies, the closing row and column of an open direction.
        for (const int point : {0, net.index(net.rows() / 2, net.cols() / 2), net.pointCount() - 1}) {
            INFO(net.rows() << " x " << net.cols() << " net, rational " << net.rational() << ", point " << point);
            AnalysisPass pass(test::shaderDir());
            pass.evaluate(net, level, nextNetRevision());
            const ControlNet edited = moved(net, point);
            CHECK(pass.evaluate(edited, level, nextNetRevision()));
            CHECK(pass.lastDispatchedPatches() == patchCount(patchRunsToEvaluate(edited, {point})));
            CHECK(sameBits(pass.readBack(), fullPass(edited)));
        }
    }
    // More points than are uploaded one by one (EvaluatePass::maxPointUploads): the whole net at once.
    const ControlNet big = wobblyTorus(16, 16);
    ControlNet edited = big;
    for (int i = 0; i < 100; ++i) edited.setPoint(i, big.point(i) * 1.05f);
    AnalysisPass pass(test::shaderDir());
    pass.evaluate(big, level, nextNetRevision());
    CHECK(pass.evaluate(edited, level, nextNetRevision()));
    CHECK(pass.lastDispatchedPatches() < big.patchCount());
    CHECK(sameBits(pass.readBack(), fullPass(edited)));
}

TEST_CASE("scene renderer: the automatic colour range holds during a gesture and follows the surface after it",
          "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    SceneRenderer scene({test::shaderDir()});
    OffscreenTarget target({"analysis range test", 160, 120, 1});
    const ControlNet net = ControlNet::defaultDonut();
    const OrbitCamera camera = OrbitCamera::framing(surfaceBounds(net), 30.0f, 35.0f, 40.0f, 160.0f / 120.0f);
    const auto draw = [&](const ControlNet& n, std::uint64_t revision, SurfaceShading mode, bool editing) {
        SceneStyle style;
        style.shading = mode;
        scene.evaluate(n, 17, revision);
        target.bind();
        scene.draw(n, camera, 160, 120, style, editing);
        REQUIRE(scene.lastAnalysisRange());
        return *scene.lastAnalysisRange();
    };
    const AnalysisRange gaussian = draw(net, nextNetRevision(), SurfaceShading::gaussian, false);
    const AnalysisRange mean = draw(net, nextNetRevision(), SurfaceShading::mean, false);
    REQUIRE(gaussian.high > 0.0);
    // The gesture: the net scaled by 2 in steps, the ranges as they were.
    for (const float s : {1.5f, 2.0f}) {
        const std::uint64_t revision = nextNetRevision();
        const AnalysisRange k = draw(scaled(net, s), revision, SurfaceShading::gaussian, true);
        CHECK(k.low == gaussian.low);
        CHECK(k.high == gaussian.high);
        const AnalysisRange h = draw(scaled(net, s), revision, SurfaceShading::mean, true);
        CHECK(h.high == mean.high);
    }
    // Released (the same revision, no gesture): K / 4 and H / 2.
    const ControlNet twice = scaled(net, 2.0f);
    const std::uint64_t last = nextNetRevision();
    const AnalysisRange k = draw(twice, last, SurfaceShading::gaussian, false);
    CHECK(k.high == Approx(gaussian.high / 4.0).epsilon(1e-5));
    CHECK(k.low == Approx(gaussian.low / 4.0).epsilon(1e-5));
    const AnalysisRange h = draw(twice, last, SurfaceShading::mean, false);
    CHECK(h.high == Approx(mean.high / 2.0).epsilon(1e-5));
}
