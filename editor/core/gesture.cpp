#include "editor/core/gesture.h"

#include <fmt/format.h>

#include <algorithm>

namespace donut::editor {

Gesture::Gesture(ControlNet before, const Selection& selection, const ProportionalSettings& proportional,
                 Transform shape, std::string label)
    : before_(std::move(before)), transform_(shape), label_(std::move(label)) {
    transform_.amount = transform_.kind == TransformKind::move ? 1.0 : 0.0;
    if (transform_.kind == TransformKind::move) transform_.vector = glm::dvec3(0.0);
    reweigh(selection, proportional);
}

void Gesture::reweigh(const Selection& selection, const ProportionalSettings& proportional) {
    points_ = proportionalWeights(before_, selection, proportional);
    normals_.clear();
    if (transform_.kind != TransformKind::push) return;
    normals_.reserve(points_.size());
    for (const WeightedPoint& p : points_) normals_.push_back(grevilleNormal(before_, p.point));
}

Transform Gesture::plus(const glm::dvec3& delta) const {
    Transform t = transform_;
    t.vector += delta;
    return t;
}

Transform Gesture::plus(double amount) const {
    Transform t = transform_;
    t.amount += amount;
    return t;
}

ControlNet Gesture::apply(const Transform& transform, const NetSymmetry* symmetry) const {
    return applyTransform(before_, points_, transform, normals_, symmetry);
}

std::string Gesture::describeResult(const ControlNet& now) const {
    // Symmetric editing moves images of the gesture's points too: say how many moved in all.
    int changed = 0;
    for (int i = 0; i < now.pointCount(); ++i) changed += now.point(i) != before_.point(i) ? 1 : 0;
    const std::string images =
        std::size_t(changed) > points_.size() ? fmt::format(" ({} points in all, with the symmetric images)", changed) : "";
    if (points_.size() == 1) {
        const glm::vec3 p = now.point(points_.front().point);
        return fmt::format("{} point {} to ({:.3f}, {:.3f}, {:.3f}){}", pastTense(kind()), points_.front().point, p.x, p.y,
                           p.z, images);
    }
    const auto soft = std::size_t(
        std::count_if(points_.begin(), points_.end(), [](const WeightedPoint& p) { return p.weight < 1.0; }));
    const std::size_t firm = points_.size() - soft;
    return fmt::format("{} {} point{}{}{}", pastTense(kind()), firm, firm == 1 ? "" : "s",
                       soft ? fmt::format(" and {} softly", soft) : "", images);
}

void Gesture::accept(const Transform& transform) {
    transform_ = transform;
    moved_ = true;
}

}  // namespace donut::editor
