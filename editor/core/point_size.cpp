#include "editor/core/point_size.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <vector>

namespace donut::editor {

float crowdedPointSize(const ControlNet& net, const OrbitCamera& camera, const Viewport& viewport, float size) {
    const ScreenProjector project(camera, viewport);
    std::vector<std::optional<glm::vec2>> pixels(std::size_t(net.pointCount()));
    for (int i = 0; i < net.pointCount(); ++i)
        if (const auto p = project(net.point(i))) pixels[std::size_t(i)] = p->pixel;
    std::vector<float> spacing;
    spacing.reserve(pixels.size() * 2);
    for (int r = 0; r < net.rows(); ++r)
        for (int c = 0; c < net.cols(); ++c) {
            const auto& here = pixels[std::size_t(net.index(r, c))];
            if (!here) continue;
            for (const int next : {net.index(r + 1, c), net.index(r, c + 1)})
                if (const auto& there = pixels[std::size_t(next)]) spacing.push_back(glm::distance(*here, *there));
        }
    if (spacing.empty()) return size;
    const auto middle = spacing.begin() + std::ptrdiff_t(spacing.size() / 2);
    std::nth_element(spacing.begin(), middle, spacing.end());
    const float fits = *middle / PointSizeRule::spacingInDiameters;
    return std::clamp(fits, std::min(PointSizeRule::minimumPixels, size), size);
}

}  // namespace donut::editor
