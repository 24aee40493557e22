#pragma once
// Surface evaluation on the CPU. evaluateSurface() is the exact (double)
// formula of the seed at one (patch, u, v); CpuEvaluator fills a whole grid
// with the same call shape as the GPU EvaluatePass.
#include "engine/surface/control_net.h"
#include "engine/surface/surface_samples.h"

#include <glm/vec3.hpp>

namespace donut {

struct SurfacePoint {
    glm::dvec3 position{0.0};
    glm::dvec3 tangentU{0.0};  // formula (2)
    glm::dvec3 tangentV{0.0};  // formula (3)
};

struct SurfaceSecondDerivatives {
    glm::dvec3 uu{0.0}, uv{0.0}, vv{0.0};
};

SurfacePoint evaluateSurface(const ControlNet& net, PatchId patch, double u, double v);
SurfaceSecondDerivatives evaluateSecondDerivatives(const ControlNet& net, PatchId patch, double u, double v);

// The position and tangents of the global grid vertex (ring, tube): the
// parameters the GPU pass uses for it.
SurfacePoint evaluateGridVertex(const ControlNet& net, const SurfaceGrid& grid, int ring, int tube);

class CpuEvaluator {
public:
    // Evaluates every vertex of the net's grid at `level` (see SurfaceGrid):
    // the seed's kind by its own tables, any other net by evaluateNetGrid
    // (engine/surface/nurbs_grid.h, exact, open where clamped).
    void evaluate(const ControlNet& net, int level);
    const SurfaceSamples& samples() const { return samples_; }

private:
    SurfaceSamples samples_;
};

}  // namespace donut
