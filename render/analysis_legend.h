#pragma once
// The colour legend of the colour-mapped analysis modes (docs/analysis.md):
// a vertical bar of the colour map with its range, a few values and the
// units, with a tiny built-in 5 x 7 bitmap font. One painter
// (paintAnalysisLegend) draws it for both: into `donut render`'s PNG on the
// CPU (drawAnalysisLegend) and over the editor's view (ImGui rectangles,
// editor/app/editor_panel.cpp), through a LegendCanvas that fills
// rectangles. Pure: no GL.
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

// The same box `dx`, `dy` pixels further right and down.
LegendBox movedLegendBox(LegendBox box, int dx, int dy);

// What the legend is painted with: filled rectangles (the panel, each row of
// the bar, the tick marks, each pixel of the font), in the box's pixels.
class LegendCanvas {
public:
    virtual ~LegendCanvas() = default;
    virtual void fill(int x, int y, int width, int height, glm::vec3 colour, float opacity) = 0;
};
// Paints the legend of `mode` over `range` into `box` (a colour-mapped mode).
void paintAnalysisLegend(LegendCanvas& canvas, const LegendBox& box, SurfaceShading mode, AnalysisRange range);

// Draws the legend of `mode` over `range` into `image` (a dark, translucent
// panel, the bar, the ticks' labels, the title): nothing outside legendBox.
// Nothing for a mode that is not colour-mapped or a picture under 64 x 64.
void drawAnalysisLegend(Image& image, SurfaceShading mode, AnalysisRange range);

// The 5 x 7 glyph of a character the legend uses (rows top-down, bit 4 the
// left column); a blank one for any other character.
std::array<std::uint8_t, 7> legendGlyph(char c);

}  // namespace donut
