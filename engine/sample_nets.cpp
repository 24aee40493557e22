#include "sample_nets.h"

#include <cmath>
#include <numbers>
#include <random>

namespace donut {

ControlNet randomNet(int rows, int cols, unsigned seed, float halfRange) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> coord(-halfRange, halfRange);
    std::vector<glm::vec3> points;
    for (int i = 0; i < rows * cols; ++i) {
        const float x = coord(rng), y = coord(rng), z = coord(rng);  // named: argument order is unspecified
        points.emplace_back(x, y, z);
    }
    return ControlNet(rows, cols, points);
}

ControlNet wobblyTorus(int rows, int cols) {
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

}  // namespace donut
