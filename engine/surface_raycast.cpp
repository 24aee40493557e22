#include "surface_raycast.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace donut {

namespace {

constexpr int tileCells = 8;  // tiles of 8 x 8 cells, each with a bounding box

bool rayHitsBox(const Ray& ray, const glm::dvec3& lo, const glm::dvec3& hi, double maxDistance) {
    double t0 = 0.0, t1 = maxDistance;
    for (int k = 0; k < 3; ++k) {
        const double inv = 1.0 / ray.direction[k];  // +-inf for 0 is handled by the IEEE rules
        double a = (lo[k] - ray.origin[k]) * inv, b = (hi[k] - ray.origin[k]) * inv;
        if (std::isnan(a) || std::isnan(b)) {
            if (ray.origin[k] < lo[k] || ray.origin[k] > hi[k]) return false;
            continue;
        }
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1) return false;
    }
    return true;
}

// Moeller-Trumbore; returns the distance and barycentrics (b1, b2) of p1, p2.
bool rayTriangle(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, double& t,
                 double& b1, double& b2) {
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    const glm::dvec3 pv = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-300) return false;
    const double inv = 1.0 / det;
    const glm::dvec3 tv = ray.origin - p0;
    b1 = glm::dot(tv, pv) * inv;
    if (b1 < 0.0 || b1 > 1.0) return false;
    const glm::dvec3 qv = glm::cross(tv, e1);
    b2 = glm::dot(ray.direction, qv) * inv;
    if (b2 < 0.0 || b1 + b2 > 1.0) return false;
    t = glm::dot(e2, qv) * inv;
    return t > 0.0;
}

}  // namespace

SurfaceRaycaster::SurfaceRaycaster(const ControlNet& net, int level) : net_(net) {
    CpuEvaluator evaluator;
    evaluator.evaluate(net, level);
    grid_ = evaluator.samples().grid;
    positions_.reserve(grid_.vertexCount());
    for (const auto& p : evaluator.samples().positions) positions_.emplace_back(p);
    for (int ring0 = 0; ring0 < grid_.ringCount(); ring0 += tileCells)
        for (int tube0 = 0; tube0 < grid_.tubeCount(); tube0 += tileCells) {
            Tile tile{glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(-std::numeric_limits<double>::max()),
                      ring0, tube0};
            for (int a = ring0; a <= std::min(ring0 + tileCells, grid_.ringCount()); ++a)
                for (int b = tube0; b <= std::min(tube0 + tileCells, grid_.tubeCount()); ++b) {
                    const glm::dvec3& p = positions_[grid_.globalIndex(a, b)];
                    tile.lo = glm::min(tile.lo, p);
                    tile.hi = glm::max(tile.hi, p);
                }
            tiles_.push_back(tile);
        }
}

std::optional<SurfaceHit> SurfaceRaycaster::meshHit(const Ray& ray) const {
    double best = std::numeric_limits<double>::infinity();
    double bestS = 0.0, bestT = 0.0;  // donut-wide parameters in cells
    for (const Tile& tile : tiles_) {
        if (!rayHitsBox(ray, tile.lo, tile.hi, best)) continue;
        for (int a = tile.ring0; a < std::min(tile.ring0 + tileCells, grid_.ringCount()); ++a)
            for (int b = tile.tube0; b < std::min(tile.tube0 + tileCells, grid_.tubeCount()); ++b) {
                const glm::dvec3& p00 = positions_[grid_.globalIndex(a, b)];
                const glm::dvec3& p10 = positions_[grid_.globalIndex(a + 1, b)];
                const glm::dvec3& p11 = positions_[grid_.globalIndex(a + 1, b + 1)];
                const glm::dvec3& p01 = positions_[grid_.globalIndex(a, b + 1)];
                double t = 0, b1 = 0, b2 = 0;
                // Triangles (p00, p10, p11) and (p00, p11, p01), in cell coordinates.
                if (rayTriangle(ray, p00, p10, p11, t, b1, b2) && t < best) {
                    best = t;
                    bestS = a + b1 + b2;
                    bestT = b + b2;
                }
                if (rayTriangle(ray, p00, p11, p01, t, b1, b2) && t < best) {
                    best = t;
                    bestS = a + b1;
                    bestT = b + b1 + b2;
                }
            }
    }
    if (!std::isfinite(best)) return std::nullopt;
    SurfaceHit hit;
    hit.distance = best;
    const double span = grid_.span();
    const double s = std::min(bestS / span, double(grid_.rows) - 1e-12);
    const double t = std::min(bestT / span, double(grid_.cols) - 1e-12);
    hit.patch = {int(s), int(t)};
    hit.u = s - hit.patch.row;
    hit.v = t - hit.patch.col;
    return hit;
}

bool SurfaceRaycaster::refine(const Ray& ray, SurfaceHit& hit) const {
    // Newton on F(s, t, lambda) = p(s, t) - origin - lambda * direction, with
    // s = row + u, t = col + v donut-wide, so a step may cross a seam.
    double s = hit.patch.row + hit.u, t = hit.patch.col + hit.v, lambda = hit.distance;
    const double tolerance = 1e-12 * std::max(net_.extent(), 1.0);
    for (int iteration = 0; iteration < 12; ++iteration) {
        s = std::fmod(std::fmod(s, net_.rows()) + net_.rows(), net_.rows());
        t = std::fmod(std::fmod(t, net_.cols()) + net_.cols(), net_.cols());
        const PatchId patch{std::min(int(s), net_.rows() - 1), std::min(int(t), net_.cols() - 1)};
        const SurfacePoint sp = evaluateSurface(net_, patch, s - patch.row, t - patch.col);
        const glm::dvec3 F = sp.position - ray.origin - lambda * ray.direction;
        if (glm::length(F) < tolerance) {
            hit = {lambda, sp.position, patch, s - patch.row, t - patch.col, sp.tangentU, sp.tangentV, true};
            return lambda > 0.0;
        }
        const glm::dmat3 J(sp.tangentU, sp.tangentV, -ray.direction);  // columns
        if (std::abs(glm::determinant(J)) < 1e-300) return false;
        const glm::dvec3 step = glm::inverse(J) * F;
        s -= step.x;
        t -= step.y;
        lambda -= step.z;
    }
    return false;
}

std::optional<SurfaceHit> SurfaceRaycaster::cast(const Ray& ray) const {
    auto hit = meshHit(ray);
    if (!hit) return std::nullopt;
    SurfaceHit refined = *hit;
    // Newton starts within a cell of the answer; if it wanders off (grazing
    // rays) keep the mesh hit with its exact surface data.
    if (refine(ray, refined) && std::abs(refined.distance - hit->distance) < 0.05 * net_.extent()) return refined;
    const SurfacePoint sp = evaluateSurface(net_, hit->patch, hit->u, hit->v);
    hit->position = sp.position;
    hit->tangentU = sp.tangentU;
    hit->tangentV = sp.tangentV;
    return hit;
}

}  // namespace donut
