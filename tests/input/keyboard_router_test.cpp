// KeyboardRouter: who gets each key between the editor and the panel.
#include "input/keyboard_router.h"

#include <catch2/catch.hpp>

using namespace donut::input;
using Owner = KeyboardRouter::Owner;
using Route = KeyboardRouter::Route;
using ToPanel = KeyboardRouter::ToPanel;
using Action = KeyboardRouter::Action;

namespace {
constexpr int kTab = 258, kUp = 265, kA = 65, kEnter = 257, kCtrl = 341;
const Route editorOnly{true, ToPanel::no}, panelNow{false, ToPanel::now}, nobody{false, ToPanel::no};
}  // namespace

TEST_CASE("keyboard router: the editor has every key until the panel edits a field", "[input][router]") {
    KeyboardRouter router({kCtrl});
    CHECK(router.owner() == Owner::editor);
    CHECK(router.route(kTab, Action::press) == editorOnly);
    CHECK(router.route(kTab, Action::repeat) == nobody);  // OS auto-repeat never presses again
    CHECK(router.route(kTab, Action::press) == nobody);   // nor a second press without a release
    CHECK(router.route(kTab, Action::release) == editorOnly);
    CHECK(router.route(kA, Action::release) == nobody);  // never went down here
}

TEST_CASE("keyboard router: a hand-over releases what the old side holds and nobody gets it after", "[input][router]") {
    KeyboardRouter router({kCtrl});
    REQUIRE(router.route(kUp, Action::press) == editorOnly);
    // A click in a text field while Up is held.
    CHECK(router.handOver(Owner::panel) == std::vector<int>{kUp});
    CHECK(router.handOver(Owner::panel).empty());  // no change, nothing to release
    CHECK(router.route(kUp, Action::repeat) == nobody);
    CHECK(router.route(kUp, Action::release) == nobody);  // the editor saw it released already
    CHECK(router.route(kA, Action::press) == panelNow);
    CHECK(router.route(kA, Action::repeat) == panelNow);  // a held key repeats in the field
    router.panelFrameDone();
    // Enter ends the editing: the editor gets the keyboard back, the panel lets go of A.
    CHECK(router.route(kEnter, Action::press) == panelNow);
    CHECK(router.handOver(Owner::editor) == std::vector<int>{kA, kEnter});  // in key order
    CHECK(router.route(kEnter, Action::release) == nobody);
    CHECK(router.route(kA, Action::release) == nobody);
    CHECK(router.route(kTab, Action::press) == editorOnly);
}

TEST_CASE("keyboard router: modifiers reach the panel too - for its clicks - and are never stuck", "[input][router]") {
    KeyboardRouter router({kCtrl});
    // Ctrl held over a slider: the editor and the panel see it.
    CHECK(router.route(kCtrl, Action::press) == Route{true, ToPanel::now});
    router.panelFrameDone();
    // The ctrl+click starts a text field: the editor lets go of Ctrl, the panel keeps it.
    CHECK(router.handOver(Owner::panel) == std::vector<int>{kCtrl});
    CHECK(router.route(kCtrl, Action::release) == panelNow);
    // Pressed while the panel edits: the panel's; given back with the keyboard.
    CHECK(router.route(kCtrl, Action::press) == panelNow);
    router.panelFrameDone();
    CHECK(router.handOver(Owner::editor).empty());  // a shared key stays down on the panel
    CHECK(router.route(kCtrl, Action::release) == panelNow);
    CHECK(router.route(kCtrl, Action::press) == Route{true, ToPanel::now});
}

TEST_CASE("keyboard router: a panel key released before the panel's next frame is held back until then", "[input][router]") {
    KeyboardRouter router({kCtrl});
    router.handOver(Owner::panel);
    CHECK(router.route(kEnter, Action::press) == panelNow);
    CHECK(router.route(kEnter, Action::release) == Route{false, ToPanel::heldBack});
    CHECK(router.panelFrameDone() == std::vector<int>{kEnter});
    CHECK(router.panelFrameDone().empty());
    // Seen down by a frame: its release goes through at once.
    CHECK(router.route(kA, Action::press) == panelNow);
    router.panelFrameDone();
    CHECK(router.route(kA, Action::release) == panelNow);
    // A fast ctrl+click for the editor's owner: the panel's Ctrl release waits for its frame.
    router.handOver(Owner::editor);
    CHECK(router.route(kCtrl, Action::press) == Route{true, ToPanel::now});
    CHECK(router.route(kCtrl, Action::release) == Route{true, ToPanel::heldBack});
    CHECK(router.panelFrameDone() == std::vector<int>{kCtrl});
}

TEST_CASE("keyboard router: Ctrl let go right after a click stays down for the panel's frame", "[input][router]") {
    KeyboardRouter router({kCtrl});
    CHECK(router.route(kCtrl, Action::press) == Route{true, ToPanel::now});
    router.panelFrameDone();  // the panel saw Ctrl down
    router.panelClicked();    // a click in the same batch as the release
    CHECK(router.route(kCtrl, Action::release) == Route{true, ToPanel::heldBack});
    CHECK(router.panelFrameDone() == std::vector<int>{kCtrl});
    // No click pending: a seen key goes up at once.
    CHECK(router.route(kCtrl, Action::press) == Route{true, ToPanel::now});
    router.panelFrameDone();
    CHECK(router.route(kCtrl, Action::release) == Route{true, ToPanel::now});
}

TEST_CASE("keyboard router: Ctrl seen by a frame, then A, then Ctrl let go: Ctrl stays down until a frame sees Ctrl+A",
          "[input][router]") {
    // xdotool's ctrl+a in a panel field (ctrl down, a down, ctrl up, a up)
    // with a frame between the two presses: the panel must still see both
    // down in one frame, or its select-all is a plain A.
    KeyboardRouter router({kCtrl});
    router.handOver(Owner::panel);
    CHECK(router.route(kCtrl, Action::press) == panelNow);
    router.panelFrameDone();  // the panel saw Ctrl down
    CHECK(router.route(kA, Action::press) == panelNow);
    CHECK(router.route(kCtrl, Action::release) == Route{false, ToPanel::heldBack});
    CHECK(router.route(kA, Action::release) == Route{false, ToPanel::heldBack});
    CHECK(router.panelFrameDone() == std::vector<int>{kCtrl, kA});  // in the order they went up
    // Every press seen: releases go through at once.
    CHECK(router.route(kCtrl, Action::press) == panelNow);
    router.panelFrameDone();
    CHECK(router.route(kCtrl, Action::release) == panelNow);
}
