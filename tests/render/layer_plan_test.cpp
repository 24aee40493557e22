// Which windows of the cached UI layer are rendered again (render/layer_plan.h).
#include "render/layer_plan.h"

#include <catch2/catch.hpp>

#include <random>
#include <vector>

using namespace donut;

namespace {

const PixelBox panel{0, 0, 340, 720};
const PixelBox hud{980, 10, 290, 150};

// Pixel by pixel, on a small canvas: whether (x, y) lies in the box.
bool inside(const PixelBox& b, int x, int y) { return x >= b.x && x < b.x + b.width && y >= b.y && y < b.y + b.height; }

}  // namespace

TEST_CASE("layer plan: an empty layer, or windows that came or went, render everything") {
    CHECK(planLayerRedraw({}, {{1, panel}}).everything);
    CHECK(planLayerRedraw({{1, panel}}, {{1, panel}, {2, hud}}).everything);     // a window opened
    CHECK(planLayerRedraw({{1, panel}, {2, hud}}, {{1, panel}}).everything);     // one closed
}

TEST_CASE("layer plan: nothing changed, nothing is rendered") {
    const std::vector<LayerWindow> windows{{1, panel}, {2, hud}};
    const LayerPlan plan = planLayerRedraw(windows, windows);
    CHECK(plan.nothing());
    CHECK(plan.clear.empty());
}

TEST_CASE("layer plan: the HUD changed beside the panel: only the HUD, over both of its boxes") {
    const PixelBox wider{950, 10, 320, 170};  // its text grew: the window grew to the left and down
    const LayerPlan plan = planLayerRedraw({{1, panel}, {2, hud}}, {{1, panel}, {3, wider}});
    REQUIRE_FALSE(plan.everything);
    CHECK(plan.windows == std::vector<int>{1});
    REQUIRE(plan.clear.size() == 1);
    CHECK(plan.clear[0] == PixelBox{950, 10, 320, 170});
    // Shrunk back: the area it covered before is cleared too.
    const LayerPlan back = planLayerRedraw({{1, panel}, {3, wider}}, {{1, panel}, {2, hud}});
    CHECK(back.windows == std::vector<int>{1});
    CHECK(back.clear[0] == PixelBox{950, 10, 320, 170});
}

TEST_CASE("layer plan: a window that moved with the same content is rendered again where it went") {
    const PixelBox moved{900, 40, 290, 150};
    const LayerPlan plan = planLayerRedraw({{1, panel}, {2, hud}}, {{1, panel}, {2, moved}});
    CHECK(plan.windows == std::vector<int>{1});
    CHECK(plan.clear[0] == PixelBox{900, 10, 370, 180});
}

TEST_CASE("layer plan: a change over a window that stayed the same renders everything (their order)") {
    const PixelBox popup{200, 100, 300, 200};  // a combo's list, over the panel's right edge
    CHECK(planLayerRedraw({{1, panel}, {2, popup}}, {{1, panel}, {3, popup}}).everything);
    // Both changed: both are rendered, in order, with no need for everything.
    const LayerPlan both = planLayerRedraw({{1, panel}, {2, popup}}, {{4, panel}, {3, popup}});
    REQUIRE_FALSE(both.everything);
    CHECK(both.windows == std::vector<int>{0, 1});
}

TEST_CASE("layer plan: boxes overlap, bound and subtract as sets of pixels") {
    std::mt19937 random(7);
    std::uniform_int_distribution<int> position(-3, 20), size(0, 12);
    for (int trial = 0; trial < 500; ++trial) {
        const PixelBox a{position(random), position(random), size(random), size(random)};
        const PixelBox b{position(random), position(random), size(random), size(random)};
        INFO(trial);
        const std::vector<PixelBox> parts = subtract(a, b);
        const PixelBox both = intersection(a, b), bound = boundingBox(a, b);
        bool anyShared = false;
        for (int y = -5; y < 40; ++y)
            for (int x = -5; x < 40; ++x) {
                const bool inA = inside(a, x, y), inB = inside(b, x, y);
                anyShared = anyShared || (inA && inB);
                int covering = 0;
                for (const PixelBox& part : parts) covering += inside(part, x, y) ? 1 : 0;
                CHECK(covering == (inA && !inB ? 1 : 0));  // a less b, each pixel once
                CHECK(inside(both, x, y) == (inA && inB));
                if (inA || inB) CHECK(inside(bound, x, y));
            }
        CHECK(overlaps(a, b) == anyShared);
        for (const PixelBox& part : parts) CHECK_FALSE(part.empty());
        CHECK(parts.size() <= 4);
    }
}

TEST_CASE("layer plan: the cover blends each pixel of the windows outside the opaque box once") {
    std::mt19937 random(11);
    std::uniform_int_distribution<int> position(-3, 20), size(0, 12), count(0, 4);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<PixelBox> boxes(std::size_t(count(random)));
        for (PixelBox& b : boxes) b = {position(random), position(random), size(random), size(random)};
        const PixelBox hole{position(random), position(random), size(random), size(random)};
        INFO(trial);
        const std::vector<PixelBox> cover = coverOnce(boxes, hole);
        for (int y = -5; y < 40; ++y)
            for (int x = -5; x < 40; ++x) {
                bool inAny = false;
                for (const PixelBox& b : boxes) inAny = inAny || inside(b, x, y);
                int covering = 0;
                for (const PixelBox& part : cover) covering += inside(part, x, y) ? 1 : 0;
                REQUIRE(covering == (inAny && !inside(hole, x, y) ? 1 : 0));
            }
    }
    // A tooltip over the HUD: their overlap once, the panel's box not at all.
    const std::vector<PixelBox> hudAndTooltip{hud, {900, 100, 200, 40}};
    int area = 0;
    for (const PixelBox& part : coverOnce(hudAndTooltip, panel)) area += part.width * part.height;
    CHECK(area == 290 * 150 + 200 * 40 - 120 * 40);  // the overlap: x 980 .. 1100, y 100 .. 140
}

TEST_CASE("layer plan: a change inside the view leaves the panel on screen, one reaching past it does not") {
    const PixelBox view{340, 0, 940, 720};
    const std::vector<LayerWindow> before{{1, panel}, {2, hud}};
    // The HUD's numbers changed: all of it is inside the view.
    CHECK_FALSE(changesOutside(planLayerRedraw(before, {{1, panel}, {3, hud}}), view));
    // The panel changed.
    CHECK(changesOutside(planLayerRedraw(before, {{4, panel}, {2, hud}}), view));
    // The HUD grew one pixel into the panel's columns.
    CHECK(changesOutside(planLayerRedraw(before, {{1, panel}, {3, PixelBox{339, 10, 300, 150}}}), view));
    // A tooltip came: everything is rendered, anything may have changed.
    CHECK(changesOutside(planLayerRedraw(before, {{1, panel}, {2, hud}, {5, PixelBox{400, 300, 80, 20}}}), view));
    // Nothing changed.
    CHECK_FALSE(changesOutside(planLayerRedraw(before, before), view));
}
