#include "editor/core/symmetry.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>
#include <optional>

namespace donut::editor {

namespace {

glm::mat3 rotationZ(int quarterTurns) {
    glm::mat3 m(1.0f);
    for (int k = 0; k < quarterTurns; ++k) m = glm::mat3(0, 1, 0, -1, 0, 0, 0, 0, 1) * m;  // columns: x -> y, y -> -x
    return m;
}

std::string mapName(int turns, bool flipX, bool flipZ) {
    std::string name;
    const auto add = [&name](const char* part) { name += name.empty() ? part : std::string(", then ") + part; };
    if (flipX) add("x -> -x");
    if (flipZ) add("z -> -z");
    if (turns) add(turns == 2 ? "rotate 180 about z" : turns == 1 ? "rotate 90 about z" : "rotate 270 about z");
    return name.empty() ? "identity" : name;
}

std::optional<int> pointAt(const ControlNet& net, const glm::vec3& position, float tolerance) {
    const auto& points = net.points();
    for (std::size_t j = 0; j < points.size(); ++j)
        if (glm::length(points[j] - position) <= tolerance) return int(j);
    return std::nullopt;
}

}  // namespace

std::vector<SymmetryMap> donutSymmetryGroup() {
    // Every element is R^k * Fx^a * Fz^b (k quarter turns about z; y -> -y
    // is R^2 * Fx), 4 * 2 * 2 = 16 distinct maps.
    std::vector<SymmetryMap> group;
    for (int turns = 0; turns < 4; ++turns)
        for (int flipX = 0; flipX < 2; ++flipX)
            for (int flipZ = 0; flipZ < 2; ++flipZ) {
                const glm::mat3 flips(flipX ? -1.0f : 1.0f, 0, 0, 0, 1, 0, 0, 0, flipZ ? -1.0f : 1.0f);
                group.push_back({rotationZ(turns) * flips, mapName(turns, flipX, flipZ), {}});
            }
    return group;
}

NetSymmetry::NetSymmetry(const ControlNet& net) {
    const float tolerance = float(1e-5 * std::max(net.extent(), 1e-6));
    for (SymmetryMap map : donutSymmetryGroup()) {
        map.imageOf.resize(std::size_t(net.pointCount()));
        bool matches = true;
        for (int i = 0; i < net.pointCount() && matches; ++i) {
            const auto image = pointAt(net, map.linear * net.point(i), tolerance);
            matches = image.has_value();
            if (matches) map.imageOf[std::size_t(i)] = *image;
        }
        if (matches) maps_.push_back(std::move(map));
    }
}

std::string NetSymmetry::describe() const {
    if (trivial()) return "the net has none of the donut's symmetries (x, y, z mirrors, 90-degree turn about z)";
    if (maps_.size() == 16) return "all 16 of the donut's symmetries (x, y, z mirrors and 90-degree turns about z)";
    std::string names;
    for (std::size_t k = 1; k < maps_.size(); ++k) names += (k > 1 ? "; " : "") + maps_[k].name;
    return fmt::format("{} of the donut's 16 symmetries: {}", maps_.size(), names);
}

glm::vec3 NetSymmetry::admissibleDelta(int point, const glm::vec3& delta) const {
    glm::vec3 sum(0.0f);
    int count = 0;
    for (const auto& map : maps_)
        if (map.imageOf[std::size_t(point)] == point) {
            sum += map.linear * delta;
            ++count;
        }
    return count ? sum / float(count) : delta;
}

void NetSymmetry::movePoint(ControlNet& net, int point, const glm::vec3& delta) const {
    if (maps_.empty()) {
        net.setPoint(point, net.point(point) + delta);
        return;
    }
    const glm::vec3 moved = net.point(point) + admissibleDelta(point, delta);
    // Images are set from the moved point, not moved by deltas, so rounding
    // never lets the copies drift apart.
    for (const auto& map : maps_) net.setPoint(map.imageOf[std::size_t(point)], map.linear * moved);
}

std::vector<int> NetSymmetry::imagesOf(int point) const {
    std::vector<int> images{point};
    for (const auto& map : maps_) {
        const int image = map.imageOf[std::size_t(point)];
        if (std::find(images.begin(), images.end(), image) == images.end()) images.push_back(image);
    }
    return images;
}

}  // namespace donut::editor
