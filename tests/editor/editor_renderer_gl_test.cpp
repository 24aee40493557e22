// EditorRenderer's preview: while a drag or nudge runs, the surface is
// evaluated only at the level the draw uses, into a pass of its own, and at
// N again when the edit ends.
#include "tests/gl/gl_fixture.h"
#include "tests/gl/image_compare.h"

#include "editor/app/editor_renderer.h"
#include "editor/core/editor.h"
#include "engine/surface/net_presets.h"
#include "passes/evaluate_pass.h"
#include "passes/offscreen_target.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

using namespace donut;

namespace {

constexpr int width = 1280, height = 720;

// Shared seam vertices: (rows (n - 1)) x (cols (n - 1)) for the 4 x 4 net.
std::size_t sharedVertices(int n) { return std::size_t(4 * (n - 1)) * std::size_t(4 * (n - 1)); }

struct Frame {
    explicit Frame(editor::Editor& e) : editor(e) {}
    Image draw() {
        renderer.prepare(editor);
        target.bind();
        renderer.draw(editor);
        return target.read();
    }
    editor::Editor& editor;
    editor::EditorRenderer renderer{{test::shaderDir(), nullptr, glm::vec3(0.0f), 24.0f}};
    OffscreenTarget target{{"preview test", width, height, 1}};
};

}  // namespace

TEST_CASE("editor renderer: a nudge at N = 257 is evaluated at the drawn level and at N when it ends", "[editor][preview]") {
    test::GlErrorGuard guard;
    editor::EditorSettings settings;
    settings.viewport = {width, height};
    editor::Editor editor(ControlNet::defaultDonut(), settings, test::glLog().logger);
    Frame frame(editor);
    frame.draw();  // learns the GPU's maximum N
    REQUIRE(editor.levels().setLevel(257));
    frame.draw();
    const DrawLevel drawn = frame.renderer.lastDraw();
    REQUIRE(drawn.coarsened());
    CHECK(frame.renderer.previewLevel() == 0);
    CHECK(frame.renderer.vertexCount() == sharedVertices(257));

    editor.selector().select(5);
    editor.gestures().nudge({0.0f, 0.4f, 0.0f}, false);
    REQUIRE(editor.gestures().nudging());
    const Image during = frame.draw();
    CHECK(frame.renderer.previewLevel() == drawn.drawn);
    CHECK(frame.renderer.vertexCount() == sharedVertices(drawn.drawn));

    editor.gestures().endNudge();
    const Image after = frame.draw();
    CHECK(frame.renderer.previewLevel() == 0);
    CHECK(frame.renderer.vertexCount() == sharedVertices(257));
    // The preview drew the moved net: the same picture as N drawn at the
    // same level (the golden images' threshold: what rounding may move).
    const test::Comparison c = test::compare(after, during, 24);
    INFO("max " << c.maxDifference << "/255, mean " << c.meanDifference << "/255, " << c.fractionOver * 100.0
                << "% of pixels over 24");
    // A stale picture (the net before the nudge) has 0.25% of its pixels
    // over 24 (the undo below); the preview had none, on llvmpipe and zink.
    CHECK(c.fractionOver <= 0.0001);
    editor.undo();
    // ... and sees a moved point: undone, it differs.
    const test::Comparison undone = test::compare(after, frame.draw(), 24);
    INFO("undone: max " << undone.maxDifference << "/255, " << undone.fractionOver * 100.0 << "% of pixels over 24");
    CHECK(undone.fractionOver > 0.001);  // 0.25% when this was written
}

TEST_CASE("editor renderer: an unchanged net revision evaluates nothing and a new editor's net is evaluated",
          "[editor][revision]") {
    test::GlErrorGuard guard;
    editor::EditorSettings settings;
    settings.viewport = {width, height};
    editor::Editor first(ControlNet::defaultDonut(), settings, test::glLog().logger);
    Frame frame(first);
    const Image before = frame.draw();
    REQUIRE(frame.renderer.evaluationIncludesCompile());  // one evaluation so far
    frame.draw();
    CHECK(frame.renderer.evaluationIncludesCompile());  // same revision: no second one

    // A second editor starts with a revision of its own: the renderer that
    // drew the first one evaluates the second one's net (same size, one point moved).
    ControlNet moved = ControlNet::defaultDonut();
    moved.setPoint(5, moved.point(5) + glm::vec3(0.0f, 0.4f, 0.0f));
    editor::Editor second(moved, settings, test::glLog().logger);
    CHECK(second.document().netRevision() != first.document().netRevision());
    frame.renderer.prepare(second);
    CHECK_FALSE(frame.renderer.evaluationIncludesCompile());  // a second evaluation ran
    frame.target.bind();
    frame.renderer.draw(second);
    const test::Comparison c = test::compare(before, frame.target.read(), 24);
    CHECK(c.fractionOver > 0.001);
}

TEST_CASE("editor renderer: the N slider of an open net ends where the compute pass refuses", "[editor]") {
    test::GlErrorGuard guard;
    editor::EditorSettings settings;
    settings.viewport = {width, height};
    // 6 x 6 points, clamped both ways: 3 x 3 patches and a closing row and column (not a 6 x 6 periodic net's).
    editor::Editor editor(*presetNet("sheet"), settings, test::glLog().logger);
    Frame frame(editor);
    frame.draw();  // learns the GPU's maximum N
    const int max = editor.levels().maxLevel();
    EvaluatePass pass({test::shaderDir()});
    // The next level is refused before anything is allocated, naming the maximum (evaluating at max itself
    // would take the whole storage block).
    CHECK_THROWS_WITH(pass.evaluate(editor.net(), max + 1),
                      Catch::Contains(fmt::format("is above the maximum {} for a 3 x 3 net", max)));
}
