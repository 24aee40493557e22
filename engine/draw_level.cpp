#include "engine/draw_level.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace donut {

float longestNetEdgePixels(const ControlNet& net, const glm::mat4& viewProjection, int width, int height) {
    constexpr float infinite = std::numeric_limits<float>::infinity();
    std::vector<glm::vec2> pixels(net.points().size());
    for (std::size_t k = 0; k < pixels.size(); ++k) {
        const glm::vec4 clip = viewProjection * glm::vec4(net.points()[k], 1.0f);
        // At or behind the eye plane the projection does not bound the edge.
        if (!(clip.w > 1e-6f)) return infinite;
        pixels[k] = glm::vec2(clip.x / clip.w * 0.5f * float(width), clip.y / clip.w * 0.5f * float(height));
    }
    float longest = 0.0f;
    for (int r = 0; r < net.rows(); ++r)
        for (int c = 0; c < net.cols(); ++c) {
            const glm::vec2 here = pixels[std::size_t(net.index(r, c))];
            longest = std::max({longest, glm::length(pixels[std::size_t(net.index(r + 1, c))] - here),
                                glm::length(pixels[std::size_t(net.index(r, c + 1))] - here)});
        }
    return std::isfinite(longest) ? longest : infinite;
}

namespace {

// 1, 2, 3, 4, 6, 8, 12, 16, 24, 32, ...: steps of about 1.5x.
long nextOnLadder(long wanted) {
    for (long power = 1;; power *= 2) {
        if (power >= wanted) return power;
        if (power * 3 / 2 >= wanted && power >= 2) return power * 3 / 2;
    }
}

}  // namespace

DrawLevel chooseDrawLevel(int evaluatedLevel, float patchPixels, float edgePixels) {
    DrawLevel choice{evaluatedLevel, evaluatedLevel, patchPixels};
    const long span = evaluatedLevel - 1;
    if (span < 2 || !(edgePixels > 0.0f) || !std::isfinite(patchPixels)) return choice;
    const double neededSegments = std::max(1.0, std::ceil(double(patchPixels) / double(edgePixels)));
    if (neededSegments >= double(span)) return choice;
    const long needed = long(neededSegments);
    long segments = std::min(span, nextOnLadder(needed));
    for (long d = needed; d * 2 <= needed * 3 && d <= span; ++d)
        if (span % d == 0) {
            segments = d;
            break;
        }
    choice.drawn = int(segments) + 1;
    return choice;
}

std::string describeDrawLevel(const DrawLevel& level) {
    if (!level.coarsened()) return fmt::format("N = {}", level.evaluated);
    return fmt::format("N = {}, drawn at {}: finer than pixels", level.evaluated, level.drawn);
}

}  // namespace donut
