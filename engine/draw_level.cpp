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

DrawLevel chooseDrawLevel(int evaluatedLevel, float patchPixels, float edgePixels) {
    DrawLevel choice{evaluatedLevel, 1, evaluatedLevel, patchPixels};
    const int span = evaluatedLevel - 1;
    if (span < 2 || !(edgePixels > 0.0f) || !std::isfinite(patchPixels)) return choice;
    const double needed = std::max(1.0, std::ceil(double(patchPixels) / double(edgePixels)));
    for (int stride = span; stride > 1; --stride) {
        if (span % stride != 0 || double(span / stride) < needed) continue;
        choice.stride = stride;
        choice.drawn = span / stride + 1;
        break;
    }
    return choice;
}

std::string describeDrawLevel(const DrawLevel& level) {
    if (!level.coarsened()) return fmt::format("N = {}", level.evaluated);
    return fmt::format("N = {}, drawn at {}: finer than pixels", level.evaluated, level.drawn);
}

}  // namespace donut
