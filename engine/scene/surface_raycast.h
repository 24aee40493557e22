#pragma once
// Ray against the exact B-spline surface on the CPU: the nearest hit of a fine
// tessellation (level N per patch edge) gives a start (patch, u, v), then
// Newton's method on p(u, v) = origin + lambda * direction with the exact
// evaluateSurface() refines it, crossing patch seams as needed. Used for
// picking and as the reference for the renderer's tests. Any kind of net:
// the seed's through the CPU evaluator, the others through the exact NURBS
// path (nurbs_grid.h, nurbs_evaluator.h), stopping at open boundaries.
#include "engine/scene/orbit_camera.h"
#include "engine/surface/control_net.h"
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/nurbs_evaluator.h"

#include <glm/vec3.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace donut {

struct SurfaceHit {
    double distance = 0.0;  // along the (unit) ray direction
    glm::dvec3 position{0.0};
    PatchId patch;
    double u = 0.0, v = 0.0;
    glm::dvec3 tangentU{0.0}, tangentV{0.0};
    bool refined = false;  // Newton converged (else the mesh hit is returned)
};

class SurfaceRaycaster {
public:
    static constexpr int defaultLevel = 33;

    // Tessellates the net once; cast() may then be called many times.
    explicit SurfaceRaycaster(const ControlNet& net, int level = defaultLevel);

    std::optional<SurfaceHit> cast(const Ray& ray) const;
    // The same answer from every tile in order, no hierarchy: the reference
    // the hierarchy is tested against.
    std::optional<SurfaceHit> castExhaustive(const Ray& ray) const;

private:
    struct Tile {
        glm::dvec3 lo, hi;
        int ring0, tube0;  // first cell
    };
    // A box over tiles_[first, first + count) of tileOrder_ (a leaf), or over its two children.
    struct Node {
        glm::dvec3 lo, hi;
        int first = 0, count = 0;  // a leaf when count > 0
        int left = -1, right = -1;
    };
    // The nearest mesh hit so far; equal distances keep the tile, then the
    // cell and triangle, that comes first, whatever order tiles are visited in.
    struct Nearest {
        double distance;
        int tile = -1, cell = 0;
        double s = 0.0, t = 0.0;  // donut-wide parameters in cells
    };
    int buildTree(std::vector<int>& order, int first, int count);
    void hitTile(const Ray& ray, int tile, Nearest& nearest) const;
    std::optional<SurfaceHit> meshHit(const Ray& ray, bool useTree) const;
    std::optional<SurfaceHit> refined(const Ray& ray, std::optional<SurfaceHit> hit) const;
    bool refine(const Ray& ray, SurfaceHit& hit) const;
    // The exact surface at a patch's local parameters.
    SurfacePoint surfaceAt(PatchId patch, double u, double v) const;

    ControlNet net_;
    std::shared_ptr<const NetBases> bases_;  // nets other than the seed's kind
    SurfaceGrid grid_;
    std::vector<glm::dvec3> positions_;
    std::vector<Tile> tiles_;
    std::vector<int> tileOrder_;  // tile indices, leaf by leaf
    std::vector<Node> nodes_;     // nodes_[0] is the root
};

}  // namespace donut
