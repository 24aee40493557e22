#include "control_net.h"

#include "error.h"

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace donut {

std::string checkNet(int rows, int cols, const std::vector<glm::vec3>& points) {
    if (rows < ControlNet::minSize || rows > ControlNet::maxSize)
        return fmt::format("rows = {} is out of range ({}..{})", rows, ControlNet::minSize, ControlNet::maxSize);
    if (cols < ControlNet::minSize || cols > ControlNet::maxSize)
        return fmt::format("cols = {} is out of range ({}..{})", cols, ControlNet::minSize, ControlNet::maxSize);
    if (points.size() != std::size_t(rows) * std::size_t(cols))
        return fmt::format("expected rows x cols = {} points, got {}", rows * cols, points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(points[i][k]))
                return fmt::format("point {} has a non-finite coordinate {}", i, "xyz"[k]);
    return {};
}

ControlNet::ControlNet(int rows, int cols, std::vector<glm::vec3> points)
    : rows_(rows), cols_(cols), points_(std::move(points)) {
    if (auto problem = checkNet(rows_, cols_, points_); !problem.empty()) throw Error("control net: " + problem);
}

ControlNet ControlNet::defaultDonut() {
    // Quadrants counter-clockwise about +z, then the tube's cross-section as
    // (distance along the quadrant diagonal, z).
    const float ring[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    const float tube[4][2] = {{2, -2}, {6, -2}, {6, 2}, {2, 2}};
    std::vector<glm::vec3> points;
    for (const auto& q : ring)
        for (const auto& s : tube) points.emplace_back(q[0] * s[0], q[1] * s[0], s[1]);
    return ControlNet(4, 4, std::move(points));
}

int ControlNet::index(int row, int col) const {
    const int r = ((row % rows_) + rows_) % rows_;
    const int c = ((col % cols_) + cols_) % cols_;
    return r * cols_ + c;
}

void ControlNet::setPoint(int i, const glm::vec3& position) {
    if (i < 0 || i >= pointCount())
        throw Error(fmt::format("control point {} does not exist (the net has {})", i, pointCount()));
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(position[k]))
            throw Error(fmt::format("control point {}: coordinate {} is not finite", i, "xyz"[k]));
    points_[std::size_t(i)] = position;
}

std::vector<std::int32_t> ControlNet::connectivity() const {
    std::vector<std::int32_t> result;
    result.reserve(std::size_t(patchCount()) * 16);
    for (int r = 0; r < rows_; ++r)
        for (int c = 0; c < cols_; ++c)
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) result.push_back(index(r + i, c + j));
    return result;
}

double ControlNet::extent() const {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const auto& p : points_) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return double(glm::length(hi - lo));
}

}  // namespace donut
