#pragma once
// The level the draw uses, apart from the evaluated level N: a stride through
// the evaluated grid, taken from the divisors of N - 1, so the drawn grid is a
// sub-grid of the shared-seam grid (watertight) and stops growing once its
// triangles would be smaller than the device's target edge on screen.
// Export, check and benchmarks keep N; only the draw coarsens.
#include "engine/control_net.h"

#include <glm/mat4x4.hpp>

#include <string>

namespace donut {

struct DrawLevel {
    int evaluated = 0;        // N
    int stride = 1;           // drawn vertex k is evaluated vertex k * stride
    int drawn = 0;            // (N - 1) / stride + 1
    float patchPixels = 0.0f; // the longest control-net edge on screen, pixels (infinite: behind the eye)
    bool coarsened() const { return stride > 1; }
};

// The longest edge of the control net (periodic: rows and columns wrap)
// projected to a width x height viewport, in pixels. A uniform B-spline
// patch spans about one control edge, so this bounds a patch edge on screen.
// Infinite when an edge reaches behind the eye (no projection bounds it).
float longestNetEdgePixels(const ControlNet& net, const glm::mat4& viewProjection, int width, int height);

// The largest divisor s of N - 1 that still gives every patch edge enough
// segments to keep them at most `edgePixels` long on screen:
// (N - 1) / s >= patchPixels / edgePixels. s = 1 when nothing coarser fits.
DrawLevel chooseDrawLevel(int evaluatedLevel, float patchPixels, float edgePixels);

// "N = 33", or "N = 257, drawn at 65: finer than pixels" for the HUD and logs.
std::string describeDrawLevel(const DrawLevel& level);

}  // namespace donut
