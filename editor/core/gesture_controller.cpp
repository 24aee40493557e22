#include "editor/core/gesture_controller.h"

#include "engine/base/error.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace donut::editor {

GestureController::GestureController(EditorDocument& document, SelectionController& selection, const EditorView& view,
                                     StatusLine& status, float fineFactor, std::function<void()> finishEdits)
    : document_(document), selection_(selection), view_(view), status_(status), fineFactor_(fineFactor),
      finishEdits_(std::move(finishEdits)) {}

void GestureController::sayMoved(const Gesture& gesture) {
    // A refusal during the move stays in view: it is why the points stopped.
    const std::string stopped = moveRefusal_.empty() ? "" : "; stopped, " + moveRefusal_;
    moveRefusal_.clear();
    status_.say(LogLevel::info, gesture.describeResult(net()) + stopped);
}

std::string GestureController::pointsLabel() const {
    return selected().count() == 1 ? fmt::format("point {}", *selected().points().begin())
                                   : fmt::format("{} points", selected().count());
}

void GestureController::finish() {
    finishGrab();
    endNudge();
}

namespace {

// `before` with the weights of `points` (and their symmetric images) times
// e^amount; throws donut::Error (the net rule's reason) for weights it refuses.
ControlNet weighted(const ControlNet& before, const std::vector<int>& points, double amount, const NetSymmetry* symmetry) {
    std::vector<float> weights(std::size_t(before.pointCount()));
    for (int i = 0; i < before.pointCount(); ++i) weights[std::size_t(i)] = before.weight(i);
    const double factor = std::exp(amount);
    for (int p : points) {
        const float w = float(double(before.weight(p)) * factor);
        for (int image : symmetry ? symmetry->imagesOf(p) : std::vector<int>{p}) weights[std::size_t(image)] = w;
    }
    return ControlNet(before.rows(), before.cols(), before.points(), before.uDirection(), before.vDirection(),
                      std::move(weights));
}

}  // namespace

bool GestureController::beginWeight(std::vector<int> points, const std::string& label) {
    if (weight_) return true;
    finishGesture();
    if (points.empty()) {
        if (!saidNothingSelected_) status_.say(LogLevel::info, "weight: nothing selected (click a point, or Tab)");
        saidNothingSelected_ = true;
        return false;
    }
    weight_ = WeightEdit{net(), std::move(points), 0.0, label, {}};
    return true;
}

bool GestureController::advanceWeight(double amount) {
    try {
        document_.update(weighted(weight_->before, weight_->points, amount, symmetry()));
    } catch (const Error& e) {
        const std::string refusal = fmt::format("weight refused: {}", e.what());
        if (refusal != weight_->refusal) status_.say(LogLevel::warning, refusal);  // once, not every frame it is held
        weight_->refusal = refusal;
        return false;
    }
    weight_->amount = amount;
    return true;
}

void GestureController::finishWeight() {
    if (!weight_) return;
    WeightEdit edit = std::move(*weight_);
    weight_.reset();
    if (edit.amount == 0.0) return;
    document_.commit(std::move(edit.before), edit.label);
    const int shown = selected().active().value_or(edit.points.front());
    const std::string stopped = edit.refusal.empty() ? "" : "; stopped, " + edit.refusal;
    status_.say(LogLevel::info, fmt::format("{}: weights x{:.4g}, point {} now weighs {:.4g}{}", edit.label,
                                            std::exp(edit.amount), shown, net().weight(shown), stopped));
}

void GestureController::holdWeight(float logAmount) {
    if (grab_ || logAmount == 0.0f) return;
    const bool starting = !weight_;
    if (!beginWeight(selected().points(), fmt::format("weight {}", pointsLabel()))) return;
    if (advanceWeight(weight_->amount + double(logAmount)) && starting)
        status_.say(LogLevel::info, fmt::format("weighting {} (release the keys to finish)", pointsLabel()));
}

bool GestureController::scaleWeights(double factor) {
    finishEdits_();
    if (!(factor > 0.0 && std::isfinite(factor))) {
        status_.say(LogLevel::warning,
                    fmt::format("weight x{:g} refused: the factor must be a finite number above 0 (1 keeps them)", factor));
        return false;
    }
    if (!beginWeight(selected().points(), fmt::format("weight {}", pointsLabel()))) return false;
    const bool done = advanceWeight(std::log(factor));
    finishWeight();
    return done;
}

bool GestureController::setPointWeight(int point, double weight) {
    finishEdits_();
    if (point < 0 || point >= net().pointCount()) return false;
    if (!(weight > 0.0 && std::isfinite(weight))) {
        status_.say(LogLevel::warning, fmt::format("weight {:g} refused: a weight must be a finite number above 0", weight));
        return false;
    }
    if (!beginWeight({point}, fmt::format("set weight of point {}", point))) return false;
    const bool done = advanceWeight(std::log(weight / double(net().weight(point))));
    finishWeight();
    return done;
}

bool GestureController::beginGesture(TransformKind kind, const char* verb) {
    if (gesture_ && gesture_->kind() == kind) return true;
    finishWeight();
    finishGesture();
    if (selected().empty()) {
        // Once per held key or typed value, not once per update.
        if (!saidNothingSelected_)
            status_.say(LogLevel::info, fmt::format("{}: nothing selected (click a point, or Tab)", toString(kind)));
        saidNothingSelected_ = true;
        return false;
    }
    const Transform shape = transformShape(kind, pivotPoint(net(), selected(), pivot_), glm::dvec3(axisVector(axisLock_)),
                                           -glm::dvec3(cameraAxes(view_.camera()).forward));
    gesture_.emplace(net(), selected(), proportional_, shape, fmt::format("{} {}", verb, pointsLabel()));
    return true;
}

bool GestureController::advanceGesture(const Transform& transform) {
    try {
        document_.update(gesture_->apply(transform, symmetry()));
    } catch (const Error& e) {
        moveRefusal_ = fmt::format("move refused: {}", e.what());
        status_.say(LogLevel::warning, moveRefusal_);
        return false;
    }
    gesture_->accept(transform);
    return true;
}

void GestureController::finishGesture() {
    if (!gesture_) return;
    Gesture g = std::move(*gesture_);
    gesture_.reset();
    if (!g.moved()) return;
    ControlNet before = g.before();
    document_.commit(std::move(before), g.label());
    sayMoved(g);
}

bool GestureController::beginGrab(glm::vec2 screen) {
    finishEdits_();
    const auto point = selection_.pointUnder(screen);
    // Pressing on a selected point drags the whole selection; on another, that point alone.
    if (!point || !selected().contains(*point)) selection_.select(point);
    if (!point || !beginGesture(TransformKind::move, "move")) return false;
    grab_.emplace(*point, net().point(*point), cameraAxes(view_.camera()).forward, screen, view_.pointerRay(screen));
    return true;
}

void GestureController::dragTo(glm::vec2 screen, bool fine) {
    if (!grab_) return;
    const float factor = fine ? fineFactor_ : 1.0f;
    const glm::vec3 delta =
        grab_->moveTo(view_.pointerRay(screen), screen, axisLock_, net().point(grab_->point()), factor);
    if (delta != glm::vec3(0.0f)) advanceGesture(gesture_->plus(glm::dvec3(delta)));
}

void GestureController::dragDepth(float units, bool fine) {
    if (!grab_ || units == 0.0f) return;
    const glm::vec3 delta =
        grab_->depth(units * (fine ? fineFactor_ : 1.0f), axisLock_, view_.pointerRay(grab_->lastScreen()));
    if (delta != glm::vec3(0.0f)) advanceGesture(gesture_->plus(glm::dvec3(delta)));
}

void GestureController::finishGrab() {
    if (!grab_) return;
    grab_.reset();
    finishGesture();
}

void GestureController::cancelGrab() {
    if (!grab_) return;
    if (gesture_->moved()) document_.update(gesture_->before());
    grab_.reset();
    gesture_.reset();
    status_.say(LogLevel::info, "move canceled");
}

void GestureController::nudge(const glm::vec3& cameraRelative, bool fine) {
    if (grab_ || cameraRelative == glm::vec3(0.0f)) return;
    const CameraAxes axes = cameraAxes(view_.camera());
    glm::vec3 delta = (axes.right * cameraRelative.x + axes.up * cameraRelative.y + axes.forward * cameraRelative.z) *
                      (fine ? fineFactor_ : 1.0f);
    if (axisLock_ != AxisLock::none) delta = axisVector(axisLock_) * glm::dot(delta, axisVector(axisLock_));
    if (delta != glm::vec3(0.0f)) holdStep(TransformKind::move, glm::dvec3(delta), 0.0);
}

void GestureController::holdTransform(TransformKind kind, float amount) {
    if (grab_ || amount == 0.0f) return;
    holdStep(kind, glm::dvec3(0.0), kind == TransformKind::rotate ? glm::radians(double(amount)) : double(amount));
}

void GestureController::holdStep(TransformKind kind, const glm::dvec3& delta, double amount) {
    const bool starting = !gesture_ || gesture_->kind() != kind;
    const bool move = kind == TransformKind::move;
    if (!beginGesture(kind, move ? "nudge" : toString(kind))) return;
    if (advanceGesture(move ? gesture_->plus(delta) : gesture_->plus(amount)) && starting)
        status_.say(LogLevel::info, fmt::format("{} {} (release the keys to finish)", move ? "moving" : toString(kind),
                                                pointsLabel()));
}

void GestureController::endNudge() {
    saidNothingSelected_ = false;
    finishWeight();
    if (!grab_) finishGesture();
}

bool GestureController::runGesture(Gesture gesture, const Transform& transform) {
    finishEdits_();
    gesture_.emplace(std::move(gesture));
    const bool done = advanceGesture(transform);
    finishGesture();
    return done;
}

bool GestureController::transformSelection(TransformKind kind, const glm::vec3& vector, double amount) {
    finishEdits_();
    if (kind == TransformKind::scale && !(amount > 0.0 && std::isfinite(amount))) {
        // Scales are e^a (so a soft edit can weigh them): no factor of 0 or below.
        status_.say(LogLevel::warning,
                    fmt::format("scale by {:g} refused: the factor must be above 0 (1 keeps the points)", amount));
        return false;
    }
    if (!beginGesture(kind, "typed")) return false;
    const Transform typed = typedTransform(gesture_->transform(), glm::dvec3(vector), amount);
    if (!std::isfinite(typed.amount))
        return status_.say(LogLevel::warning, "a typed value must give a finite transform"), false;
    return runGesture(std::move(*gesture_), typed);
}

bool GestureController::setPointPosition(int point, const glm::vec3& position) {
    if (point < 0 || point >= net().pointCount()) return false;
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(position[k])) {
            status_.say(LogLevel::warning, "a coordinate must be a finite number");
            return false;
        }
    Selection one(net().rows(), net().cols());
    one.only(point);
    Transform move{TransformKind::move, glm::dvec3(position - net().point(point)), glm::dvec3(0.0), 1.0};
    if (!runGesture(Gesture(net(), one, {}, move, fmt::format("set point {}", point)), move)) return false;
    if (glm::length(net().point(point) - position) > 1e-5f * float(std::max(net().extent(), 1e-6)))
        status_.say(LogLevel::info, fmt::format("point {} kept on its mirror plane(s) by symmetric editing", point));
    return true;
}

void GestureController::cyclePivot() {
    pivot_ = nextPivot(pivot_);
    status_.say(LogLevel::info, fmt::format("pivot: {}", toString(pivot_)));
}

void GestureController::setProportional(const ProportionalSettings& settings) {
    if (settings == proportional_) return;
    const bool onlyRadius = settings.on == proportional_.on && settings.falloff == proportional_.falloff &&
                            settings.distance == proportional_.distance;
    proportional_ = settings;
    proportional_.radius = std::clamp(settings.radius, ProportionalSettings::minRadius, ProportionalSettings::maxRadius);
    const std::string message = describe(proportional_);
    // A radius held on a key changes every frame: the log takes about one
    // line per wheel step's worth (x1.1) of change.
    status_.show(message);
    if (!onlyRadius || std::abs(std::log(proportional_.radius / loggedRadius_)) >= 0.99 * std::log(1.1)) {
        status_.say(LogLevel::info, message);
        loggedRadius_ = proportional_.radius;
    }
    if (!gesture_) return;
    gesture_->reweigh(selected(), proportional_);
    advanceGesture(gesture_->transform());
}

std::vector<WeightedPoint> GestureController::softWeights() const {
    if (gesture_) return gesture_->points();
    return proportionalWeights(net(), selected(), proportional_);
}

void GestureController::toggleAxisLock(AxisLock axis) {
    axisLock_ = axisLock_ == axis ? AxisLock::none : axis;
    status_.say(LogLevel::info, fmt::format("axis lock: {}", toString(axisLock_)));
}

bool GestureController::setSymmetric(bool on) {
    if (!on) {
        if (symmetry_) status_.say(LogLevel::info, "symmetric editing off");
        symmetry_.reset();
        return true;
    }
    return findSymmetry("symmetric editing refused: ");
}

void GestureController::netReplaced() {
    if (symmetry_) findSymmetry("symmetric editing turned off: ");
}

bool GestureController::findSymmetry(const char* refusal) {
    NetSymmetry found(net());
    const bool wasOn = symmetry_.has_value();
    symmetry_.reset();
    if (found.trivial()) return status_.say(LogLevel::warning, refusal + found.describe()), false;
    if (!wasOn) status_.say(LogLevel::info, "symmetric editing on: " + found.describe());
    symmetry_ = std::move(found);
    return true;
}

}  // namespace donut::editor
