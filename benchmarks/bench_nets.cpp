#include "bench_nets.h"

#include "engine/cpu_evaluator.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace donut::bench {

ControlNet benchmarkNet(int rows, int cols) {
    if (rows == 4 && cols == 4) return ControlNet::defaultDonut();
    std::vector<glm::vec3> points;
    const double twoPi = 2.0 * std::numbers::pi;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double ring = twoPi * r / rows, tube = twoPi * c / cols;
            const double wobble = 0.3 * std::sin(5.0 * ring + 3.0 * tube);
            const double radius = 6.0 + (2.5 + wobble) * std::cos(tube);
            points.emplace_back(radius * std::cos(ring), radius * std::sin(ring), (2.5 + wobble) * std::sin(tube));
        }
    return ControlNet(rows, cols, points);
}

ControlNet randomNet(int rows, int cols, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> coord(-6.0f, 6.0f);
    std::vector<glm::vec3> points;
    for (int i = 0; i < rows * cols; ++i) points.emplace_back(coord(rng), coord(rng), coord(rng));
    return ControlNet(rows, cols, points);
}

namespace {

double distance(const glm::vec4& a, const glm::dvec3& b) { return glm::length(glm::dvec3(glm::vec3(a)) - b); }

bool sameGrid(const SurfaceGrid& a, const SurfaceGrid& b) {
    return a.rows == b.rows && a.cols == b.cols && a.level == b.level;
}

}  // namespace

double maxErrorAgainstExact(const ControlNet& net, const SurfaceSamples& samples, std::size_t stride) {
    const SurfaceGrid& grid = samples.grid;
    if (!sameGrid(grid, SurfaceGrid{net.rows(), net.cols(), grid.level}) || samples.positions.size() != grid.vertexCount() ||
        samples.tangentsU.size() != grid.vertexCount() || samples.tangentsV.size() != grid.vertexCount())
        return std::numeric_limits<double>::infinity();
    double worst = 0.0;
    auto check = [&](std::size_t i) {
        const int ring = int(i / std::size_t(grid.tubeCount())), tube = int(i % std::size_t(grid.tubeCount()));
        const SurfacePoint exact = evaluateGridVertex(net, grid, ring, tube);
        worst = std::max({worst, distance(samples.positions[i], exact.position),
                          distance(samples.tangentsU[i], exact.tangentU), distance(samples.tangentsV[i], exact.tangentV)});
    };
    const std::size_t count = grid.vertexCount();
    for (std::size_t i = 0; i < count; i += std::max<std::size_t>(stride, 1)) check(i);
    check(count - 1);
    return worst / net.extent();
}

double maxDifference(const ControlNet& net, const SurfaceSamples& a, const SurfaceSamples& b) {
    if (!sameGrid(a.grid, b.grid) || a.positions.size() != b.positions.size()) return std::numeric_limits<double>::infinity();
    double worst = 0.0;
    for (std::size_t i = 0; i < a.positions.size(); ++i)
        worst = std::max({worst, double(glm::length(a.positions[i] - b.positions[i])),
                          double(glm::length(a.tangentsU[i] - b.tangentsU[i])),
                          double(glm::length(a.tangentsV[i] - b.tangentsV[i]))});
    return worst / net.extent();
}

}  // namespace donut::bench
