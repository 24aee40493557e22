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

TEST_CASE("window layout: the HUD stays inside the view, off the panel, however small the window") {
    using donut::editor::HudDock;
    using donut::editor::placeHud;
    for (float scale : {1.0f, 2.0f}) {
        for (int width : {3840, 1280, 640, 400, 320}) {
            for (int height : {2160, 720, 300, 240}) {
                INFO(width << " x " << height << " at " << scale << " pixels per unit");
                const auto layout = layoutWindow(int(width * scale), int(height * scale), scale, true);
                const auto hud = placeHud(layout.view, scale);
                if (!hud.shown()) {
                    // Only where its lines would no longer fit a few words.
                    CHECK(float(layout.view.width) / scale < HudDock::minimumUnits + 2.0f * HudDock::marginUnits);
                    continue;
                }
                const float left = hud.right - hud.maxWidth;
                CHECK(left >= float(layout.view.x) / scale + HudDock::marginUnits);  // the panel ends at view.x
                CHECK(hud.right <= float(layout.view.x + layout.view.width) / scale - HudDock::marginUnits);
                CHECK(hud.top + hud.maxHeight <= float(layout.view.height) / scale - HudDock::marginUnits);
                CHECK(hud.maxWidth <= HudDock::preferredUnits);
            }
        }
    }
    // A wide view: the HUD's usual 380 units, 10 from the view's top right corner.
    const auto wide = placeHud(layoutWindow(1280, 720, 1.0f, true).view, 1.0f);
    CHECK(wide.right == 1270.0f);
    CHECK(wide.top == 10.0f);
    CHECK(wide.maxWidth == 380.0f);
    // 400 x 300: the panel takes 160 pixels, the HUD the 220 left of the view's 240.
    CHECK(placeHud(layoutWindow(400, 300, 1.0f, true).view, 1.0f).maxWidth == 220.0f);
    CHECK_FALSE(placeHud(layoutWindow(250, 300, 1.0f, true).view, 1.0f).shown());
}
