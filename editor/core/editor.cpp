#include "editor/core/editor.h"

#include "engine/error.h"
#include "engine/net_file.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>

namespace donut::editor {

namespace {

struct CameraAxes {
    glm::vec3 right, up, forward;  // world space; forward points away from the eye
};

CameraAxes cameraAxes(const OrbitCamera& camera) {
    const glm::mat4 v = camera.view();
    return {{v[0][0], v[1][0], v[2][0]}, {v[0][1], v[1][1], v[2][1]}, {-v[0][2], -v[1][2], -v[2][2]}};
}

std::optional<glm::vec3> hitPlane(const Ray& ray, const glm::vec3& point, const glm::vec3& normal) {
    const double along = glm::dot(ray.direction, glm::dvec3(normal));
    if (std::abs(along) < 1e-9) return std::nullopt;  // the ray runs in the plane
    const double t = glm::dot(glm::dvec3(point) - ray.origin, glm::dvec3(normal)) / along;
    if (t <= 0.0) return std::nullopt;
    return glm::vec3(ray.origin + t * ray.direction);
}

// The parameter s of the point origin + s * axis closest to the ray.
std::optional<double> closestOnLine(const Ray& ray, const glm::vec3& origin, const glm::vec3& axis) {
    const glm::dvec3 a(axis), w = ray.origin - glm::dvec3(origin);
    const double b = glm::dot(a, ray.direction), d = glm::dot(a, w), e = glm::dot(ray.direction, w);
    const double denominator = 1.0 - b * b;  // both directions are unit
    if (denominator < 1e-6) return std::nullopt;  // the axis points along the ray
    return (d - b * e) / denominator;
}

}  // namespace

const char* toString(AxisLock lock) {
    switch (lock) {
        case AxisLock::none: return "free";
        case AxisLock::x: return "X";
        case AxisLock::y: return "Y";
        case AxisLock::z: return "Z";
    }
    return "?";
}

Editor::Editor(ControlNet net, EditorSettings settings, const Logger& log)
    : log_(log), settings_(std::move(settings)), net_(std::move(net)), level_(settings_.level),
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

void Editor::sayMoved(int point) {
    const glm::vec3 p = net_.point(point);
    // A refusal during the move stays in view: it is why the point stopped.
    const std::string stopped = moveRefusal_.empty() ? "" : "; stopped, " + moveRefusal_;
    moveRefusal_.clear();
    say(LogLevel::info, fmt::format("moved point {} to ({:.3f}, {:.3f}, {:.3f}){}", point, p.x, p.y, p.z, stopped));
}

// --- selection

void Editor::select(std::optional<int> point) {
    if (point && (*point < 0 || *point >= net_.pointCount())) point.reset();
    if (point != selected_) endNudge();
    selected_ = point;
}

void Editor::selectNext() { select(selected_ ? (*selected_ + 1) % net_.pointCount() : 0); }

void Editor::selectPrevious() {
    const int n = net_.pointCount();
    select(selected_ ? (*selected_ + n - 1) % n : n - 1);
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
    return selected_.has_value();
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
    const glm::vec2 pixel((screen.x + 1.0f) * 0.5f * float(vp.width), (1.0f - screen.y) * 0.5f * float(vp.height));
    return camera_.pixelRay(pixel, std::max(vp.width, 1), std::max(vp.height, 1));
}

glm::vec3 Editor::lockedAxis() const {
    switch (axisLock_) {
        case AxisLock::x: return {1, 0, 0};
        case AxisLock::y: return {0, 1, 0};
        case AxisLock::z: return {0, 0, 1};
        case AxisLock::none: break;
    }
    return glm::vec3(0.0f);
}

// --- editing

bool Editor::movePoint(int point, const glm::vec3& delta) {
    // On a copy: a move the net rule refuses (docs/nets.md: a coordinate
    // beyond 1e18, or every point on one spot) leaves the whole net as it was,
    // symmetric images included.
    ControlNet moved = net_;
    try {
        if (symmetry_) symmetry_->movePoint(moved, point, delta);
        else moved.setPoint(point, moved.point(point) + delta);
    } catch (const Error& e) {
        moveRefusal_ = fmt::format("move refused: {}", e.what());
        say(LogLevel::warning, moveRefusal_);
        return false;
    }
    net_ = std::move(moved);
    netRevision_ = nextNetRevision();
    return true;
}

void Editor::commit(ControlNet before, const std::string& label) {
    history_.record(std::move(before), label);
    ++editRevision_;
}

void Editor::finishEdits() {
    finishGrab();
    endNudge();
}

bool Editor::beginGrab(glm::vec2 screen) {
    finishEdits();
    select(pointUnder(screen));
    if (!selected_) return false;
    const glm::vec3 normal = cameraAxes(camera_).forward, point = net_.point(*selected_);
    grab_ = Grab{.point = *selected_,
                 .before = net_,
                 .planeNormal = normal,
                 .planePoint = point,
                 .lastScreen = screen,
                 .lastHit = hitPlane(pointerRay(screen), point, normal),
                 .lock = AxisLock::none,
                 .lineOrigin = point,
                 .lastParam = std::nullopt,
                 .moved = false};
    return true;
}

void Editor::dragTo(glm::vec2 screen, bool fine) {
    if (!grab_) return;
    Grab& g = *grab_;
    const float factor = fine ? settings_.fineFactor : 1.0f;
    const Ray ray = pointerRay(screen);
    g.lastScreen = screen;
    glm::vec3 delta(0.0f);
    if (axisLock_ != AxisLock::none) {
        // Along the locked world axis through the point: the spot on that
        // line nearest the pointer's ray.
        const glm::vec3 axis = lockedAxis();
        if (g.lock != axisLock_ || !g.lastParam) {
            g.lock = axisLock_;
            g.lineOrigin = net_.point(g.point);
            g.lastParam = closestOnLine(ray, g.lineOrigin, axis);
            return;
        }
        const auto param = closestOnLine(ray, g.lineOrigin, axis);
        if (!param) return;
        delta = axis * float((*param - *g.lastParam) * double(factor));
        g.lastParam = param;
    } else {
        if (g.lock != AxisLock::none) {  // a lock was just released: start again from here
            g.lock = AxisLock::none;
            g.planePoint = net_.point(g.point);
            g.lastHit = hitPlane(ray, g.planePoint, g.planeNormal);
            return;
        }
        const auto hit = hitPlane(ray, g.planePoint, g.planeNormal);
        if (!hit) return;
        if (!g.lastHit) {
            g.lastHit = hit;
            return;
        }
        delta = (*hit - *g.lastHit) * factor;
        g.lastHit = hit;
    }
    if (delta == glm::vec3(0.0f)) return;
    if (movePoint(g.point, delta)) g.moved = true;
}

void Editor::dragDepth(float units, bool fine) {
    if (!grab_ || units == 0.0f) return;
    Grab& g = *grab_;
    const float distance = units * (fine ? settings_.fineFactor : 1.0f);
    glm::vec3 delta = g.planeNormal * distance;
    if (axisLock_ != AxisLock::none) delta = lockedAxis() * glm::dot(delta, lockedAxis());
    // The plane moves with the point; the pointer's spot on it is found
    // again so the next drag does not jump.
    g.planePoint += g.planeNormal * distance;
    g.lastHit = hitPlane(pointerRay(g.lastScreen), g.planePoint, g.planeNormal);
    g.lastParam.reset();
    if (delta == glm::vec3(0.0f)) return;
    if (movePoint(g.point, delta)) g.moved = true;
}

void Editor::finishGrab() {
    if (!grab_) return;
    Grab g = std::move(*grab_);
    grab_.reset();
    if (g.moved) {
        commit(std::move(g.before), fmt::format("move point {}", g.point));
        sayMoved(g.point);
    }
}

void Editor::cancelGrab() {
    if (!grab_) return;
    if (grab_->moved) {
        net_ = std::move(grab_->before);
        netRevision_ = nextNetRevision();
    }
    grab_.reset();
    say(LogLevel::info, "move canceled");
}

void Editor::nudge(const glm::vec3& cameraRelative, bool fine) {
    if (grab_ || !selected_ || cameraRelative == glm::vec3(0.0f)) return;
    const CameraAxes axes = cameraAxes(camera_);
    glm::vec3 delta = (axes.right * cameraRelative.x + axes.up * cameraRelative.y + axes.forward * cameraRelative.z) *
                      (fine ? settings_.fineFactor : 1.0f);
    if (axisLock_ != AxisLock::none) delta = lockedAxis() * glm::dot(delta, lockedAxis());
    if (delta == glm::vec3(0.0f)) return;
    // The net before the nudge: copied once when it starts, not every frame.
    std::optional<ControlNet> before;
    if (!nudge_) before = net_;
    if (movePoint(*selected_, delta) && before) {
        nudge_ = Nudge{*selected_, std::move(*before)};
        say(LogLevel::info, fmt::format("moving point {} (release the keys to finish)", *selected_));
    }
}

void Editor::endNudge() {
    if (!nudge_) return;
    Nudge n = std::move(*nudge_);
    nudge_.reset();
    commit(std::move(n.before), fmt::format("nudge point {}", n.point));
    sayMoved(n.point);
}

bool Editor::setPointPosition(int point, const glm::vec3& position) {
    if (point < 0 || point >= net_.pointCount()) return false;
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(position[k])) {
            say(LogLevel::warning, "a coordinate must be a finite number");
            return false;
        }
    finishEdits();
    ControlNet before = net_;
    movePoint(point, position - net_.point(point));
    if (net_ == before) return false;
    commit(std::move(before), fmt::format("set point {}", point));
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
    NetSymmetry found(net_);
    if (found.trivial()) {
        symmetry_.reset();
        say(LogLevel::warning, "symmetric editing refused: " + found.describe());
        return false;
    }
    say(LogLevel::info, "symmetric editing on: " + found.describe());
    symmetry_ = std::move(found);
    return true;
}

void Editor::netReplaced() {
    netRevision_ = nextNetRevision();
    ++editRevision_;
    if (selected_ && *selected_ >= net_.pointCount()) selected_.reset();
    hovered_.reset();
    if (symmetry_) {
        NetSymmetry found(net_);
        if (found.trivial()) {
            symmetry_.reset();
            say(LogLevel::warning, "symmetric editing turned off: " + found.describe());
        } else {
            symmetry_ = std::move(found);
        }
    }
}

void Editor::undo() {
    finishEdits();
    const std::string label = history_.undo(net_);
    if (label.empty()) return say(LogLevel::info, "nothing to undo");
    netReplaced();
    say(LogLevel::info, "undid " + label);
}

void Editor::redo() {
    finishEdits();
    const std::string label = history_.redo(net_);
    if (label.empty()) return say(LogLevel::info, "nothing to redo");
    netReplaced();
    say(LogLevel::info, "redid " + label);
}

void Editor::replaceNet(ControlNet net, const std::string& label) {
    finishEdits();
    if (net == net_) return;
    history_.record(std::exchange(net_, std::move(net)), label);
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
        replaceNet(std::move(loaded), "load " + path);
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
    if (level_ > settings_.maxLevel) {
        level_ = settings_.maxLevel;
        say(LogLevel::warning, fmt::format("N lowered to {}, the maximum for this net", level_));
    }
}

bool Editor::setLevel(int level) {
    const int clamped = std::clamp(level, minLevel, settings_.maxLevel);
    if (clamped != level)
        say(LogLevel::info, fmt::format("N = {} is out of range; N stays within {} .. {}", level, minLevel, settings_.maxLevel));
    if (clamped != level_) say(LogLevel::info, fmt::format("tessellation level N = {}", clamped));
    level_ = clamped;
    return clamped == level;
}

void Editor::levelRefused(int kept, const std::string& reason) {
    say(LogLevel::warning, fmt::format("N = {} refused: {}; keeping N = {}", level_, reason, kept));
    level_ = kept;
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
}

}  // namespace donut::editor
