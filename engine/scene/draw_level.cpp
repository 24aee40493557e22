#include "engine/scene/draw_level.h"

#include "engine/surface/nurbs_grid.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace donut {

namespace {

constexpr float infinite = std::numeric_limits<float>::infinity();

// The longest edge between neighbouring corners of `corners` (the grid at
// level 2: one vertex per patch corner), wrapping only where it is closed.
float longestCornerEdgePixels(const SurfaceSamples& corners, const glm::mat4& viewProjection, int width, int height) {
    const SurfaceGrid& g = corners.grid;
    std::vector<glm::vec2> pixels(g.vertexCount());
    for (std::size_t k = 0; k < pixels.size(); ++k) {
        const glm::vec4 clip = viewProjection * glm::vec4(glm::vec3(corners.positions[k]), 1.0f);
        if (!(clip.w > 1e-6f)) return infinite;
        pixels[k] = glm::vec2(clip.x / clip.w * 0.5f * float(width), clip.y / clip.w * 0.5f * float(height));
    }
    float longest = 0.0f;
    for (int a = 0; a < g.ringCount(); ++a)
        for (int b = 0; b < g.tubeCount(); ++b) {
            const glm::vec2 here = pixels[g.globalIndex(a, b)];
            if (g.holds(a + 1, b)) longest = std::max(longest, glm::length(pixels[g.globalIndex(a + 1, b)] - here));
            if (g.holds(a, b + 1)) longest = std::max(longest, glm::length(pixels[g.globalIndex(a, b + 1)] - here));
        }
    return std::isfinite(longest) ? longest * chordToArc : infinite;
}

}  // namespace

float longestPatchEdgePixels(const ControlNet& net, const glm::mat4& viewProjection, int width, int height) {
    // Any other kind of net: its patch corners, evaluated exactly.
    if (!net.uniformPeriodic() || net.rational())
        return longestCornerEdgePixels(evaluateNetGrid(net, 2), viewProjection, width, height);
    const int rows = net.rows(), cols = net.cols();
    // Corner (r, c) of the surface: patch (r, c) at u = v = 0, the (1, 4, 1) / 6
    // tensor weights of the uniform cubic B-spline over points r..r+2, c..c+2.
    constexpr float weight[3] = {1.0f / 6.0f, 4.0f / 6.0f, 1.0f / 6.0f};
    std::vector<glm::vec2> pixels(std::size_t(rows) * std::size_t(cols));
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            glm::vec3 corner(0.0f);
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) corner += weight[a] * weight[b] * net.at(r + a, c + b);
            const glm::vec4 clip = viewProjection * glm::vec4(corner, 1.0f);
            // At or behind the eye plane the projection does not bound the edge.
            if (!(clip.w > 1e-6f)) return infinite;
            pixels[std::size_t(r * cols + c)] =
                glm::vec2(clip.x / clip.w * 0.5f * float(width), clip.y / clip.w * 0.5f * float(height));
        }
    float longest = 0.0f;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const glm::vec2 here = pixels[std::size_t(r * cols + c)];
            longest = std::max({longest, glm::length(pixels[std::size_t(((r + 1) % rows) * cols + c)] - here),
                                glm::length(pixels[std::size_t(r * cols + (c + 1) % cols)] - here)});
        }
    return std::isfinite(longest) ? longest * chordToArc : infinite;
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

DrawLevel withinTriangleBudget(DrawLevel level, int patchCount, std::int64_t triangleBudget) {
    if (triangleBudget <= 0 || patchCount <= 0) return level;
    const auto triangles = [&](std::int64_t drawn) { return std::int64_t(patchCount) * 2 * (drawn - 1) * (drawn - 1); };
    int drawn = level.drawn;
    while (drawn > 2 && triangles(drawn) > triangleBudget) --drawn;
    level.budgeted = drawn < level.drawn;
    level.drawn = drawn;
    return level;
}

int patchesPerInstance(int patchCount, int drawn, int maxPerInstance, int groupAbove, std::int64_t maxIndices) {
    if (patchCount <= groupAbove || drawn < 2) return 1;
    const std::int64_t indicesPerPatch = 6 * std::int64_t(drawn - 1) * (drawn - 1);
    const std::int64_t most = std::min<std::int64_t>(maxPerInstance, maxIndices / indicesPerPatch);
    for (std::int64_t n = std::min<std::int64_t>(most, patchCount); n > 1; --n)
        if (patchCount % n == 0) return int(n);
    return 1;
}

std::string describeDrawLevel(const DrawLevel& level) {
    if (!level.coarsened()) return fmt::format("N = {}", level.evaluated);
    if (level.budgeted) return fmt::format("N = {}, drawn at {}: within the triangle budget", level.evaluated, level.drawn);
    return fmt::format("N = {}, drawn at {}: finer than pixels", level.evaluated, level.drawn);
}

}  // namespace donut
