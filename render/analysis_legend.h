#pragma once
// The colour legend of the colour-mapped analysis modes (docs/analysis.md):
// a vertical bar of the colour map with its range, a few values and the
// units, drawn into a picture on the CPU (`donut render`'s PNG) with a tiny
// built-in 5 x 7 bitmap font. The layout (legendLayout) is plain data, for
// the editor's HUD to draw its own way later. Pure: no GL.
#include "engine/io/image.h"
#include "engine/scene/scene_style.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace donut {

struct LegendTick {
    double value = 0.0;
    std::string label;  // "{:.3g}"
};

struct LegendLayout {
    std::string title;  // "K [1/L^2]", "draft [deg]"
    std::vector<LegendTick> ticks;  // from high (top) to low (bottom)
};

// The title and five evenly spaced values from the range's high to its low.
LegendLayout legendLayout(SurfaceShading mode, AnalysisRange range);

// Where the legend lies in a picture of width x height (right margin, centred).
struct LegendBox {
    int x = 0, y = 0, width = 0, height = 0;  // the whole panel
    int barX = 0, barTop = 0, barWidth = 0, barHeight = 0;  // the colour bar: high at the top row, low at the bottom
    int scale = 1;  // font pixels per glyph pixel
};
LegendBox legendBox(int width, int height);

// Draws the legend of `mode` over `range` into `image` (a dark, translucent
// panel, the bar, the ticks' labels, the title): nothing outside legendBox.
// Nothing for a mode that is not colour-mapped or a picture under 64 x 64.
void drawAnalysisLegend(Image& image, SurfaceShading mode, AnalysisRange range);

// The 5 x 7 glyph of a character the legend uses (rows top-down, bit 4 the
// left column); a blank one for any other character.
std::array<std::uint8_t, 7> legendGlyph(char c);

}  // namespace donut
