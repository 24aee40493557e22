#pragma once
// Adaptive levels for the screen: a tolerance in pixels becomes, for each
// patch, an object-space tolerance at the patch's nearest depth, and so
// levels by the bound of adaptive_levels.h (docs/adaptive.md). No GL here.
#include "engine/adaptive_levels.h"

#include <glm/mat4x4.hpp>

#include <vector>

namespace donut {

inline constexpr float defaultAdaptivePixels = 0.5f;

// Object-space size of `pixels` pixels at each patch's nearest point: the
// nearest eye depth of its 16 control points (the patch lies in their hull),
// at least `nearPlane`, times the size of a pixel there: 2 depth / (P[1][1] height).
std::vector<double> screenTolerances(const ControlNet& net, const glm::mat4& view, const glm::mat4& projection,
                                     int viewportHeight, float pixels, float nearPlane);

// Levels meeting those tolerances by the bound (not sampled: this runs when
// the camera moves); a patch at the eye gets at most maxLevel. Throws
// donut::Error for a pixel tolerance that is not positive.
AdaptiveLevels screenLevels(const ControlNet& net, const glm::mat4& view, const glm::mat4& projection,
                            int viewportHeight, float pixels, float nearPlane, int maxLevel = 257);

}  // namespace donut
