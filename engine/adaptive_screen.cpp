#include "engine/adaptive_screen.h"

#include "engine/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace donut {

std::vector<double> screenTolerances(const ControlNet& net, const glm::mat4& view, const glm::mat4& projection,
                                     int viewportHeight, float pixels, float nearPlane) {
    if (!(std::isfinite(pixels) && pixels > 0.0f))
        throw Error(fmt::format("adaptive pixel tolerance {} is not a positive number", pixels));
    if (viewportHeight < 1 || !(projection[1][1] > 0.0f) || !(nearPlane > 0.0f))
        throw Error("adaptive levels: the viewport or projection has no size");
    const double pixelPerDepth = 2.0 / (double(projection[1][1]) * viewportHeight);
    std::vector<double> tolerances;
    for (int p = 0; p < net.patchCount(); ++p) {
        const PatchId patch = net.patch(p);
        double depth = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                const glm::vec4 eye = view * glm::vec4(net.at(patch.row + i, patch.col + j), 1.0f);
                depth = std::min(depth, -double(eye.z));
            }
        tolerances.push_back(double(pixels) * pixelPerDepth * std::max(depth, double(nearPlane)));
    }
    return tolerances;
}

AdaptiveLevels screenLevels(const ControlNet& net, const glm::mat4& view, const glm::mat4& projection,
                            int viewportHeight, float pixels, float nearPlane, int maxLevel) {
    const auto tolerances = screenTolerances(net, view, projection, viewportHeight, pixels, nearPlane);
    return levelsFromRequests(net.rows(), net.cols(), boundedRequests(net, tolerances, maxLevel, true));
}

}  // namespace donut
