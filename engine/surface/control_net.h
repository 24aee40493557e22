#pragma once
// The control net of a bicubic NURBS surface. The seed's kind (the default):
// periodic both ways, uniform knots, unit weights; rows go around the ring,
// cols around the tube, and patch (r, c) uses points[(r+i) mod rows][(c+j)
// mod cols], i, j in 0..3, with weight B_i(u) B_j(v). In general each
// direction is periodic or clamped with knots of its own
// (spline_direction.h), each point has a weight, and the patches are the
// non-empty spans: patch (r, c) is span (patchRowSpan(r), patchColSpan(c)).
// No GL in here.
#include "engine/surface/spline_direction.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace donut {

struct PatchId {
    int row = 0;
    int col = 0;
};

class ControlNet {
public:
    static constexpr int minSize = 4;
    static constexpr int maxSize = 256;
    // The acceptance rule of docs/nets.md: every coordinate within
    // +-maxCoordinate (float evaluation, derivatives and their lengths stay
    // finite), and an extent of at least minExtent (no net whose points all
    // coincide, none below float precision).
    static constexpr double maxCoordinate = 1e18;
    static constexpr double minExtent = 1e-18;
    // The largest ratio of the largest weight to the smallest (docs/nets.md:
    // beyond it float evaluation of the tangents loses too many digits).
    static constexpr double maxWeightSpread = 1e4;

    // Throws donut::Error (checkNet's reason) for a net the rule refuses.
    ControlNet(int rows, int cols, std::vector<glm::vec3> points);
    // Any net: the directions along the rows (u) and the cols (v), and one
    // weight per point (empty, or all 1: a non-rational net).
    ControlNet(int rows, int cols, std::vector<glm::vec3> points, SplineDirection u, SplineDirection v,
               std::vector<float> weights = {});

    // The seed's 4 x 4 donut: (+-2,+-2,+-2) and (+-6,+-6,+-2). Rows go
    // counter-clockwise about +z, cols run inner-bottom, outer-bottom,
    // outer-top, inner-top, so t_u x t_v points out of the donut.
    static ControlNet defaultDonut();

    int rows() const { return rows_; }
    int cols() const { return cols_; }
    int pointCount() const { return rows_ * cols_; }

    const SplineDirection& uDirection() const { return u_; }
    const SplineDirection& vDirection() const { return v_; }
    // Empty for a non-rational net (all weights 1).
    const std::vector<float>& weights() const { return weights_; }
    float weight(int i) const { return weights_.empty() ? 1.0f : weights_.at(std::size_t(i)); }
    bool rational() const { return !weights_.empty(); }
    // The point as the float evaluators sum it: (s w P, s w), where s is 1
    // unless the largest weight lies outside [2^-50, 2^60], then the power
    // of two that brings it into [1, 2). A weight's scale is free (the
    // surface is a quotient), and a power of two scales every float sum
    // exactly, so the surface is the same to the bit; s keeps s w P finite
    // where w P alone would overflow float (a weight of 1e34 on a point at
    // 1e6) or fall into subnormals. Non-rational nets: (P, 1).
    float weightScale() const { return weightScale_; }  // s
    glm::vec4 homogeneousPoint(int i) const {
        const float w = weight(i) * weightScale_;
        return glm::vec4(point(i) * w, w);
    }
    // The seed's kind: periodic and uniformly spaced both ways, non-rational.
    // Today's fast paths (the fixed basis of basis.h) serve exactly these.
    bool uniformPeriodic() const;

    // Patches: the non-empty spans (all of them for the seed's kind).
    int patchRows() const { return int(patchRowSpans_.size()); }
    int patchCols() const { return int(patchColSpans_.size()); }
    int patchCount() const { return patchRows() * patchCols(); }
    int patchRowSpan(int r) const { return patchRowSpans_.at(std::size_t(r)); }
    int patchColSpan(int c) const { return patchColSpans_.at(std::size_t(c)); }

    const std::vector<glm::vec3>& points() const { return points_; }
    int index(int row, int col) const;  // periodic in both directions
    const glm::vec3& at(int row, int col) const { return points_[std::size_t(index(row, col))]; }
    const glm::vec3& point(int i) const { return points_.at(std::size_t(i)); }
    // Throws donut::Error, leaving the net as it was, on a bad index or a
    // position the rule refuses (a coordinate, or a net with no extent).
    void setPoint(int i, const glm::vec3& position);
    // The same for a weight (finite, > 0, within maxWeightSpread of the others).
    void setWeight(int i, float weight);

    PatchId patch(int patchIndex) const { return {patchIndex / patchCols(), patchIndex % patchCols()}; }
    // The seed's connectivity[patch][i][j], flattened: patch * 16 + i * 4 + j
    // (the points of patch (r, c) are those of its spans).
    std::vector<std::int32_t> connectivity() const;

    // Diagonal of the axis-aligned bounding box (in double): the length scale
    // for relative tolerances.
    double extent() const;

    bool operator==(const ControlNet&) const = default;

private:
    int rows_;
    int cols_;
    std::vector<glm::vec3> points_;
    SplineDirection u_;
    SplineDirection v_;
    std::vector<float> weights_;
    float weightScale_ = 1.0f;  // homogeneousPoint's s, derived from weights_
    std::vector<int> patchRowSpans_;  // derived from u_ and rows_
    std::vector<int> patchColSpans_;
};

// Validates a size and a point list; returns an empty string when they form a
// net, or the reason they do not, naming the point: "point 5 (row 1, col 1):
// y = 6e+37 is beyond ...".
std::string checkNet(int rows, int cols, const std::vector<glm::vec3>& points);
// The same for the rest of a net: "u: knots[3] = ...", "weights: point 5 (row
// 1, col 1): w = 0 is not positive", "" when the directions and weights fit
// a rows x cols net.
std::string checkNetShape(int rows, int cols, const SplineDirection& u, const SplineDirection& v,
                          const std::vector<float>& weights);

// Why `value` may not be a coordinate of a net, e.g. "is not a finite number"
// ("" when it may).
std::string checkCoordinate(double value);
// "point 5 (row 1, col 1)" for the net's row-major index.
std::string describePoint(int index, int cols);
// Diagonal of the points' bounding box, in double.
double boundingDiagonal(const std::vector<glm::vec3>& points);

}  // namespace donut
