// The docked panel and the view beside it (editor/core/window_layout.h).
#include "editor/core/window_layout.h"

#include <catch2/catch.hpp>

using donut::editor::layoutWindow;
using donut::editor::PanelDock;
using donut::editor::PixelBox;

TEST_CASE("window layout: the panel docks at the left, the full height, and the view is the rest") {
    const auto layout = layoutWindow(1280, 720, 1.0f, true);
    CHECK(layout.panel == PixelBox{0, 0, 340, 720});
    CHECK(layout.view == PixelBox{340, 0, 940, 720});
    // A HiDPI window: twice the pixels per UI unit, twice the panel's pixels.
    CHECK(layoutWindow(2560, 1440, 2.0f, true).panel == PixelBox{0, 0, 680, 1440});
}

TEST_CASE("window layout: a narrow window keeps most of its width for the view") {
    for (int width : {900, 600, 320, 7, 1}) {
        INFO(width);
        const auto layout = layoutWindow(width, 600, 1.0f, true);
        CHECK(layout.panel.width + layout.view.width == width);
        CHECK(layout.view.x == layout.panel.width);
        CHECK(float(layout.panel.width) <= PanelDock::maxWidthFraction * float(width));
        CHECK(layout.view.width >= 1);
    }
}

TEST_CASE("window layout: hidden, or a minimised window, and the view is the whole window") {
    CHECK(layoutWindow(900, 600, 1.0f, false).view == PixelBox{0, 0, 900, 600});
    CHECK(layoutWindow(900, 600, 1.0f, false).panel.empty());
    CHECK(layoutWindow(0, 0, 1.0f, true).view.empty());
    CHECK(layoutWindow(0, 0, 1.0f, true).panel.empty());
}
