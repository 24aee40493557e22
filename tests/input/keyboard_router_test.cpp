// KeyboardRouter: who gets each key between the editor and the panel.
#include "input/keyboard_router.h"

#include <catch2/catch.hpp>

using namespace donut::input;
using Owner = KeyboardRouter::Owner;
using Route = KeyboardRouter::Route;
using Action = KeyboardRouter::Action;

namespace {
constexpr int kTab = 258, kUp = 265, kA = 65, kEnter = 257;
}

TEST_CASE("keyboard router: the editor has every key until the panel edits a field", "[input][router]") {
    KeyboardRouter router;
    CHECK(router.owner() == Owner::editor);
    CHECK(router.route(kTab, Action::press) == Route::editor);
    CHECK(router.route(kTab, Action::repeat) == Route::dropped);  // OS auto-repeat never presses again
    CHECK(router.route(kTab, Action::release) == Route::editor);
    CHECK(router.route(kA, Action::release) == Route::dropped);  // never went down here
}

TEST_CASE("keyboard router: a hand-over releases what the old side holds and nobody gets it after", "[input][router]") {
    KeyboardRouter router;
    REQUIRE(router.route(kUp, Action::press) == Route::editor);
    // A click in a text field while Up is held.
    CHECK(router.handOver(Owner::panel) == std::vector<int>{kUp});
    CHECK(router.handOver(Owner::panel).empty());  // no change, nothing to release
    CHECK(router.route(kUp, Action::repeat) == Route::dropped);
    CHECK(router.route(kUp, Action::release) == Route::dropped);  // the editor saw it released already
    CHECK(router.route(kA, Action::press) == Route::panel);
    CHECK(router.route(kA, Action::repeat) == Route::panel);  // a held key repeats in the field
    router.panelFrameStarted();
    // Enter ends the editing: the editor gets the keyboard back, the panel lets go of A.
    CHECK(router.route(kEnter, Action::press) == Route::panel);
    CHECK(router.handOver(Owner::editor) == std::vector<int>{kA, kEnter});  // in key order
    CHECK(router.route(kEnter, Action::release) == Route::dropped);
    CHECK(router.route(kA, Action::release) == Route::dropped);
    CHECK(router.route(kTab, Action::press) == Route::editor);
}

TEST_CASE("keyboard router: a panel key released before the panel's next frame is held back until then", "[input][router]") {
    KeyboardRouter router;
    router.handOver(Owner::panel);
    CHECK(router.route(kEnter, Action::press) == Route::panel);
    CHECK(router.route(kEnter, Action::release) == Route::heldBack);
    CHECK(router.panelFrameStarted() == std::vector<int>{kEnter});
    CHECK(router.panelFrameStarted().empty());
    // Seen down by a frame: its release goes through at once.
    CHECK(router.route(kA, Action::press) == Route::panel);
    router.panelFrameStarted();
    CHECK(router.route(kA, Action::release) == Route::panel);
}
