#include "bump_image.h"

#include "atomic_file.h"
#include "error.h"
#include "png_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace donut {

namespace {

// RGBA16 pixels -> heights in 0..1: grey as is (R = G = B), alpha ignored,
// colour by Rec. 709 luminance.
std::vector<float> toHeights(const std::vector<std::uint16_t>& rgba, bool grey) {
    std::vector<float> out(rgba.size() / 4);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const std::uint16_t* p = &rgba[i * 4];
        const float h = grey ? float(p[0]) : 0.2126f * float(p[0]) + 0.7152f * float(p[1]) + 0.0722f * float(p[2]);
        out[i] = std::min(h / 65535.0f, 1.0f);
    }
    return out;
}

// Splits x into its integer texel index and the fraction towards the next.
float splitTexel(float x, int& i0) {
    const float f = std::floor(x);
    i0 = int(f);
    return x - f;
}

}  // namespace

float HeightField::texel(int x, int y) const {
    const int a = ((x % width) + width) % width;
    const int b = ((y % height) + height) % height;
    return values[std::size_t(b) * std::size_t(width) + std::size_t(a)];
}

HeightField decodeBumpImage(std::string_view bytes, const std::string& source) {
    // No bump texture is larger than this; the limits stop a hostile file
    // before it is decoded (png_reader.h).
    PngLimits limits;
    limits.maxFileBytes = std::size_t(32) << 20;
    limits.maxDecodedBytes = std::size_t(bumpWidth) * bumpHeight * 4 * sizeof(std::uint16_t);
    PngReader png(bytes, source, limits);
    if (png.width() != bumpWidth || png.height() != bumpHeight)
        throw Error(fmt::format("{}: is {} x {}, expected {} x {}", source, png.width(), png.height(), bumpWidth, bumpHeight));
    return HeightField{bumpWidth, bumpHeight, toHeights(png.decodeRgba16(), png.grey())};
}

HeightField loadBumpImage(const std::string& path) {
    std::string bytes;
    try {
        bytes = readFile(path);
    } catch (const Error& e) {
        throw Error(fmt::format("bump texture: {}", e.what()));
    }
    return decodeBumpImage(bytes, fmt::format("bump texture '{}'", path));
}

float sampleBump(const HeightField& field, glm::vec2 st) {
    if (field.empty()) return 0.0f;  // no texture: flat
    // GL_LINEAR: texel centres at (i + 0.5) / W.
    int x0 = 0, y0 = 0;
    const float fx = splitTexel(st.x * float(field.width) - 0.5f, x0);
    const float fy = splitTexel(st.y * float(field.height) - 0.5f, y0);
    const float top = (1.0f - fx) * field.texel(x0, y0) + fx * field.texel(x0 + 1, y0);
    const float bottom = (1.0f - fx) * field.texel(x0, y0 + 1) + fx * field.texel(x0 + 1, y0 + 1);
    return (1.0f - fy) * top + fy * bottom;
}

glm::vec2 bumpTexCoord(PatchId patch, float u, float v, int rows, int cols) {
    return {(float(patch.row) + u) / float(rows), (float(patch.col) + v) / float(cols)};
}

glm::vec2 bumpGradient(const HeightField& field, glm::vec2 st, int rows, int cols, float strength) {
    const float W = float(field.width), H = float(field.height);
    const float dTds = (sampleBump(field, st + glm::vec2(1.0f / W, 0.0f)) - sampleBump(field, st - glm::vec2(1.0f / W, 0.0f))) /
                       (2.0f / W);
    const float dTdt = (sampleBump(field, st + glm::vec2(0.0f, 1.0f / H)) - sampleBump(field, st - glm::vec2(0.0f, 1.0f / H))) /
                       (2.0f / H);
    return {strength * dTds / float(rows), strength * dTdt / float(cols)};
}

}  // namespace donut
