#include "bump_image.h"

#include "atomic_file.h"
#include "error.h"

#include <fmt/format.h>
#include <stb_image.h>

#include <cmath>
#include <limits>
#include <memory>

namespace donut {

namespace {

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

// Channels -> height: grey as is, alpha ignored, colour by Rec. 709 luminance.
template <class Pixel>
std::vector<float> toHeights(const Pixel* data, int count, int channels, float maxValue) {
    std::vector<float> out(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const Pixel* p = data + std::size_t(i) * std::size_t(channels);
        const float h = channels >= 3 ? 0.2126f * float(p[0]) + 0.7152f * float(p[1]) + 0.0722f * float(p[2])
                                      : float(p[0]);
        out[std::size_t(i)] = std::min(h / maxValue, 1.0f);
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
    if (bytes.size() > std::size_t(std::numeric_limits<int>::max())) throw Error(source + ": file is too large");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int size = int(bytes.size());
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(data, size, &w, &h, &channels))
        throw Error(fmt::format("{}: not a readable PNG image ({})", source, stbi_failure_reason()));
    if (w != bumpWidth || h != bumpHeight)
        throw Error(fmt::format("{}: is {} x {}, expected {} x {}", source, w, h, bumpWidth, bumpHeight));

    HeightField field{w, h, {}};
    if (stbi_is_16_bit_from_memory(data, size)) {
        std::unique_ptr<stbi_us, StbFree> pixels(stbi_load_16_from_memory(data, size, &w, &h, &channels, 0));
        if (!pixels) throw Error(fmt::format("{}: cannot decode the PNG ({})", source, stbi_failure_reason()));
        field.values = toHeights(pixels.get(), w * h, channels, 65535.0f);
    } else {
        std::unique_ptr<stbi_uc, StbFree> pixels(stbi_load_from_memory(data, size, &w, &h, &channels, 0));
        if (!pixels) throw Error(fmt::format("{}: cannot decode the PNG ({})", source, stbi_failure_reason()));
        field.values = toHeights(pixels.get(), w * h, channels, 255.0f);
    }
    return field;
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
