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

ControlNet pinchedTorus(int rows, int cols) {
    std::vector<glm::vec3> points;
    const double twoPi = 2.0 * std::numbers::pi;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double ring = twoPi * r / rows, tube = twoPi * c / cols;
            const double tubeRadius = r < 3 ? 0.0 : 2.5;
            const double radius = 6.0 + tubeRadius * std::cos(tube);
            points.emplace_back(radius * std::cos(ring), radius * std::sin(ring), tubeRadius * std::sin(tube));
        }
    return ControlNet(rows, cols, points);
}

ControlNet collapseRingRow(const ControlNet& net, int row) {
    std::vector<glm::vec3> points = net.points();
    glm::dvec3 centroid(0.0);
    for (int c = 0; c < net.cols(); ++c) centroid += glm::dvec3(net.at(row, c));
    centroid /= double(net.cols());
    for (int c = 0; c < net.cols(); ++c) points[std::size_t(net.index(row, c))] = glm::vec3(centroid);
    return ControlNet(net.rows(), net.cols(), std::move(points));
}

ControlNet scaledNet(const ControlNet& net, double factor) {
    std::vector<glm::vec3> points;
    for (const auto& p : net.points()) points.emplace_back(glm::dvec3(p) * factor);
    return ControlNet(net.rows(), net.cols(), std::move(points));
}

}  // namespace donut
