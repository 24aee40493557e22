#include "engine/scene/surface_raycast.h"

#include "engine/surface/nurbs_grid.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace donut {

namespace {

constexpr int tileCells = 8;  // tiles of 8 x 8 cells, each with a bounding box

// Where the ray enters the box within [0, maxDistance]; infinite when it does not.
double boxEntry(const Ray& ray, const glm::dvec3& lo, const glm::dvec3& hi, double maxDistance) {
    constexpr double miss = std::numeric_limits<double>::infinity();
    double t0 = 0.0, t1 = maxDistance;
    for (int k = 0; k < 3; ++k) {
        const double inv = 1.0 / ray.direction[k];  // +-inf for 0 is handled by the IEEE rules
        double a = (lo[k] - ray.origin[k]) * inv, b = (hi[k] - ray.origin[k]) * inv;
        if (std::isnan(a) || std::isnan(b)) {
            if (ray.origin[k] < lo[k] || ray.origin[k] > hi[k]) return miss;
            continue;
        }
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1) return miss;
    }
    return t0;
}

constexpr int leafTiles = 4;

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
    if (net.uniformPeriodic()) {
        CpuEvaluator evaluator;
        evaluator.evaluate(net, level);
        grid_ = evaluator.samples().grid;
        for (const auto& p : evaluator.samples().positions) positions_.emplace_back(p);
    } else {
        bases_ = std::make_shared<const NetBases>(net);
        const SurfaceSamples samples = evaluateNetGrid(net, level);
        grid_ = samples.grid;
        for (const auto& p : samples.positions) positions_.emplace_back(p);
    }
    // Cells, not vertices: an open direction has one vertex row more than cells.
    for (int ring0 = 0; ring0 < grid_.ringCells(); ring0 += tileCells)
        for (int tube0 = 0; tube0 < grid_.tubeCells(); tube0 += tileCells) {
            Tile tile{glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(-std::numeric_limits<double>::max()),
                      ring0, tube0};
            for (int a = ring0; a <= std::min(ring0 + tileCells, grid_.ringCells()); ++a)
                for (int b = tube0; b <= std::min(tube0 + tileCells, grid_.tubeCells()); ++b) {
                    const glm::dvec3& p = positions_[grid_.globalIndex(a, b)];
                    tile.lo = glm::min(tile.lo, p);
                    tile.hi = glm::max(tile.hi, p);
                }
            tiles_.push_back(tile);
        }
    tileOrder_.resize(tiles_.size());
    for (std::size_t k = 0; k < tiles_.size(); ++k) tileOrder_[k] = int(k);
    nodes_.reserve(2 * tiles_.size() / leafTiles + 2);
    buildTree(tileOrder_, 0, int(tiles_.size()));
}

int SurfaceRaycaster::buildTree(std::vector<int>& order, int first, int count) {
    const int index = int(nodes_.size());
    nodes_.push_back({glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(-std::numeric_limits<double>::max())});
    glm::dvec3 lo = nodes_[std::size_t(index)].lo, hi = nodes_[std::size_t(index)].hi;
    for (int k = first; k < first + count; ++k) {
        lo = glm::min(lo, tiles_[std::size_t(order[std::size_t(k)])].lo);
        hi = glm::max(hi, tiles_[std::size_t(order[std::size_t(k)])].hi);
    }
    nodes_[std::size_t(index)].lo = lo;
    nodes_[std::size_t(index)].hi = hi;
    if (count <= leafTiles) {
        nodes_[std::size_t(index)].first = first;
        nodes_[std::size_t(index)].count = count;
        return index;
    }
    // Halves by the tiles' centres along the box's longest axis.
    const glm::dvec3 size = hi - lo;
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
    const auto centre = [&](int tile) { return tiles_[std::size_t(tile)].lo[axis] + tiles_[std::size_t(tile)].hi[axis]; };
    const auto begin = order.begin() + first;
    std::nth_element(begin, begin + count / 2, begin + count, [&](int a, int b) { return centre(a) < centre(b); });
    const int left = buildTree(order, first, count / 2);
    const int right = buildTree(order, first + count / 2, count - count / 2);
    nodes_[std::size_t(index)].left = left;
    nodes_[std::size_t(index)].right = right;
    return index;
}

void SurfaceRaycaster::hitTile(const Ray& ray, int tileIndex, Nearest& nearest) const {
    const Tile& tile = tiles_[std::size_t(tileIndex)];
    if (!std::isfinite(boxEntry(ray, tile.lo, tile.hi, nearest.distance))) return;
    const auto take = [&](double t, int cell, double s, double tt) {
        const bool earlier = nearest.tile < 0 || tileIndex < nearest.tile || (tileIndex == nearest.tile && cell < nearest.cell);
        if (t < nearest.distance || (t == nearest.distance && earlier)) nearest = {t, tileIndex, cell, s, tt};
    };
    int cell = 0;
    for (int a = tile.ring0; a < std::min(tile.ring0 + tileCells, grid_.ringCells()); ++a)
        for (int b = tile.tube0; b < std::min(tile.tube0 + tileCells, grid_.tubeCells()); ++b, cell += 2) {
            const glm::dvec3& p00 = positions_[grid_.globalIndex(a, b)];
            const glm::dvec3& p10 = positions_[grid_.globalIndex(a + 1, b)];
            const glm::dvec3& p11 = positions_[grid_.globalIndex(a + 1, b + 1)];
            const glm::dvec3& p01 = positions_[grid_.globalIndex(a, b + 1)];
            double t = 0, b1 = 0, b2 = 0;
            // Triangles (p00, p10, p11) and (p00, p11, p01), in cell coordinates.
            if (rayTriangle(ray, p00, p10, p11, t, b1, b2)) take(t, cell, a + b1 + b2, b + b2);
            if (rayTriangle(ray, p00, p11, p01, t, b1, b2)) take(t, cell + 1, a + b1, b + b1 + b2);
        }
}

std::optional<SurfaceHit> SurfaceRaycaster::meshHit(const Ray& ray, bool useTree) const {
    Nearest nearest{std::numeric_limits<double>::infinity()};
    if (!useTree) {
        for (int tile = 0; tile < int(tiles_.size()); ++tile) hitTile(ray, tile, nearest);
    } else if (!nodes_.empty()) {
        // Depth first, the nearer child first; a box entered beyond the nearest hit is skipped.
        std::vector<int> stack{0};
        while (!stack.empty()) {
            const Node& node = nodes_[std::size_t(stack.back())];
            stack.pop_back();
            if (!std::isfinite(boxEntry(ray, node.lo, node.hi, nearest.distance))) continue;
            if (node.count > 0) {
                for (int k = node.first; k < node.first + node.count; ++k) hitTile(ray, tileOrder_[std::size_t(k)], nearest);
                continue;
            }
            const Node& left = nodes_[std::size_t(node.left)];
            const Node& right = nodes_[std::size_t(node.right)];
            const bool leftFirst = boxEntry(ray, left.lo, left.hi, nearest.distance) <=
                                   boxEntry(ray, right.lo, right.hi, nearest.distance);
            stack.push_back(leftFirst ? node.right : node.left);
            stack.push_back(leftFirst ? node.left : node.right);
        }
    }
    if (nearest.tile < 0) return std::nullopt;
    SurfaceHit hit;
    hit.distance = nearest.distance;
    const double span = grid_.span();
    const double s = std::min(nearest.s / span, double(grid_.rows) - 1e-12);
    const double t = std::min(nearest.t / span, double(grid_.cols) - 1e-12);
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
    const int rows = grid_.rows, cols = grid_.cols;  // patches (the net's rows and cols for the seed's kind)
    for (int iteration = 0; iteration < 12; ++iteration) {
        // Periodic: wrap over the seam; open: stop at the boundary.
        s = grid_.openRing ? std::clamp(s, 0.0, double(rows)) : std::fmod(std::fmod(s, rows) + rows, rows);
        t = grid_.openTube ? std::clamp(t, 0.0, double(cols)) : std::fmod(std::fmod(t, cols) + cols, cols);
        const PatchId patch{std::min(int(s), rows - 1), std::min(int(t), cols - 1)};
        const SurfacePoint sp = surfaceAt(patch, s - patch.row, t - patch.col);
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

SurfacePoint SurfaceRaycaster::surfaceAt(PatchId patch, double u, double v) const {
    if (!bases_) return evaluateSurface(net_, patch, u, v);
    const NurbsSample n = evaluateNurbs(net_, *bases_, patch, u, v);
    SurfacePoint sp;
    sp.position = n.position;
    sp.tangentU = n.du;
    sp.tangentV = n.dv;
    return sp;
}

std::optional<SurfaceHit> SurfaceRaycaster::cast(const Ray& ray) const { return refined(ray, meshHit(ray, true)); }

std::optional<SurfaceHit> SurfaceRaycaster::castExhaustive(const Ray& ray) const {
    return refined(ray, meshHit(ray, false));
}

std::optional<SurfaceHit> SurfaceRaycaster::refined(const Ray& ray, std::optional<SurfaceHit> hit) const {
    if (!hit) return std::nullopt;
    SurfaceHit refined = *hit;
    // Newton starts within a cell of the answer; if it wanders off (grazing
    // rays) keep the mesh hit with its exact surface data.
    if (refine(ray, refined) && std::abs(refined.distance - hit->distance) < 0.05 * net_.extent()) return refined;
    const SurfacePoint sp = surfaceAt(hit->patch, hit->u, hit->v);
    hit->position = sp.position;
    hit->tangentU = sp.tangentU;
    hit->tangentV = sp.tangentV;
    return hit;
}

}  // namespace donut
