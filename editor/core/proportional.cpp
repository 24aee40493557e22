#include "editor/core/proportional.h"

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <array>
#include <map>
#include <queue>

namespace donut::editor {

const char* toString(Falloff falloff) {
    switch (falloff) {
        case Falloff::smooth: return "smooth";
        case Falloff::sphere: return "sphere";
        case Falloff::root: return "root";
        case Falloff::sharp: return "sharp";
        case Falloff::linear: return "linear";
        case Falloff::constant: return "constant";
    }
    return "?";
}

Falloff nextFalloff(Falloff falloff) { return falloff == Falloff::constant ? Falloff::smooth : Falloff(int(falloff) + 1); }

const char* toString(ProportionalDistance distance) {
    return distance == ProportionalDistance::space ? "in space" : "along the net";
}

ProportionalSettings ProportionalSettings::toggled() const {
    ProportionalSettings s = *this;
    s.on = !on;
    return s;
}

ProportionalSettings ProportionalSettings::widened(double steps) const {
    ProportionalSettings s = *this;
    s.radius = radius * std::pow(1.1, steps);
    return s;
}

ProportionalSettings ProportionalSettings::withNextFalloff() const {
    ProportionalSettings s = *this;
    s.falloff = nextFalloff(falloff);
    return s;
}

std::string describe(const ProportionalSettings& s) {
    return fmt::format("proportional editing {}: {}, radius {:.3g}, {}", s.on ? "on" : "off", toString(s.falloff), s.radius,
                       toString(s.distance));
}

double falloffWeight(Falloff falloff, double distance, double radius) {
    if (!(distance < radius)) return 0.0;
    // Blender's transform code: x = 1 - distance / radius, then the curve.
    const double x = 1.0 - std::max(distance, 0.0) / radius;
    switch (falloff) {
        case Falloff::smooth: return 3.0 * x * x - 2.0 * x * x * x;
        case Falloff::sphere: return std::sqrt(std::max(2.0 * x - x * x, 0.0));
        case Falloff::root: return std::sqrt(x);
        case Falloff::sharp: return x * x;
        case Falloff::linear: return x;
        case Falloff::constant: return 1.0;
    }
    return 0.0;
}

namespace {

double distance(const ControlNet& net, int a, int b) {
    return glm::length(glm::dvec3(net.point(a)) - glm::dvec3(net.point(b)));
}

// The distance of every point to the nearest selected one, straight, where
// it is below the radius (else infinity): the selected points are bucketed
// in cubes of the radius, so each point looks at the 27 cubes around it.
std::vector<double> spaceDistances(const ControlNet& net, const std::vector<int>& selected, double radius) {
    std::vector<double> result(std::size_t(net.pointCount()), std::numeric_limits<double>::infinity());
    // Cube indices in double: a coordinate of 1e18 over a radius of 1e-3
    // would overflow any integer (and far out, c + 1 == c just merges cubes).
    const auto cell = [radius](const glm::vec3& p) { return glm::floor(glm::dvec3(p) / radius); };
    std::map<std::array<double, 3>, std::vector<int>> cubes;
    for (int s : selected) {
        const glm::dvec3 c = cell(net.point(s));
        cubes[{c.x, c.y, c.z}].push_back(s);
    }
    for (int i = 0; i < net.pointCount(); ++i) {
        const glm::dvec3 c = cell(net.point(i));
        double& best = result[std::size_t(i)];
        for (double dx = -1; dx <= 1; ++dx)
            for (double dy = -1; dy <= 1; ++dy)
                for (double dz = -1; dz <= 1; ++dz) {
                    const auto it = cubes.find({c.x + dx, c.y + dy, c.z + dz});
                    if (it == cubes.end()) continue;
                    for (int s : it->second) best = std::min(best, distance(net, i, s));
                }
    }
    return result;
}

// A point's neighbours along the net's edges: none past the ends of a clamped direction.
std::vector<int> netNeighbours(const ControlNet& net, int p) {
    const int r = p / net.cols(), c = p % net.cols();
    const bool openRows = net.uDirection().closure == Closure::clamped;
    const bool openCols = net.vDirection().closure == Closure::clamped;
    std::vector<int> result;
    if (!openRows || r > 0) result.push_back(net.index(r - 1, c));
    if (!openRows || r + 1 < net.rows()) result.push_back(net.index(r + 1, c));
    if (!openCols || c > 0) result.push_back(net.index(r, c - 1));
    if (!openCols || c + 1 < net.cols()) result.push_back(net.index(r, c + 1));
    return result;
}

// Dijkstra from every selected point through the net's edges, stopping at the radius.
std::vector<double> netDistances(const ControlNet& net, const std::vector<int>& selected, double radius) {
    std::vector<double> result(std::size_t(net.pointCount()), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (int s : selected) {
        result[std::size_t(s)] = 0.0;
        queue.push({0.0, s});
    }
    while (!queue.empty()) {
        const auto [d, p] = queue.top();
        queue.pop();
        if (d > result[std::size_t(p)] || d >= radius) continue;
        for (int q : netNeighbours(net, p)) {
            const double through = d + distance(net, p, q);
            if (through < result[std::size_t(q)]) {
                result[std::size_t(q)] = through;
                queue.push({through, q});
            }
        }
    }
    return result;
}

}  // namespace

std::vector<WeightedPoint> proportionalWeights(const ControlNet& net, const Selection& selection,
                                               const ProportionalSettings& settings) {
    const std::vector<int> selected = selection.points();
    std::vector<WeightedPoint> result;
    for (int p : selected) result.push_back({p, 1.0});
    if (!settings.on || selected.empty()) return result;
    const std::vector<double> distances = settings.distance == ProportionalDistance::space
                                              ? spaceDistances(net, selected, settings.radius)
                                              : netDistances(net, selected, settings.radius);
    std::vector<WeightedPoint> soft;
    for (int i = 0; i < net.pointCount(); ++i) {
        if (selection.contains(i)) continue;
        const double w = falloffWeight(settings.falloff, distances[std::size_t(i)], settings.radius);
        if (w > 0.0) soft.push_back({i, w});
    }
    std::stable_sort(soft.begin(), soft.end(), [](const WeightedPoint& a, const WeightedPoint& b) { return a.weight > b.weight; });
    result.insert(result.end(), soft.begin(), soft.end());
    return result;
}

}  // namespace donut::editor
