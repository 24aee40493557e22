#include "engine/surface/control_net.h"

#include "engine/base/error.h"

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace donut {

std::string describePoint(int index, int cols) {
    return fmt::format("point {} (row {}, col {})", index, index / cols, index % cols);
}

std::string checkCoordinate(double value) {
    if (!std::isfinite(value)) return "is not a finite number";
    if (std::abs(value) > ControlNet::maxCoordinate)
        return fmt::format("is beyond +-{:g}, the largest coordinate a net may have (docs/nets.md: beyond it float "
                           "evaluation of the surface and its derivatives can overflow)",
                           ControlNet::maxCoordinate);
    return {};
}

double boundingDiagonal(const std::vector<glm::vec3>& points) {
    if (points.empty()) return 0.0;
    glm::dvec3 lo(points.front()), hi(points.front());
    for (const auto& p : points) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    return glm::length(hi - lo);
}

namespace {

// homogeneousPoint's s: 1 while the largest weight is within [2^-50, 2^60]
// (every sum of s w P stays finite and normal for coordinates within the
// rule's bounds: docs/nets.md), else the power of two that brings it into
// [1, 2). 1 for most nets, so their float sums are the plain (w P, w), and
// an edit changes s (a full re-evaluation) only across those extremes.
float homogeneousScale(const std::vector<float>& weights) {
    if (weights.empty()) return 1.0f;
    const float largest = *std::max_element(weights.begin(), weights.end());
    if (largest >= std::ldexp(1.0f, -50) && largest <= std::ldexp(1.0f, 60)) return 1.0f;
    int exponent = 0;
    std::frexp(largest, &exponent);  // largest = m 2^e, m in [0.5, 1)
    return std::ldexp(1.0f, 1 - exponent);
}

// Why the net's points span too little to make a surface ("" when they do not).
std::string checkExtent(const std::vector<glm::vec3>& points) {
    const double extent = boundingDiagonal(points);
    if (extent >= ControlNet::minExtent) return {};
    const glm::vec3 p = points.front();
    if (extent == 0.0)
        return fmt::format("all {} points coincide at ({:g}, {:g}, {:g}): the net has no extent, so its surface is that "
                           "one point, with no area and no normal",
                           points.size(), p.x, p.y, p.z);
    return fmt::format("the points span only {:.3g} (bounding-box diagonal), below the smallest extent a net may have, "
                       "{:g} (docs/nets.md: smaller surfaces fall below float precision, into subnormal numbers that "
                       "GPUs flush to zero)",
                       extent, ControlNet::minExtent);
}

}  // namespace

std::string checkNet(int rows, int cols, const std::vector<glm::vec3>& points) {
    if (rows < ControlNet::minSize || rows > ControlNet::maxSize)
        return fmt::format("rows = {} is out of range ({}..{})", rows, ControlNet::minSize, ControlNet::maxSize);
    if (cols < ControlNet::minSize || cols > ControlNet::maxSize)
        return fmt::format("cols = {} is out of range ({}..{})", cols, ControlNet::minSize, ControlNet::maxSize);
    if (points.size() != std::size_t(rows) * std::size_t(cols))
        return fmt::format("expected rows x cols = {} points, got {}", rows * cols, points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (auto why = checkCoordinate(double(points[i][k])); !why.empty())
                return fmt::format("{}: {} = {:g} {}", describePoint(int(i), cols), "xyz"[k], points[i][k], why);
    return checkExtent(points);
}

namespace {

std::string checkWeight(double w) {
    if (!std::isfinite(w)) return "is not a finite number";
    if (!(w > 0.0)) return "is not positive (a weight must be > 0)";
    return {};
}

std::string checkWeightSpread(const std::vector<float>& weights, int cols) {
    const auto [lo, hi] = std::minmax_element(weights.begin(), weights.end());
    if (double(*hi) <= ControlNet::maxWeightSpread * double(*lo)) return {};
    return fmt::format("the weights span {:g} ({}) to {:g} ({}), a ratio of {:.3g}: at most {:g} (docs/nets.md: "
                       "beyond it float evaluation loses the tangents' digits)",
                       *lo, describePoint(int(lo - weights.begin()), cols), *hi,
                       describePoint(int(hi - weights.begin()), cols), double(*hi) / double(*lo),
                       ControlNet::maxWeightSpread);
}

}  // namespace

std::string checkNetShape(int rows, int cols, const SplineDirection& u, const SplineDirection& v,
                          const std::vector<float>& weights) {
    if (auto why = checkDirection(u, rows); !why.empty()) return "u (along the rows): " + why;
    if (auto why = checkDirection(v, cols); !why.empty()) return "v (along the cols): " + why;
    if (weights.empty()) return {};
    if (weights.size() != std::size_t(rows) * std::size_t(cols))
        return fmt::format("weights: expected one per point, {}, got {}", rows * cols, weights.size());
    for (std::size_t i = 0; i < weights.size(); ++i)
        if (auto why = checkWeight(double(weights[i])); !why.empty())
            return fmt::format("weights: {}: w = {:g} {}", describePoint(int(i), cols), weights[i], why);
    if (auto why = checkWeightSpread(weights, cols); !why.empty()) return "weights: " + why;
    return {};
}

ControlNet::ControlNet(int rows, int cols, std::vector<glm::vec3> points)
    : ControlNet(rows, cols, std::move(points), {}, {}, {}) {}

ControlNet::ControlNet(int rows, int cols, std::vector<glm::vec3> points, SplineDirection u, SplineDirection v,
                       std::vector<float> weights)
    : rows_(rows), cols_(cols), points_(std::move(points)), u_(std::move(u)), v_(std::move(v)),
      weights_(std::move(weights)) {
    if (auto problem = checkNet(rows_, cols_, points_); !problem.empty()) throw Error("control net: " + problem);
    if (auto problem = checkNetShape(rows_, cols_, u_, v_, weights_); !problem.empty())
        throw Error("control net: " + problem);
    // All weights 1 is the non-rational net: one representation of it.
    if (std::all_of(weights_.begin(), weights_.end(), [](float w) { return w == 1.0f; })) weights_.clear();
    weightScale_ = homogeneousScale(weights_);
    patchRowSpans_ = nonEmptySpans(u_, rows_);
    patchColSpans_ = nonEmptySpans(v_, cols_);
}

bool ControlNet::uniformPeriodic() const {
    return u_.closure == Closure::periodic && v_.closure == Closure::periodic && uniformlySpaced(u_, rows_) &&
           uniformlySpaced(v_, cols_) && !rational();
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
        if (auto why = checkCoordinate(double(position[k])); !why.empty())
            throw Error(fmt::format("control {}: {} = {:g} {}", describePoint(i, cols_), "xyz"[k], position[k], why));
    // The extent is at least the distance between any two points: one other
    // point far enough away settles it without a pass over the net (edits
    // move points one at a time, on nets of up to 65 536 points).
    const glm::vec3& other = points_[std::size_t((i + 1) % pointCount())];
    if (glm::length(glm::dvec3(position) - glm::dvec3(other)) >= minExtent) {
        points_[std::size_t(i)] = position;
        return;
    }
    const glm::vec3 previous = std::exchange(points_[std::size_t(i)], position);
    if (auto why = checkExtent(points_); !why.empty()) {
        points_[std::size_t(i)] = previous;
        throw Error(fmt::format("control {} cannot move there: {}", describePoint(i, cols_), why));
    }
}

void ControlNet::setWeight(int i, float weight) {
    if (i < 0 || i >= pointCount())
        throw Error(fmt::format("control point {} does not exist (the net has {})", i, pointCount()));
    if (auto why = checkWeight(double(weight)); !why.empty())
        throw Error(fmt::format("weight of {}: w = {:g} {}", describePoint(i, cols_), weight, why));
    std::vector<float> changed = weights_.empty() ? std::vector<float>(std::size_t(pointCount()), 1.0f) : weights_;
    changed[std::size_t(i)] = weight;
    if (auto why = checkWeightSpread(changed, cols_); !why.empty())
        throw Error(fmt::format("weight of {} cannot be {:g}: {}", describePoint(i, cols_), weight, why));
    if (std::all_of(changed.begin(), changed.end(), [](float w) { return w == 1.0f; })) changed.clear();
    weights_ = std::move(changed);
    weightScale_ = homogeneousScale(weights_);
}

std::vector<std::int32_t> ControlNet::connectivity() const {
    std::vector<std::int32_t> result;
    result.reserve(std::size_t(patchCount()) * 16);
    for (const int r : patchRowSpans_)
        for (const int c : patchColSpans_)
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) result.push_back(index(r + i, c + j));
    return result;
}

double ControlNet::extent() const { return boundingDiagonal(points_); }

}  // namespace donut
