#pragma once
// Ray against the exact B-spline surface on the CPU: the nearest hit of a fine
// tessellation (level N per patch edge) gives a start (patch, u, v), then
// Newton's method on p(u, v) = origin + lambda * direction with the exact
// evaluateSurface() refines it, crossing patch seams as needed. Used for
// picking and as the reference for the renderer's tests.
#include "control_net.h"
#include "cpu_evaluator.h"
#include "orbit_camera.h"

#include <glm/vec3.hpp>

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

private:
    struct Tile {
        glm::dvec3 lo, hi;
        int ring0, tube0;  // first cell
    };
    std::optional<SurfaceHit> meshHit(const Ray& ray) const;
    bool refine(const Ray& ray, SurfaceHit& hit) const;

    ControlNet net_;
    SurfaceGrid grid_;
    std::vector<glm::dvec3> positions_;
    std::vector<Tile> tiles_;
};

}  // namespace donut
