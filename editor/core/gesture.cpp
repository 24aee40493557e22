#include "editor/core/gesture.h"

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

void Gesture::accept(const Transform& transform) {
    transform_ = transform;
    moved_ = true;
}

}  // namespace donut::editor
