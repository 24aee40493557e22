// Which part of the window a frame presents (render/window_present.h).
#include "render/window_present.h"

#include <catch2/catch.hpp>

using namespace donut;

namespace {

// One frame as the session runs it: whether it presented whole, and
// whether it had the panel copied into it.
struct Frame {
    bool whole = false;
    bool panelCopied = false;
};
Frame frame(WindowPresent& present, bool layerChangedOutsideView = false, bool readBack = false) {
    const bool panelCopied = present.needsPanel(readBack) || layerChangedOutsideView;
    const bool whole = present.presentsWhole(layerChangedOutsideView);
    present.presented(whole);
    return {whole, panelCopied};
}

}  // namespace

TEST_CASE("window present: the first two frames are whole, then frames present the view alone") {
    WindowPresent present(true);
    CHECK(frame(present).whole);
    CHECK(frame(present).whole);
    const Frame third = frame(present);
    CHECK_FALSE(third.whole);
    CHECK_FALSE(third.panelCopied);
    CHECK_FALSE(frame(present).whole);
}

TEST_CASE("window present: a change outside the view makes one frame whole, a resize or an uncovered window two") {
    WindowPresent present(true);
    frame(present);
    frame(present);
    const Frame changed = frame(present, true);  // the panel changed
    CHECK(changed.whole);
    CHECK(changed.panelCopied);
    CHECK_FALSE(frame(present).whole);
    // Resized, uncovered, or the panel shown or hidden. The first frame after a
    // resize may be drawn at the old size (llvmpipe's GLX): a second one is whole too.
    present.invalidate();
    CHECK(present.needsPanel(false));
    CHECK(frame(present).whole);
    CHECK(frame(present).whole);
    CHECK_FALSE(frame(present).whole);
    // Invalidated again after one of them: two from then.
    present.invalidate();
    CHECK(frame(present).whole);
    present.invalidate();
    CHECK(frame(present).whole);
    CHECK(frame(present).whole);
    CHECK_FALSE(frame(present).whole);
}

TEST_CASE("window present: a frame read back has the panel in it, and presents as any other") {
    WindowPresent present(true);
    frame(present);
    frame(present);
    const Frame shot = frame(present, false, true);
    CHECK(shot.panelCopied);
    CHECK_FALSE(shot.whole);  // the screen shows that panel already
    present.invalidate();
    CHECK(frame(present, false, true).whole);
}

TEST_CASE("window present: where a region cannot be presented every frame is whole, with its panel") {
    WindowPresent present(false);
    for (int i = 0; i < 3; ++i) {
        const Frame f = frame(present);
        CHECK(f.whole);
        CHECK(f.panelCopied);
    }
}
