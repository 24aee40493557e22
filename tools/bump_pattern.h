#pragma once
// The project's own bump texture: rounded sprinkles (capsules with a
// half-cylinder profile, randomly oriented, never touching) on a faint fine
// noise, all periodic in x and y so the texture tiles without a seam around
// the ring (x) and the tube (y). Everything follows from the seed: the random
// numbers come from splitmix64, not from std:: distributions, whose output is
// implementation-defined.
#include <glm/vec2.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace donut {

struct BumpPatternSettings {
    std::uint64_t seed = 1;
    int width = 1024;
    int height = 512;
    int sprinkles = 420;       // how many to place (fewer if they do not fit)
    float radius = 4.0f;       // sprinkle half-width, texels
    float minHalfLength = 6.0f;  // half-length of the capsule's core segment
    float maxHalfLength = 12.0f;
    float gap = 3.0f;          // free texels kept between two sprinkles
    float base = 0.1f;         // height of the bare glaze
    float noise = 0.03f;       // amplitude of the fine glaze noise
    float peak = 0.85f;        // sprinkle height above the glaze
};

struct Sprinkle {
    glm::vec2 centre{0.0f};  // texels, in [0, width) x [0, height)
    glm::vec2 axis{1.0f, 0.0f};  // unit
    float halfLength = 0.0f;
};

// Dart throwing on the torus: every pair keeps 2 * radius + gap apart.
std::vector<Sprinkle> placeSprinkles(const BumpPatternSettings& settings);

// Distance between two sprinkles' core segments, the nearest periodic image.
float sprinkleDistance(const Sprinkle& a, const Sprinkle& b, int width, int height);

// The grey image, row-major, width * height bytes (row 0 = first PNG row).
std::vector<std::uint8_t> makeBumpPattern(const BumpPatternSettings& settings);

// 8-bit grey PNG bytes of the image.
std::string encodeGreyPng(const std::vector<std::uint8_t>& pixels, int width, int height);

}  // namespace donut
