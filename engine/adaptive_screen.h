#pragma once
// Adaptive levels for the screen: a tolerance in pixels becomes, for each
// patch, an object-space tolerance at the patch's nearest depth, and so
// levels by the bound of adaptive_levels.h (docs/adaptive.md). No GL here.
#include "engine/adaptive_levels.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <vector>

namespace donut {

inline constexpr float defaultAdaptivePixels = 0.5f;
// The screen's cap on a patch level (a patch at the eye asks for more).
inline constexpr int maxScreenLevel = 257;

// Object-space size of `pixels` pixels per unit of eye depth:
// 2 pixels / (P[1][1] height). Throws donut::Error for a pixel tolerance that
// is not positive, or a viewport or projection with no size.
double tolerancePerDepth(const glm::mat4& projection, int viewportHeight, float pixels);

// A patch of level n whose sides are no coarser owns at most (n - 1)^2
// packed vertices and 2 (n - 1)^2 triangles (adaptive_topology.h). The
// screen's levels on the GPU are capped so that a whole net at the cap fits
// `budgetBytes` at this many bytes per (n - 1)^2 unit (three vec4 per vertex,
// two triangles of three indices and a patch id): the buffers are sized once
// per net shape, never read back to be grown.
inline constexpr std::int64_t adaptiveBytesPerVertexSlot = 3 * 16 + 2 * (3 * 4 + 4);
int screenLevelCap(int patches, std::int64_t budgetBytes, int maxLevel = maxScreenLevel);

// Object-space size of `pixels` pixels at each patch's nearest point: the
// nearest eye depth of its 16 control points (the patch lies in their hull),
// at least `nearPlane`, times the size of a pixel there: 2 depth / (P[1][1] height).
std::vector<double> screenTolerances(const ControlNet& net, const glm::mat4& view, const glm::mat4& projection,
                                     int viewportHeight, float pixels, float nearPlane);

// Levels meeting those tolerances by the bound (not sampled: this runs when
// the camera moves); a patch at the eye gets at most maxLevel. Throws
// donut::Error for a pixel tolerance that is not positive.
AdaptiveLevels screenLevels(const ControlNet& net, const glm::mat4& view, const glm::mat4& projection,
                            int viewportHeight, float pixels, float nearPlane, int maxLevel = maxScreenLevel);

}  // namespace donut
