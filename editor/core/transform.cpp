#include "editor/core/transform.h"

#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/net_refine.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/robust_normal.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace donut::editor {

const char* toString(Pivot pivot) {
    switch (pivot) {
        case Pivot::median: return "median";
        case Pivot::active: return "active point";
        case Pivot::origin: return "world origin";
    }
    return "?";
}

Pivot nextPivot(Pivot pivot) {
    switch (pivot) {
        case Pivot::median: return Pivot::active;
        case Pivot::active: return Pivot::origin;
        case Pivot::origin: return Pivot::median;
    }
    return Pivot::median;
}

glm::dvec3 pivotPoint(const ControlNet& net, const Selection& selection, Pivot pivot) {
    if (pivot == Pivot::origin) return glm::dvec3(0.0);
    if (pivot == Pivot::active && selection.active()) return glm::dvec3(net.point(*selection.active()));
    glm::dvec3 sum(0.0);
    const std::vector<int> points = selection.points();
    for (int p : points) sum += glm::dvec3(net.point(p));
    return points.empty() ? sum : sum / double(points.size());
}

const char* toString(TransformKind kind) {
    switch (kind) {
        case TransformKind::move: return "move";
        case TransformKind::rotate: return "rotate";
        case TransformKind::scale: return "scale";
        case TransformKind::push: return "push";
    }
    return "?";
}

const char* pastTense(TransformKind kind) {
    switch (kind) {
        case TransformKind::move: return "moved";
        case TransformKind::rotate: return "rotated";
        case TransformKind::scale: return "scaled";
        case TransformKind::push: return "pushed";
    }
    return "?";
}

namespace {

// Rodrigues' formula: v turned by `angle` about the unit `axis`.
glm::dvec3 rotated(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1.0 - c));
}

}  // namespace

Transform transformShape(TransformKind kind, const glm::dvec3& pivot, const glm::dvec3& lockedAxis,
                         const glm::dvec3& viewAxis) {
    Transform t{kind, glm::dvec3(0.0), pivot, 0.0};
    if (kind == TransformKind::rotate) t.vector = lockedAxis != glm::dvec3(0.0) ? lockedAxis : viewAxis;
    if (kind == TransformKind::scale) t.vector = lockedAxis;
    return t;
}

Transform typedTransform(const Transform& shape, const glm::dvec3& vector, double amount) {
    Transform t = shape;
    const bool given = vector != glm::dvec3(0.0);
    switch (t.kind) {
        case TransformKind::move: t.vector = vector, t.amount = 1.0; break;
        case TransformKind::rotate: t.amount = glm::radians(amount); break;
        case TransformKind::scale: t.amount = amount > 0.0 ? std::log(amount) : std::nan(""); break;
        case TransformKind::push: t.amount = amount; break;
    }
    if (given && (t.kind == TransformKind::rotate || t.kind == TransformKind::scale)) t.vector = glm::normalize(vector);
    return t;
}

glm::dvec3 transformed(const Transform& t, const glm::dvec3& point, const glm::dvec3& normal, double weight) {
    const double amount = t.amount * weight;
    const glm::dvec3 offset = point - t.pivot;
    switch (t.kind) {
        case TransformKind::move: return point + t.vector * amount;
        case TransformKind::rotate: return t.pivot + rotated(offset, t.vector, amount);
        case TransformKind::scale: {
            const double factor = std::exp(amount);
            if (t.vector == glm::dvec3(0.0)) return t.pivot + offset * factor;
            return point + t.vector * (glm::dot(offset, t.vector) * (factor - 1.0));
        }
        case TransformKind::push: return point + normal * amount;
    }
    return point;
}

glm::dvec3 grevilleNormal(const ControlNet& net, int point) {
    const int r = point / net.cols(), c = point % net.cols();
    if (!net.uniformPeriodic()) {
        // Any net: the surface at the point's Greville abscissae (t_{k-2} + t_{k-1} + t_k) / 3.
        const auto abscissa = [](const SplineDirection& d, int points, int k) {
            const std::vector<double> t = breakpoints(d, points);
            return (extendedKnot(t, d.closure, k - 2) + extendedKnot(t, d.closure, k - 1) + extendedKnot(t, d.closure, k)) / 3.0;
        };
        const auto [row, u] = patchAtParameter(net, RefineDirection::rows, abscissa(net.uDirection(), net.rows(), r));
        const auto [col, v] = patchAtParameter(net, RefineDirection::cols, abscissa(net.vDirection(), net.cols(), c));
        const NurbsSample s = evaluateNurbs(net, {row, col}, u, v);
        return glm::dvec3(crossDirection(glm::vec3(s.du), glm::vec3(s.dv)));
    }
    const PatchId patch{(r - 1 + net.rows()) % net.rows(), (c - 1 + net.cols()) % net.cols()};
    const SurfacePoint s = evaluateSurface(net, patch, 0.0, 0.0);
    return glm::dvec3(crossDirection(glm::vec3(s.tangentU), glm::vec3(s.tangentV)));
}

ControlNet applyTransform(const ControlNet& before, const std::vector<WeightedPoint>& points, const Transform& transform,
                          const std::vector<glm::dvec3>& normals, const NetSymmetry* symmetry) {
    ControlNet net = before;
    std::vector<std::uint8_t> moved(std::size_t(before.pointCount()), 0);
    for (std::size_t k = 0; k < points.size(); ++k) {
        const int p = points[k].point;
        if (moved[std::size_t(p)]) continue;
        const glm::dvec3 from(before.point(p));
        const glm::dvec3 normal = k < normals.size() ? normals[k] : glm::dvec3(0.0);
        const glm::vec3 to(transformed(transform, from, normal, points[k].weight));
        if (symmetry == nullptr || symmetry->trivial()) {
            net.setPoint(p, to);
            moved[std::size_t(p)] = 1;
            continue;
        }
        symmetry->movePoint(net, p, to - before.point(p));
        for (int image : symmetry->imagesOf(p)) moved[std::size_t(image)] = 1;
    }
    return net;
}

}  // namespace donut::editor
