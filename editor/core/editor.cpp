#include "editor/core/editor.h"

#include "editor/core/view_geometry.h"

#include "engine/error.h"
#include "engine/net_file.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace donut::editor {

Editor::Editor(ControlNet net, EditorSettings settings, const Logger& log)
    : log_(log), settings_(std::move(settings)), net_(std::move(net)), selection_(net_.rows(), net_.cols()),
      level_(settings_.level),
      chosenLevel_(settings_.level),
      display_(DisplaySettings::fromConfig(settings_.config)) {
    display_.surface.exact = settings_.exactDraw;
    setMaxLevel(settings_.maxLevel);
    setLevel(settings_.level);
    frameCamera();
}

void Editor::say(LogLevel level, const std::string& message) {
    status_ = message;
    log_.log(level, message);
}

void Editor::sayMoved(const Gesture& gesture) {
    // A refusal during the move stays in view: it is why the points stopped.
    const std::string stopped = moveRefusal_.empty() ? "" : "; stopped, " + moveRefusal_;
    moveRefusal_.clear();
    say(LogLevel::info, gesture.describeResult(net_) + stopped);
}

std::string Editor::pointsLabel() const {
    return selection_.count() == 1 ? fmt::format("point {}", *selection_.points().begin())
                                   : fmt::format("{} points", selection_.count());
}

// --- selection

void Editor::select(std::optional<int> point) {
    if (point && (*point < 0 || *point >= net_.pointCount())) point.reset();
    if (point != selection_.active() || selection_.count() != (point ? 1 : 0)) finishEdits();
    selection_.only(point);
}


void Editor::toggleAt(glm::vec2 screen) {
    finishEdits();
    if (const auto point = pointUnder(screen)) selection_.toggle(*point);
    say(LogLevel::info, fmt::format("{} selected", selection_.count()));
}

void Editor::changeSelection(SelectionCommand command) {
    finishEdits();
    if (!apply(selection_, command))
        return say(LogLevel::info, fmt::format("{}: pick a point first (it names the row or column)", toString(command)));
    say(LogLevel::info, fmt::format("{}: {} selected", toString(command), selection_.count()));
}

void Editor::beginBox(glm::vec2 screen) {
    finishEdits();
    box_ = SelectionBox::begin(camera_, settings_.viewport, screen);
}

void Editor::finishBox(bool remove) {
    const auto rect = boxRect();
    box_.reset();
    if (!rect) return;
    selection_.set(pointsInRect(net_, camera_, settings_.viewport, *rect, display_.xray, [this] { return occluder(); }),
                   !remove);
    say(LogLevel::info, fmt::format("box {}: {} selected", remove ? "deselect" : "select", selection_.count()));
}

std::optional<int> Editor::pointUnder(glm::vec2 screen) const {
    const PickQuery query{screen, settings_.pickRadiusPixels, display_.xray};
    return pickControlPoint(net_, camera_, settings_.viewport, query, [this] { return occluder(); });
}

void Editor::hoverAt(std::optional<glm::vec2> screen) {
    if (!screen) {
        hovered_.reset();
        hoverKey_.reset();
        return;
    }
    // Called every frame: a resting pointer over an unchanged scene is not
    // picked again (picking casts rays against the surface).
    const HoverKey key{*screen, netRevision_, camera_.view(), camera_.fovDegrees(), settings_.viewport.width,
                       settings_.viewport.height, display_.xray};
    if (hoverKey_ && *hoverKey_ == key) return;
    hovered_ = pointUnder(*screen);
    hoverKey_ = key;
}

bool Editor::pickAt(glm::vec2 screen) {
    finishEdits();
    select(pointUnder(screen));
    return selection_.active().has_value();
}

const SurfaceRaycaster* Editor::occluder() const {
    if (!occluder_ || occluderRevision_ != netRevision_) {
        occluder_ = std::make_unique<SurfaceRaycaster>(net_, occluderLevel(net_));
        occluderRevision_ = netRevision_;
    }
    return occluder_.get();
}

Ray Editor::pointerRay(glm::vec2 screen) const {
    const Viewport& vp = settings_.viewport;
    return camera_.pixelRay(toPixel(screen, vp), std::max(vp.width, 1), std::max(vp.height, 1));
}

// --- editing

void Editor::commit(ControlNet before, const std::string& label) {
    history_.record(std::move(before), label);
    ++editRevision_;
}

void Editor::finishEdits() {
    finishGrab();
    endNudge();
    box_.reset();
}

bool Editor::beginGesture(TransformKind kind, const char* verb) {
    if (gesture_ && gesture_->kind() == kind) return true;
    finishGesture();
    if (selection_.empty()) {
        // Once per held key or typed value, not once per update.
        if (!saidNothingSelected_)
            say(LogLevel::info, fmt::format("{}: nothing selected (click a point, or Tab)", toString(kind)));
        saidNothingSelected_ = true;
        return false;
    }
    const Transform shape = transformShape(kind, pivotPoint(net_, selection_, pivot_), glm::dvec3(axisVector(axisLock_)),
                                           -glm::dvec3(cameraAxes(camera_).forward));
    gesture_.emplace(net_, selection_, proportional_, shape, fmt::format("{} {}", verb, pointsLabel()));
    return true;
}

bool Editor::advanceGesture(const Transform& transform) {
    try {
        net_ = gesture_->apply(transform, symmetry());
    } catch (const Error& e) {
        moveRefusal_ = fmt::format("move refused: {}", e.what());
        say(LogLevel::warning, moveRefusal_);
        return false;
    }
    gesture_->accept(transform);
    netRevision_ = nextNetRevision();
    return true;
}

void Editor::finishGesture() {
    if (!gesture_) return;
    Gesture g = std::move(*gesture_);
    gesture_.reset();
    if (!g.moved()) return;
    ControlNet before = g.before();
    commit(std::move(before), g.label());
    sayMoved(g);
}

bool Editor::beginGrab(glm::vec2 screen) {
    finishEdits();
    const auto point = pointUnder(screen);
    // Pressing on a selected point drags the whole selection; on another, that point alone.
    if (!point || !selection_.contains(*point)) select(point);
    if (!point || !beginGesture(TransformKind::move, "move")) return false;
    grab_.emplace(*point, net_.point(*point), cameraAxes(camera_).forward, screen, pointerRay(screen));
    return true;
}

void Editor::dragTo(glm::vec2 screen, bool fine) {
    if (!grab_) return;
    const float factor = fine ? settings_.fineFactor : 1.0f;
    const glm::vec3 delta = grab_->moveTo(pointerRay(screen), screen, axisLock_, net_.point(grab_->point()), factor);
    if (delta != glm::vec3(0.0f)) advanceGesture(gesture_->plus(glm::dvec3(delta)));
}

void Editor::dragDepth(float units, bool fine) {
    if (!grab_ || units == 0.0f) return;
    const glm::vec3 delta =
        grab_->depth(units * (fine ? settings_.fineFactor : 1.0f), axisLock_, pointerRay(grab_->lastScreen()));
    if (delta != glm::vec3(0.0f)) advanceGesture(gesture_->plus(glm::dvec3(delta)));
}

void Editor::finishGrab() {
    if (!grab_) return;
    grab_.reset();
    finishGesture();
}

void Editor::cancelGrab() {
    if (!grab_) return;
    if (gesture_->moved()) {
        net_ = gesture_->before();
        netRevision_ = nextNetRevision();
    }
    grab_.reset();
    gesture_.reset();
    say(LogLevel::info, "move canceled");
}

void Editor::nudge(const glm::vec3& cameraRelative, bool fine) {
    if (grab_ || cameraRelative == glm::vec3(0.0f)) return;
    const CameraAxes axes = cameraAxes(camera_);
    glm::vec3 delta = (axes.right * cameraRelative.x + axes.up * cameraRelative.y + axes.forward * cameraRelative.z) *
                      (fine ? settings_.fineFactor : 1.0f);
    if (axisLock_ != AxisLock::none) delta = axisVector(axisLock_) * glm::dot(delta, axisVector(axisLock_));
    if (delta != glm::vec3(0.0f)) holdStep(TransformKind::move, glm::dvec3(delta), 0.0);
}

void Editor::holdTransform(TransformKind kind, float amount) {
    if (grab_ || amount == 0.0f) return;
    holdStep(kind, glm::dvec3(0.0), kind == TransformKind::rotate ? glm::radians(double(amount)) : double(amount));
}

void Editor::holdStep(TransformKind kind, const glm::dvec3& delta, double amount) {
    const bool starting = !gesture_ || gesture_->kind() != kind;
    const bool move = kind == TransformKind::move;
    if (!beginGesture(kind, move ? "nudge" : toString(kind))) return;
    if (advanceGesture(move ? gesture_->plus(delta) : gesture_->plus(amount)) && starting)
        say(LogLevel::info, fmt::format("{} {} (release the keys to finish)", move ? "moving" : toString(kind), pointsLabel()));
}

void Editor::endNudge() {
    saidNothingSelected_ = false;
    if (!grab_) finishGesture();
}

bool Editor::runGesture(Gesture gesture, const Transform& transform) {
    finishEdits();
    gesture_.emplace(std::move(gesture));
    const bool done = advanceGesture(transform);
    finishGesture();
    return done;
}

bool Editor::transformSelection(TransformKind kind, const glm::vec3& vector, double amount) {
    finishEdits();
    if (kind == TransformKind::scale && !(amount > 0.0 && std::isfinite(amount))) {
        // Scales are e^a (so a soft edit can weigh them): no factor of 0 or below.
        say(LogLevel::warning, fmt::format("scale by {:g} refused: the factor must be above 0 (1 keeps the points)", amount));
        return false;
    }
    if (!beginGesture(kind, "typed")) return false;
    const Transform typed = typedTransform(gesture_->transform(), glm::dvec3(vector), amount);
    if (!std::isfinite(typed.amount)) return say(LogLevel::warning, "a typed value must give a finite transform"), false;
    return runGesture(std::move(*gesture_), typed);
}

void Editor::cyclePivot() {
    pivot_ = nextPivot(pivot_);
    say(LogLevel::info, fmt::format("pivot: {}", toString(pivot_)));
}

void Editor::setProportional(const ProportionalSettings& settings) {
    if (settings == proportional_) return;
    const bool onlyRadius = settings.on == proportional_.on && settings.falloff == proportional_.falloff &&
                            settings.distance == proportional_.distance;
    proportional_ = settings;
    proportional_.radius = std::clamp(settings.radius, ProportionalSettings::minRadius, ProportionalSettings::maxRadius);
    const std::string message = describe(proportional_);
    // A radius held on a key changes every frame: the log takes about one
    // line per wheel step's worth (x1.1) of change.
    status_ = message;
    if (!onlyRadius || std::abs(std::log(proportional_.radius / loggedRadius_)) >= 0.99 * std::log(1.1)) {
        say(LogLevel::info, message);
        loggedRadius_ = proportional_.radius;
    }
    if (!gesture_) return;
    gesture_->reweigh(selection_, proportional_);
    advanceGesture(gesture_->transform());
}

std::vector<WeightedPoint> Editor::softWeights() const {
    if (gesture_) return gesture_->points();
    return proportionalWeights(net_, selection_, proportional_);
}

bool Editor::refine(RefineDirection direction) {
    finishEdits();
    if (auto why = refinementRefusal(net_, direction); !why.empty()) {
        say(LogLevel::warning, "refine refused: " + why);
        return false;
    }
    ControlNet fine = refineNet(net_, direction);
    const double difference = refinementDifference(net_, fine, direction) / std::max(net_.extent(), 1e-30);
    const int before = direction == RefineDirection::rows ? net_.rows() : net_.cols();
    Selection kept = refinedSelection(selection_, direction);
    replaceNet(std::move(fine), fmt::format("refine {}", toString(direction)));
    selection_ = std::move(kept);
    refineDifference_ = difference;
    say(LogLevel::info, fmt::format("refined {}: {} -> {}; the surface moved at most {:.2g} of its extent (sampled)",
                                    toString(direction), before, 2 * before, difference));
    return true;
}

bool Editor::setPointPosition(int point, const glm::vec3& position) {
    if (point < 0 || point >= net_.pointCount()) return false;
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(position[k])) {
            say(LogLevel::warning, "a coordinate must be a finite number");
            return false;
        }
    Selection one(net_.rows(), net_.cols());
    one.only(point);
    Transform move{TransformKind::move, glm::dvec3(position - net_.point(point)), glm::dvec3(0.0), 1.0};
    if (!runGesture(Gesture(net_, one, {}, move, fmt::format("set point {}", point)), move)) return false;
    if (glm::length(net_.point(point) - position) > 1e-5f * float(std::max(net_.extent(), 1e-6)))
        say(LogLevel::info, fmt::format("point {} kept on its mirror plane(s) by symmetric editing", point));
    return true;
}

void Editor::toggleAxisLock(AxisLock axis) {
    axisLock_ = axisLock_ == axis ? AxisLock::none : axis;
    say(LogLevel::info, fmt::format("axis lock: {}", toString(axisLock_)));
}

bool Editor::setSymmetric(bool on) {
    if (!on) {
        if (symmetry_) say(LogLevel::info, "symmetric editing off");
        symmetry_.reset();
        return true;
    }
    return findSymmetry("symmetric editing refused: ");
}

bool Editor::findSymmetry(const char* refusal) {
    NetSymmetry found(net_);
    const bool wasOn = symmetry_.has_value();
    symmetry_.reset();
    if (found.trivial()) return say(LogLevel::warning, refusal + found.describe()), false;
    if (!wasOn) say(LogLevel::info, "symmetric editing on: " + found.describe());
    symmetry_ = std::move(found);
    return true;
}

void Editor::netReplaced() {
    netRevision_ = nextNetRevision();
    ++editRevision_;
    if (selection_.rows() != net_.rows() || selection_.cols() != net_.cols()) selection_.resize(net_.rows(), net_.cols());
    hovered_.reset();
    if (symmetry_) findSymmetry("symmetric editing turned off: ");
}

void Editor::undo() {
    finishEdits();
    const std::string label = history_.undo(net_, settings_.savePath);
    if (label.empty()) return say(LogLevel::info, "nothing to undo");
    netReplaced();
    say(LogLevel::info, "undid " + label);
}

void Editor::redo() {
    finishEdits();
    const std::string label = history_.redo(net_, settings_.savePath);
    if (label.empty()) return say(LogLevel::info, "nothing to redo");
    netReplaced();
    say(LogLevel::info, "redid " + label);
}

void Editor::replaceNet(ControlNet net, const std::string& label, std::optional<std::string> savePathBefore) {
    finishEdits();
    if (net == net_) return;
    history_.record(std::exchange(net_, std::move(net)), label, std::move(savePathBefore));
    netReplaced();
}

void Editor::resetNet() {
    replaceNet(ControlNet::defaultDonut(), "reset");
    say(LogLevel::info, "reset to the default donut");
}

bool Editor::save() { return saveAs(settings_.savePath); }

bool Editor::saveAs(const std::string& path) {
    finishEdits();
    try {
        saveNet(path, net_);
    } catch (const Error& e) {
        say(LogLevel::error, fmt::format("{}; the net is still here, unsaved", e.what()));
        return false;
    }
    settings_.savePath = path;
    savedRevision_ = editRevision_;
    say(LogLevel::info, fmt::format("saved {}", path));
    return true;
}

bool Editor::load(const std::string& path) {
    finishEdits();
    try {
        ControlNet loaded = loadNet(path);
        // Undone, the load gives back where the net was saved too (the file just loaded is not the old net's).
        replaceNet(std::move(loaded), "load " + path, settings_.savePath);
    } catch (const Error& e) {
        say(LogLevel::error, fmt::format("{}; keeping the current net", e.what()));
        return false;
    }
    settings_.savePath = path;
    savedRevision_ = editRevision_;
    say(LogLevel::info, fmt::format("loaded {} ({} x {} points)", path, net_.rows(), net_.cols()));
    return true;
}

// --- tessellation

void Editor::setMaxLevel(int level) {
    settings_.maxLevel = std::max(level, minLevel);
    // A finer net lowers N; once the net allows it again (an undo of the
    // refinement), N goes back to what was chosen.
    const int next = std::min(chosenLevel_, settings_.maxLevel);
    if (next < level_)
        say(LogLevel::warning, fmt::format("N lowered to {}, the maximum for this net", next));
    else if (next > level_ && next == chosenLevel_)
        say(LogLevel::info, fmt::format("N back to {}, as chosen (this net allows it again)", next));
    else if (next > level_)
        say(LogLevel::info, fmt::format("N raised to {}, the maximum for this net ({} chosen)", next, chosenLevel_));
    level_ = next;
}

bool Editor::setLevel(int level) {
    const int clamped = std::clamp(level, minLevel, settings_.maxLevel);
    if (clamped != level)
        say(LogLevel::info, fmt::format("N = {} is out of range; N stays within {} .. {}", level, minLevel, settings_.maxLevel));
    if (clamped != level_) say(LogLevel::info, fmt::format("tessellation level N = {}", clamped));
    level_ = chosenLevel_ = clamped;
    return clamped == level;
}

void Editor::levelRefused(int kept, const std::string& reason) {
    say(LogLevel::warning, fmt::format("N = {} refused: {}; keeping N = {}", level_, reason, kept));
    level_ = chosenLevel_ = kept;
}

// --- display and camera

void Editor::resetLightAndMaterial() {
    const DisplaySettings defaults = DisplaySettings::fromConfig(settings_.config);
    display_.surface.light = defaults.surface.light;
    display_.surface.material = defaults.surface.material;
    display_.surface.bump = defaults.surface.bump;
    display_.surface.bumpStrength = defaults.surface.bumpStrength;
}

void Editor::frameCamera() {
    const CameraSettings& c = settings_.config.camera;
    // The control points are what the user edits: frame them and the surface.
    BoundingSphere bounds = surfaceBounds(net_);
    for (const auto& p : net_.points()) bounds.radius = std::max(bounds.radius, glm::length(p - bounds.centre));
    camera_ = OrbitCamera::framing(bounds, c.yawDegrees, c.pitchDegrees, c.fovDegrees, settings_.viewport.aspect());
    if (c.distance > 0.0f) camera_.setDistance(c.distance);
    framedCamera_ = camera_;
}

void Editor::setViewport(const Viewport& viewport) {
    const bool reshaped = viewport.aspect() != settings_.viewport.aspect();
    settings_.viewport = viewport;
    if (reshaped && !viewport.empty() && camera_ == framedCamera_) frameCamera();
}

}  // namespace donut::editor
