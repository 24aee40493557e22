#include "render/analysis_legend.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace donut {

namespace {

struct Glyph {
    char c;
    std::array<std::uint8_t, 7> rows;
};

// Enough for numbers ({:.3g}) and the titles.
constexpr Glyph glyphs[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}}, {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}}, {'k', {0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12}},
    {'d', {0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}}, {'r', {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}},
    {'a', {0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F}}, {'f', {0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08}},
    {'t', {0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06}}, {'g', {0x00, 0x0F, 0x11, 0x11, 0x0F, 0x01, 0x0E}},
    {'[', {0x0E, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0E}}, {']', {0x0E, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0E}},
    {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}}, {'^', {0x04, 0x0A, 0x11, 0x00, 0x00, 0x00, 0x00}},
};

constexpr int glyphWidth = 5, glyphHeight = 7, glyphAdvance = 6;
constexpr int tickCount = 5;
const glm::vec3 textColour{0.92f, 0.92f, 0.92f};
const glm::vec3 panelColour{0.08f, 0.08f, 0.09f};
constexpr float panelOpacity = 0.8f;

void blend(Image& image, int x, int y, glm::vec3 colour, float opacity) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::uint8_t* p = image.pixel(x, y);
    for (int k = 0; k < 3; ++k) {
        const float mixed = (1.0f - opacity) * float(p[k]) + opacity * 255.0f * colour[k];
        p[k] = std::uint8_t(std::clamp(std::lround(mixed), 0L, 255L));
    }
}

// The PNG's canvas: each rectangle blended into the image's pixels.
class ImageCanvas final : public LegendCanvas {
public:
    explicit ImageCanvas(Image& image) : image_(image) {}
    void fill(int x, int y, int w, int h, glm::vec3 colour, float opacity) override {
        for (int j = y; j < y + h; ++j)
            for (int i = x; i < x + w; ++i) blend(image_, i, j, colour, opacity);
    }

private:
    Image& image_;
};

void text(LegendCanvas& canvas, int x, int y, int scale, const std::string& s) {
    for (const char c : s) {
        const auto rows = legendGlyph(c);
        for (int r = 0; r < glyphHeight; ++r)
            for (int col = 0; col < glyphWidth; ++col)
                if ((rows[std::size_t(r)] >> (glyphWidth - 1 - col)) & 1)
                    canvas.fill(x + col * scale, y + r * scale, scale, scale, textColour, 1.0f);
        x += glyphAdvance * scale;
    }
}

}  // namespace

std::array<std::uint8_t, 7> legendGlyph(char c) {
    for (const Glyph& g : glyphs)
        if (g.c == c) return g.rows;
    return {};
}

LegendLayout legendLayout(SurfaceShading mode, AnalysisRange range) {
    LegendLayout layout{fmt::format("{} [{}]", analysisSymbol(mode), analysisUnits(mode)), {}};
    for (int i = 0; i < tickCount; ++i) {
        double value = range.high - (range.high - range.low) * double(i) / double(tickCount - 1);
        // The middle of a symmetric range is 0, not rounding noise.
        if (std::abs(value) < 1e-9 * std::max(std::abs(range.low), std::abs(range.high))) value = 0.0;
        layout.ticks.push_back({value, fmt::format("{:.3g}", value)});
    }
    return layout;
}

LegendBox legendBox(int width, int height) {
    LegendBox b;
    b.scale = std::max(1, height / 360);
    const int margin = 6 * b.scale;
    // Room for a title of 11 characters and labels of up to 9.
    b.width = 12 * glyphAdvance * b.scale + 2 * margin;
    b.height = std::max(height * 3 / 5, 8 * (glyphHeight + 2) * b.scale);
    b.x = width - b.width - margin;
    b.y = (height - b.height) / 2;
    b.barWidth = 4 * glyphAdvance * b.scale / 2;
    b.barX = b.x + margin;
    b.barTop = b.y + margin + 2 * glyphHeight * b.scale;
    b.barHeight = b.y + b.height - margin - glyphHeight * b.scale / 2 - b.barTop;
    return b;
}

LegendBox movedLegendBox(LegendBox b, int dx, int dy) {
    b.x += dx;
    b.barX += dx;
    b.y += dy;
    b.barTop += dy;
    return b;
}

void paintAnalysisLegend(LegendCanvas& canvas, const LegendBox& b, SurfaceShading mode, AnalysisRange range) {
    const LegendLayout layout = legendLayout(mode, range);
    canvas.fill(b.x, b.y, b.width, b.height, panelColour, panelOpacity);
    // Row 0 is the range's high end, the last row its low end.
    for (int row = 0; row < b.barHeight; ++row) {
        const double t = 1.0 - double(row) / double(std::max(1, b.barHeight - 1));
        canvas.fill(b.barX, b.barTop + row, b.barWidth, 1, colourMapColour(t), 1.0f);
    }
    const int margin = 6 * b.scale;
    text(canvas, b.x + margin, b.y + margin / 2, b.scale, layout.title);
    const int labelX = b.barX + b.barWidth + 2 * b.scale + glyphAdvance * b.scale;
    for (int i = 0; i < int(layout.ticks.size()); ++i) {
        const int y = b.barTop + (b.barHeight - 1) * i / (tickCount - 1);
        canvas.fill(b.barX + b.barWidth, y, 3 * b.scale, b.scale, textColour, 1.0f);  // the tick mark
        text(canvas, labelX, y - glyphHeight * b.scale / 2, b.scale, layout.ticks[std::size_t(i)].label);
    }
}

void drawAnalysisLegend(Image& image, SurfaceShading mode, AnalysisRange range) {
    if (!colourMapMode(mode) || image.width < 64 || image.height < 64) return;
    ImageCanvas canvas(image);
    paintAnalysisLegend(canvas, legendBox(image.width, image.height), mode, range);
}

}  // namespace donut
