#pragma once
// Adaptive levels for the screen: a tolerance in pixels becomes, square by
// square of each patch, an object-space tolerance at that square's nearest
// depth and widest angle off the view axis, and so levels by the bound of
// adaptive_levels.h (docs/adaptive.md). shaders/adaptive_curvature.comp and
// adaptive_levels.comp compute the same in float. No GL here.
#include "engine/adaptive_levels.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <vector>

namespace donut {

inline constexpr float defaultAdaptivePixels = 0.5f;
// The screen's cap on a patch level (a patch at the eye asks for more).
inline constexpr int maxScreenLevel = 257;


// A patch of level n whose sides are no coarser owns at most (n - 1)^2
// packed vertices and 2 (n - 1)^2 triangles (adaptive_topology.h). The
// screen's levels on the GPU are capped so that a whole net at the cap fits
// `budgetBytes` at this many bytes per (n - 1)^2 unit (three vec4 per vertex,
// two triangles of three indices and a patch id): the buffers are sized once
// per net shape, never read back to be grown.
inline constexpr std::int64_t adaptiveBytesPerVertexSlot = 3 * 16 + 2 * (3 * 4 + 4);
int screenLevelCap(int patches, std::int64_t budgetBytes, int maxLevel = maxScreenLevel);

// What the levels are for: `pixels` pixels on a viewport of this height.
struct ScreenView {
    glm::mat4 view{1.0f};  // rigid (an orbit camera's)
    glm::mat4 projection{1.0f};
    int viewportHeight = 0;
    float pixels = defaultAdaptivePixels;
    float nearPlane = 0.0f;
    bool operator==(const ScreenView&) const = default;
};

// Object-space size of the screen's `pixels` pixels per unit of eye depth:
// 2 pixels / (P[1][1] height). Throws donut::Error for a pixel tolerance that
// is not positive, a viewport or projection with no size, or a near plane
// not in front of the eye.
double tolerancePerDepth(const ScreenView& screen);

// The cosine of the largest angle between a ray through the viewport and
// the view axis (at its corners): 1 / sqrt(1 + 1 / P[0][0]^2 + 1 / P[1][1]^2).
double cornerCosine(const glm::mat4& projection);

// The tolerance as the camera sees it: a displacement e at eye depth z, on a
// ray at angle a off the view axis, moves a point by at most |e| / (z cos a)
// pixel sizes per unit depth (tolerancePerDepth). The cosine is never below
// the viewport corners' (nothing further off the axis is drawn).
//
// Each patch's level is the coarsest n whose grid cells (side h = 1 / (n - 1))
// meet that everywhere by the bound of adaptive_levels.h, sub-square by
// sub-square: a point x of a triangle deviates by at most
// h^2 (Muu + 2 Muv + Mvv) / 8 over the sub-squares the triangle touches, and
// is seen at x's depth. For n >= 9 (h <= 1/8) a triangle touching x's square
// lies within its 3 x 3 neighbours, so each square takes its neighbours'
// largest bound over the tolerance at its own nearest depth (a ball around
// its centre point holds it); below that, the patch's largest bound over
// the tolerance at its control points' nearest depth (the patch lies in
// their hull). The transition strips' triangles span no more than a cell
// (their sides are at least as fine), so no raising follows.
struct ScreenCurvature {
    double patchBound = 0.0;  // the largest Muu + 2 Muv + Mvv of a sub-square
    struct Cell {
        glm::dvec3 centre{0.0};      // the surface point at the square's centre
        double radius = 0.0;         // of a ball around it holding the square
        double neighbourBound = 0.0; // the largest Muu + 2 Muv + Mvv of the square and its 3 x 3 neighbours
    };
    std::vector<Cell> cells;  // localCells^2, u-major
};
// What shaders/adaptive_curvature.comp computes per net in float.
ScreenCurvature screenCurvature(const ControlNet& net, PatchId patch);

// Each patch's level (2 .. maxLevel): what shaders/adaptive_levels.comp
// computes per camera in float. Throws donut::Error for a tolerance that is
// not positive or a screen with no size.
std::vector<int> screenRequests(const ControlNet& net, const ScreenView& screen, int maxLevel = maxScreenLevel);
AdaptiveLevels screenLevels(const ControlNet& net, const ScreenView& screen, int maxLevel = maxScreenLevel);

}  // namespace donut
