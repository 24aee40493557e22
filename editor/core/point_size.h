#pragma once
// How big the control net's points are drawn: the overlay's size, unless the
// points crowd on screen (a refined net, a far camera), where discs of that
// size would overlap and hide the surface (and a software rasteriser would
// shade every overlapping pixel). No GL here; picking keeps its own radius.
#include "editor/core/picking.h"

namespace donut::editor {

struct PointSizeRule {
    // Points stay at least this far apart, in point diameters, measured at
    // the median spacing of net neighbours on screen.
    static constexpr float spacingInDiameters = 1.5f;
    static constexpr float minimumPixels = 3.0f;
};

// `size` (pixels) when the median on-screen distance between row and column
// neighbours is at least spacingInDiameters sizes; smaller down to
// minimumPixels when they crowd.
float crowdedPointSize(const ControlNet& net, const OrbitCamera& camera, const Viewport& viewport, float size);

}  // namespace donut::editor
