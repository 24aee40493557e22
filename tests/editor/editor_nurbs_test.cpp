// The editor on every kind of net (issue 36 item 7): load, save, autosave
// and undo keep knots, closures and weights exactly; the weight action;
// selection growth that stops at open boundaries; symmetric editing only
// where the net has the symmetry; refinement and knot insertion with the
// selection following. Pure: the core through the real input layer.
#include "tests/editor/editor_test_support.h"

#include "tests/support/scratch_dir.h"

#include "editor/core/autosave.h"
#include "engine/io/net_file.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_evaluator.h"
#include "testing/sample_nets.h"

#include <glm/geometric.hpp>

#include <set>

using namespace donut;
using namespace donut::editor;
using namespace donut::editor::test;

namespace {

// A rational net clamped both ways with uneven knots: the kind that loses
// most if anything along the way drops a field.
ControlNet rationalClampedNet() {
    ControlNet net = randomNurbsNet({Closure::clamped, Closure::clamped, false, true}, 5);
    REQUIRE(net.rational());
    REQUIRE_FALSE(net.uDirection().knots.empty());
    return net;
}

ControlNet preset(const char* name) { return *presetNet(name); }

std::set<int> selected(const Editor& editor) {
    const auto points = editor.selection().points();
    return {points.begin(), points.end()};
}

// The messages the editor logs, for the one-line refusals.
struct RefusalLog {
    std::vector<std::string> lines;
    Logger log{[this](LogLevel, std::string_view m) { lines.emplace_back(m); }, LogLevel::info};
    bool any(const std::string& part) const {
        for (const auto& l : lines)
            if (l.find(part) != std::string::npos) return true;
        return false;
    }
};

// A net of `rows` x 4 points, clamped and uniform both ways: the size limit.
ControlNet tallSheet(int rows) {
    std::vector<glm::vec3> points;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < 4; ++c) points.emplace_back(float(c), float(r) * 0.1f, float((r + c) % 3) * 0.2f);
    return ControlNet(rows, 4, std::move(points), {Closure::clamped, {}}, {Closure::clamped, {}});
}

}  // namespace

TEST_CASE("nurbs editor: load, save, undo and autosave keep knots, closures and weights exactly") {
    const auto dir = donut::test::scratchDir("editor_nurbs_files");
    const ControlNet net = rationalClampedNet();
    const std::string written = (dir / "rational.json").string();
    saveNet(written, net);

    EditorDriver d;
    REQUIRE(d.editor.load(written));
    REQUIRE(d.editor.net() == net);  // points, both directions' closures and knots, weights

    // Saved elsewhere and read back: the same net, bit for bit.
    const std::string again = (dir / "again.json").string();
    REQUIRE(d.editor.saveAs(again));
    REQUIRE(loadNet(again) == net);

    // An edit, its undo, the load's undo and redo.
    d.editor.selector().select(7);
    d.hold("e", 0.5);
    REQUIRE(d.editor.net() != net);
    d.editor.undo();
    REQUIRE(d.editor.net() == net);
    d.editor.undo();
    REQUIRE(d.editor.net() == ControlNet::defaultDonut());
    d.editor.redo();
    REQUIRE(d.editor.net() == net);

    // Autosave writes it and offers it back as it was.
    const std::string autosavePath = (dir / "state" / "autosave.json").string();
    Autosave autosave(autosavePath);
    autosave.update(d.editor.net(), d.editor.document().editRevision(), quietLog());
    const auto offered = Autosave(autosavePath).restorable(ControlNet::defaultDonut(), quietLog());
    REQUIRE(offered);
    REQUIRE(*offered == net);
}

TEST_CASE("nurbs editor: every preset and every random kind loads, and the panel's New makes each preset") {
    const auto dir = donut::test::scratchDir("editor_nurbs_kinds");
    EditorDriver d;
    int k = 0;
    for (const NurbsKind& kind : allNurbsKinds()) {
        const ControlNet net = randomNurbsNet(kind, 40u + unsigned(k));
        const std::string path = (dir / ("kind" + std::to_string(k++) + ".json")).string();
        saveNet(path, net);
        INFO(path);
        REQUIRE(d.editor.load(path));
        REQUIRE(d.editor.net() == net);
    }
    for (const NetPreset& p : netPresets()) {
        REQUIRE(d.editor.newNet(std::string(p.name)));
        REQUIRE(d.editor.net() == p.build());
    }
    const ControlNet before = d.editor.net();
    CHECK_FALSE(d.editor.newNet("teapot"));
    CHECK_THAT(d.editor.status(), Catch::Contains("no preset named teapot"));
    CHECK(d.editor.net() == before);
}

TEST_CASE("nurbs editor: E held scales the selected weights, 2x a second, one undo step") {
    EditorDriver d(ControlNet::defaultDonut());
    d.run(0.25);  // the clock past 0, so the first update with E down has its time step
    d.editor.selector().select(5);
    d.hold("e", 1.0);  // 64 updates of ln 2 / 64
    REQUIRE(d.editor.net().weight(5) == Approx(2.0).epsilon(1e-5));
    for (int i = 0; i < 16; ++i)
        if (i != 5) REQUIRE(d.editor.net().weight(i) == 1.0f);
    REQUIRE(d.editor.net().points() == ControlNet::defaultDonut().points());  // weights only
    REQUIRE(d.editor.document().history().undoCount() == 1);
    CHECK_THAT(d.editor.status(), Catch::Contains("point 5 now weighs 2"));
    // Shift+E: down again, 2x a second.
    d.snap.keyboard.press(key("left_shift"));
    d.step();
    d.hold("e", 0.5);
    d.snap.keyboard.press(key("left_shift"), false);
    d.step();
    REQUIRE(d.editor.net().weight(5) == Approx(std::sqrt(2.0)).epsilon(1e-5));
    d.editor.undo();
    d.editor.undo();
    REQUIRE(d.editor.net() == ControlNet::defaultDonut());
    REQUIRE_FALSE(d.editor.net().rational());
}

TEST_CASE("nurbs editor: the gamepad weights with both bumpers and the d-pad") {
    EditorDriver d;
    input::GamepadState& pad = d.snap.connectGamepad(0, "Test Pad");
    d.editor.selector().select(3);
    pad.buttons[std::size_t(input::GamepadButton::left_bumper)] = true;
    pad.buttons[std::size_t(input::GamepadButton::right_bumper)] = true;
    d.step();
    pad.buttons[std::size_t(input::GamepadButton::dpad_up)] = true;
    d.run(0.5);
    pad.buttons[std::size_t(input::GamepadButton::dpad_up)] = false;
    d.step();
    REQUIRE(d.editor.net().weight(3) == Approx(std::sqrt(2.0)).epsilon(1e-5));
    REQUIRE(d.editor.net().points() == ControlNet::defaultDonut().points());  // not a push
    REQUIRE(d.editor.levels().level() == EditorDriver::defaultSettings().level);  // not the level key
}

TEST_CASE("nurbs editor: a typed weight factor, a typed weight, and refusals that change nothing") {
    RefusalLog said;
    EditorDriver d(ControlNet::defaultDonut(), EditorDriver::defaultSettings(), said.log);
    d.editor.selector().select(0);
    d.chordTap("left_alt", "r");  // row 0: points 0..3
    REQUIRE(d.editor.gestures().scaleWeights(3.0));
    for (int i = 0; i < 4; ++i) REQUIRE(d.editor.net().weight(i) == 3.0f);
    REQUIRE(d.editor.gestures().setPointWeight(9, 0.25));
    REQUIRE(d.editor.net().weight(9) == 0.25f);
    REQUIRE(d.editor.document().history().undoCount() == 2);

    const ControlNet before = d.editor.net();
    // 3 x 4000 / 0.25 = 48000: past the spread of 1e4.
    CHECK_FALSE(d.editor.gestures().scaleWeights(4000.0));
    CHECK(said.any("weight refused"));
    CHECK(said.any("a ratio of 4.8e+04: at most 10000"));
    CHECK_FALSE(d.editor.gestures().scaleWeights(0.0));
    CHECK_FALSE(d.editor.gestures().scaleWeights(-2.0));
    CHECK_FALSE(d.editor.gestures().setPointWeight(9, 0.0));
    CHECK_FALSE(d.editor.gestures().setPointWeight(9, std::nan("")));
    CHECK(said.any("weight 0 refused: a weight must be a finite number above 0"));
    REQUIRE(d.editor.net() == before);
    REQUIRE(d.editor.document().history().undoCount() == 2);

    // Held past the spread: it stops at the last weights the rule takes, said once.
    said.lines.clear();
    d.editor.selector().select(9);
    d.snap.keyboard.press(key("left_shift"));
    d.step();
    d.hold("e", 12.0);  // 0.25 / 2^12 against the row's 3 would be a spread of 49152: it stops near 1e4
    d.snap.keyboard.press(key("left_shift"), false);
    d.step();
    const float w = d.editor.net().weight(9);
    CHECK(3.0 / double(w) <= ControlNet::maxWeightSpread);
    CHECK(3.0 / double(w) > 0.98 * ControlNet::maxWeightSpread);  // within one update's factor, 2^(1/64)
    CHECK(std::count_if(said.lines.begin(), said.lines.end(),
                        [](const std::string& l) { return l.find("weight refused") == 0; }) == 1);
    REQUIRE(d.editor.document().history().undoCount() == 3);
}

TEST_CASE("nurbs editor: select more, less, row and column stop at open boundaries") {
    EditorDriver d(preset("sheet"));  // 6 x 6, clamped both ways
    const ControlNet& net = d.editor.net();
    REQUIRE(net.rows() == 6);
    REQUIRE(net.cols() == 6);
    d.editor.selector().select(0);  // a corner
    d.editor.selector().change(SelectionCommand::more);
    CHECK(selected(d.editor) == std::set<int>{0, 1, 6});  // no wrap to row 5 or col 5
    d.editor.selector().select(5);  // the corner at row 0, col 5
    d.editor.selector().change(SelectionCommand::more);
    CHECK(selected(d.editor) == std::set<int>{4, 5, 11});
    d.editor.selector().select(14);  // row 2, col 2: inside, four neighbours
    d.editor.selector().change(SelectionCommand::more);
    CHECK(selected(d.editor) == std::set<int>{8, 13, 14, 15, 20});
    d.editor.selector().change(SelectionCommand::less);
    CHECK(selected(d.editor) == std::set<int>{14});
    d.editor.selector().select(8);
    d.editor.selector().change(SelectionCommand::row);
    CHECK(selected(d.editor) == std::set<int>{6, 7, 8, 9, 10, 11});
    d.editor.selector().select(8);
    d.editor.selector().change(SelectionCommand::column);
    CHECK(selected(d.editor) == std::set<int>{2, 8, 14, 20, 26, 32});

    // The tube: periodic in u (around), clamped in v (along): wraps one way only.
    EditorDriver t(preset("tube"));
    const ControlNet& tube = t.editor.net();
    REQUIRE(tube.uDirection().closure == Closure::periodic);
    REQUIRE(tube.vDirection().closure == Closure::clamped);
    const int cols = tube.cols(), last = tube.rows() - 1;
    t.editor.selector().select(0);
    t.editor.selector().change(SelectionCommand::more);
    CHECK(selected(t.editor) == std::set<int>{0, 1, cols, last * cols});
}

TEST_CASE("nurbs editor: symmetric editing is refused, in one line, on nets without the symmetry") {
    for (const char* name : {"sheet", "tube", "torus", "crease"}) {
        RefusalLog said;
        EditorDriver d(preset(name), EditorDriver::defaultSettings(), said.log);
        INFO(name);
        d.tap("m");
        CHECK_FALSE(d.editor.gestures().symmetric());
        REQUIRE(said.lines.size() == 1);
        CHECK_THAT(said.lines[0], Catch::StartsWith("symmetric editing refused: "));
    }
    // The seed's layout with weights that are not symmetric: every point its own weight.
    ControlNet lopsided = ControlNet::defaultDonut();
    for (int i = 0; i < 16; ++i) lopsided.setWeight(i, 1.0f + 0.1f * float(i));
    EditorDriver d(lopsided);
    d.tap("m");
    CHECK_FALSE(d.editor.gestures().symmetric());
    CHECK_THAT(d.editor.status(), Catch::StartsWith("symmetric editing refused: "));
    CHECK_THAT(d.editor.status(), Catch::Contains("weights are not symmetric"));
    // One heavier point: only the maps that fix it are kept (its orbit has 8
    // points of the 16, so 16 / 8 = 2 maps: the identity and one mirror).
    ControlNet onePoint = ControlNet::defaultDonut();
    onePoint.setWeight(0, 2.0f);
    EditorDriver o(onePoint);
    o.tap("m");
    REQUIRE(o.editor.gestures().symmetric());
    REQUIRE(o.editor.gestures().symmetry()->maps().size() == 2);
    for (const SymmetryMap& map : o.editor.gestures().symmetry()->maps()) CHECK(map.imageOf[0] == 0);
    // Symmetric weights keep the symmetry, and a weight edit keeps it too.
    EditorDriver s;
    s.tap("m");
    REQUIRE(s.editor.gestures().symmetric());
    s.editor.selector().select(0);
    REQUIRE(s.editor.gestures().scaleWeights(2.0));
    const NetSymmetry& symmetry = *s.editor.gestures().symmetry();
    for (int image : symmetry.imagesOf(0)) CHECK(s.editor.net().weight(image) == 2.0f);
    REQUIRE(symmetry.imagesOf(0).size() > 1);
    REQUIRE(NetSymmetry(s.editor.net()).maps().size() == symmetry.maps().size());
    // Symmetry on, then a net without it: turned off with the reason.
    const auto dir = donut::test::scratchDir("editor_nurbs_symmetry");
    saveNet((dir / "sheet.json").string(), preset("sheet"));
    REQUIRE(s.editor.load((dir / "sheet.json").string()));
    CHECK_FALSE(s.editor.gestures().symmetric());
}

TEST_CASE("nurbs editor: refine all halves every span of any net, the surface and the selection kept") {
    EditorDriver d(preset("sheet"));  // u knots 0 1 3 4, v knots 0 2 3 5
    // Row 0, col 5: a corner, which every insertion keeps (a clamped end is
    // interpolated), so its copy is known by hand: row 0, the last column.
    d.editor.selector().select(5);
    const glm::vec3 at = d.editor.net().point(5);
    d.tap("f5");
    REQUIRE(d.editor.net().rows() == 9);  // 6 points, 3 spans: 3 knots more
    CHECK(d.editor.net().uDirection().knots == std::vector<double>{0, 0.5, 1, 2, 3, 3.5, 4});
    REQUIRE(d.editor.lastRefinementDifference());
    CHECK(*d.editor.lastRefinementDifference() < 1e-6);
    REQUIRE(d.editor.selection().count() == 1);
    CHECK(d.editor.selection().active() == 5);
    d.tap("f6");
    REQUIRE(d.editor.net().cols() == 9);
    CHECK(d.editor.net().vDirection().knots == std::vector<double>{0, 1, 2, 2.5, 3, 4, 5});
    CHECK(d.editor.selection().active() == 8);
    CHECK(d.editor.net().point(8) == at);
    // Every point of the last row and column selected stays on the new last row and column.
    d.editor.selector().select(8 * 9);  // row 8, col 0
    d.editor.selector().change(SelectionCommand::row);
    d.tap("f5");
    REQUIRE(d.editor.net().rows() == 9 + 6);
    for (int p : d.editor.selection().points()) CHECK(p / 9 == 14);
    CHECK(d.editor.selection().count() == 9);
    d.editor.undo();
    d.editor.undo();
    d.editor.undo();
    REQUIRE(d.editor.net() == preset("sheet"));
}

TEST_CASE("nurbs editor: F7 inserts a u knot mid-span of the active point, F8 a v knot") {
    EditorDriver d(preset("sheet"));
    d.editor.selector().select(2 * 6 + 1);  // row 2, col 1
    // No pointer on the surface: row 2's Greville abscissa (t_0 + t_1 + t_2) / 3
    // = (0 + 1 + 3) / 3 lies in span [1, 3]: the knot goes in at 2.
    d.snap.mouse.position = {1.0f, 1.0f};  // a corner of the view, off the sheet
    d.tap("f7");
    REQUIRE(d.editor.net().rows() == 7);
    CHECK(d.editor.net().uDirection().knots == std::vector<double>{0, 1, 2, 3, 4});
    CHECK(*d.editor.lastRefinementDifference() < 1e-6);
    // Col 1's abscissa (0 + 0 + 2) / 3 lies in span [0, 2]: at 1.
    d.tap("f8");
    REQUIRE(d.editor.net().cols() == 7);
    CHECK(d.editor.net().vDirection().knots == std::vector<double>{0, 1, 2, 3, 5});
    REQUIRE(d.editor.document().history().undoCount() == 2);
}

TEST_CASE("nurbs editor: F7 with the pointer on the surface inserts at the parameter under it") {
    EditorDriver d(preset("tube"));
    const ControlNet tube = d.editor.net();
    d.editor.view().frame();
    // A point of the tube facing the camera (on +x), at known parameters.
    const NetBases bases(tube);
    std::optional<std::pair<PatchId, glm::dvec2>> best;
    double bestX = -1e30;
    for (int r = 0; r < tube.patchRows(); ++r)
        for (int c = 0; c < tube.patchCols(); ++c) {
            const glm::dvec3 p = evaluateNurbs(tube, bases, {r, c}, 0.3, 0.6).position;
            if (p.x > bestX) bestX = p.x, best = {{PatchId{r, c}, glm::dvec2(0.3, 0.6)}};
        }
    const auto [patch, local] = *best;
    const glm::vec3 world(evaluateNurbs(tube, bases, patch, local.x, local.y).position);
    const auto pixel = projectToScreen(d.editor.view().camera(), d.editor.view().viewport(), world);
    REQUIRE(pixel);
    d.mouseTo(pixel->pixel);
    d.tap("f7");
    REQUIRE(d.editor.net().rows() == tube.rows() + 1);
    // The new knot is the u parameter of that point: the breakpoints of the
    // span it lies in, a third of the way (local 0.3), to picking's accuracy
    // (a pixel is about 0.01 of the 2-unit radius here).
    const std::vector<double> t = breakpoints(tube.uDirection(), tube.rows());
    const int span = tube.patchRowSpan(patch.row);
    const double expected = t[std::size_t(span)] + 0.3 * (t[std::size_t(span + 1)] - t[std::size_t(span)]);
    const std::vector<double> after = breakpoints(d.editor.net().uDirection(), d.editor.net().rows());
    std::vector<double> added;
    std::set_difference(after.begin(), after.end(), t.begin(), t.end(), std::back_inserter(added));
    REQUIRE(added.size() == 1);
    CHECK(std::abs(added[0] - expected) < 0.02 * (t[std::size_t(span + 1)] - t[std::size_t(span)]));
    CHECK(*d.editor.lastRefinementDifference() < 1e-6);
}

TEST_CASE("nurbs editor: a knot insertion or refinement past the largest net is refused in one line") {
    RefusalLog said;
    EditorDriver d(tallSheet(ControlNet::maxSize), EditorDriver::defaultSettings(), said.log);
    d.editor.selector().select(40);
    const ControlNet before = d.editor.net();
    d.tap("f7");
    d.tap("f5");
    REQUIRE(d.editor.net() == before);
    REQUIRE(d.editor.document().history().undoCount() == 0);
    CHECK(said.any("insert knot in u refused: a knot would make 257 points that way, past the largest net size, 256"));
    CHECK(said.any("refine refused: refining the rows would make 256 + 253"));
    // Columns still go.
    d.tap("f8");
    CHECK(d.editor.net().cols() == 5);
    // Nothing selected and no surface under the pointer: said, nothing changes.
    d.editor.selector().select(std::nullopt);
    d.snap.mouse.position = {1.0f, 1.0f};
    said.lines.clear();
    d.tap("f8");
    CHECK(d.editor.net().cols() == 5);
    CHECK(said.any("insert knot in v: point at the surface or pick a point first"));
}


TEST_CASE("nurbs editor: proportional editing along the net does not cross the open ends of a clamped direction") {
    // 8 rows on 330 degrees of a circle of radius 4, clamped: the two end rows
    // (column 0 at radius 4.5) are 2 * 4.5 sin 15 = 2.33 apart in space but 7
    // edges apart along the net (each 2 * 4.5 sin(330 / 14) = 3.6); 4 columns a
    // small periodic circle around each row.
    std::vector<glm::vec3> points;
    for (int r = 0; r < 8; ++r) {
        const double a = glm::radians(330.0 * r / 7.0);
        for (int c = 0; c < 4; ++c) {
            const double b = glm::radians(90.0 * c), radius = 4.0 + 0.5 * std::cos(b);
            points.emplace_back(float(radius * std::cos(a)), float(radius * std::sin(a)), float(0.5 * std::sin(b)));
        }
    }
    const ControlNet arc(8, 4, std::move(points), {Closure::clamped, {}}, {Closure::periodic, {}});
    REQUIRE(glm::length(arc.point(0) - arc.point(7 * 4)) < 2.4f);
    EditorDriver d(arc);
    ProportionalSettings soft;
    soft.on = true;
    soft.radius = 3.0;  // would reach row 7 through the gap (2.33); along the net row 1 is already 3.6 away
    soft.distance = ProportionalDistance::net;
    d.editor.gestures().setProportional(soft);
    d.editor.selector().select(0);
    for (const WeightedPoint& w : d.editor.gestures().softWeights()) {
        INFO("point " << w.point);
        CHECK(w.point / 4 != 7);
    }
    REQUIRE(d.editor.gestures().transformSelection(TransformKind::move, {0.0f, 0.0f, 1.0f}, 0.0));
    for (int c = 0; c < 4; ++c) CHECK(d.editor.net().point(7 * 4 + c) == arc.point(7 * 4 + c));
}
