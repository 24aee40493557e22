#include "engine/adaptive_screen.h"

#include "engine/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace donut {

double tolerancePerDepth(const glm::mat4& projection, int viewportHeight, float pixels) {
    if (!(std::isfinite(pixels) && pixels > 0.0f))
        throw Error(fmt::format("adaptive pixel tolerance {} is not a positive number", pixels));
    if (viewportHeight < 1 || !(projection[1][1] > 0.0f))
        throw Error("adaptive levels: the viewport or projection has no size");
    return double(pixels) * 2.0 / (double(projection[1][1]) * viewportHeight);
}

int screenLevelCap(int patches, std::int64_t budgetBytes, int maxLevel) {
    int level = 2;
    const auto bytes = [&](int n) { return std::int64_t(patches) * (n - 1) * (n - 1) * adaptiveBytesPerVertexSlot; };
    while (level < maxLevel && bytes(level + 1) <= budgetBytes) ++level;
    return level;
}

std::vector<double> screenTolerances(const ControlNet& net, const glm::mat4& view, const glm::mat4& projection,
                                     int viewportHeight, float pixels, float nearPlane) {
    const double perDepth = tolerancePerDepth(projection, viewportHeight, pixels);
    if (!(nearPlane > 0.0f)) throw Error("adaptive levels: the near plane is not in front of the eye");
    std::vector<double> tolerances;
    for (int p = 0; p < net.patchCount(); ++p) {
        const PatchId patch = net.patch(p);
        double depth = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                const glm::vec4 eye = view * glm::vec4(net.at(patch.row + i, patch.col + j), 1.0f);
                depth = std::min(depth, -double(eye.z));
            }
        tolerances.push_back(perDepth * std::max(depth, double(nearPlane)));
    }
    return tolerances;
}

AdaptiveLevels screenLevels(const ControlNet& net, const glm::mat4& view, const glm::mat4& projection,
                            int viewportHeight, float pixels, float nearPlane, int maxLevel) {
    const auto tolerances = screenTolerances(net, view, projection, viewportHeight, pixels, nearPlane);
    return levelsFromRequests(net.rows(), net.cols(), boundedRequests(net, tolerances, maxLevel, true));
}

}  // namespace donut
