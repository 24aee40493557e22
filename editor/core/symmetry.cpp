#include "editor/core/symmetry.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <limits>
#include <optional>
#include <tuple>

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

// The net's points by cell of a grid twice the tolerance wide, so a point
// within the tolerance of a position lies in the position's cell or one of
// its 26 neighbours: finding a map's images costs O(points), not O(points^2).
class PointLookup {
public:
    PointLookup(const ControlNet& net, float tolerance)
        : points_(net.points()), tolerance_(tolerance), cell_(2.0 * double(tolerance)) {
        for (std::size_t j = 0; j < points_.size(); ++j) cells_[cellOf(points_[j])].push_back(int(j));
    }

    // The lowest index within the tolerance of `position` (what a scan in
    // index order finds first), if any.
    std::optional<int> find(const glm::vec3& position) const {
        const Cell centre = cellOf(position);
        std::optional<int> found;
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz) {
                    const auto it = cells_.find({centre[0] + dx, centre[1] + dy, centre[2] + dz});
                    if (it == cells_.end()) continue;
                    for (int j : it->second)  // increasing within a cell
                        if ((!found || j < *found) && glm::length(points_[std::size_t(j)] - position) <= tolerance_) {
                            found = j;
                            break;
                        }
                }
        return found;
    }

private:
    using Cell = std::array<std::int64_t, 3>;
    struct CellHash {
        std::size_t operator()(const Cell& c) const {
            return std::hash<std::int64_t>()(c[0] * 73856093 ^ c[1] * 19349663 ^ c[2] * 83492791);
        }
    };
    Cell cellOf(const glm::vec3& p) const {
        return {std::int64_t(std::floor(double(p.x) / cell_)), std::int64_t(std::floor(double(p.y) / cell_)),
                std::int64_t(std::floor(double(p.z) / cell_))};
    }

    const std::vector<glm::vec3>& points_;
    float tolerance_;
    double cell_;
    std::unordered_map<Cell, std::vector<int>, CellHash> cells_;
};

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

std::string symmetryRefusal(const ControlNet& net) {
    for (const auto& [d, name, count] : {std::tuple{&net.uDirection(), "u (along the rows)", net.rows()},
                                         std::tuple{&net.vDirection(), "v (along the cols)", net.cols()}}) {
        if (d->closure == Closure::clamped)
            return fmt::format("the net is clamped in {}: a mirror of its open ends is not one of its parametrisation",
                               name);
        if (!uniformlySpaced(*d, count))
            return fmt::format("the knots in {} are not evenly spaced: a mirror would not map the spans onto themselves",
                               name);
    }
    return {};
}

NetSymmetry::NetSymmetry(const ControlNet& net) : refusal_(symmetryRefusal(net)) {
    if (!refusal_.empty()) {
        maps_.push_back(donutSymmetryGroup().front());  // the identity alone
        maps_.back().imageOf.resize(std::size_t(net.pointCount()));
        for (int i = 0; i < net.pointCount(); ++i) maps_.back().imageOf[std::size_t(i)] = i;
        return;
    }
    const float tolerance = float(1e-5 * std::max(net.extent(), 1e-6));
    const PointLookup lookup(net, tolerance);
    for (SymmetryMap map : donutSymmetryGroup()) {
        map.imageOf.resize(std::size_t(net.pointCount()));
        bool matches = true;
        for (int i = 0; i < net.pointCount() && matches; ++i) {
            const auto image = lookup.find(map.linear * net.point(i));
            // Weights are carried with the points, so an image must have the same one.
            matches = image.has_value() && net.weight(*image) == net.weight(i);
            if (matches) map.imageOf[std::size_t(i)] = *image;
        }
        if (matches) maps_.push_back(std::move(map));
    }
    if (trivial() && net.rational() && !NetSymmetry(ControlNet(net.rows(), net.cols(), net.points())).trivial())
        refusal_ = "its weights are not symmetric (a point and its mirror image weigh differently)";
}

std::string NetSymmetry::describe() const {
    if (trivial() && !refusal_.empty()) return refusal_;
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
