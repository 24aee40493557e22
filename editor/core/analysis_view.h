#pragma once
// The editor's side of the analysis views (docs/analysis.md), without GL:
// cycling the shading modes, the HUD's line naming the mode and what it
// shows, and the panel's typed colour range. The parameters themselves live
// in the display settings' SceneStyle::analysis (AnalysisStyle).
#include "engine/scene/scene_style.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace donut::editor {

// The next (step > 0) or previous (step < 0) mode a person chooses, in
// shaders/shading_modes.h's order, wrapping around; a mode nobody chooses
// (the flat colour) steps from the first.
SurfaceShading cycledShading(SurfaceShading mode, int step);

// The HUD's line for an analysis mode, empty for the others:
// "K  -0.52 .. 0.52 1/L^2 (automatic)", "zebra 16 stripes vertical, width 0.5",
// "isophotes 12 bands", "draft  -90 .. 90 deg (automatic), pull +z".
// `shown`: the range the last draw used (SceneRenderer::lastAnalysisRange);
// none before the first analysis draw (then the line says so).
std::string analysisLine(SurfaceShading mode, const AnalysisStyle& style, std::optional<AnalysisRange> shown);

// The pull direction as the HUD and panel name it: "+z", "-x", or "(0.6, 0, 0.8)".
std::string pullName(const glm::vec3& pull);

// The isophotes' light (eye space, unit, toward the light) as the panel's two
// angles in degrees: turned `yaw` about the view's up from the view direction
// (+ to the right) and `pitch` up from there; (0, 0) is (0, 0, 1), the light
// behind the eye. lightAngles gives them back (pitch in [-90, 90]).
glm::vec3 lightFromAngles(float yawDegrees, float pitchDegrees);
glm::vec2 lightAngles(const glm::vec3& light);

// A typed colour range: empty and the range set, or why not (one line: what
// and why) and the style unchanged. Both ends finite, low < high.
std::string setTypedRange(AnalysisStyle& style, double low, double high);
// The range about 0 that holds `range`: [-m, m], m the larger end's magnitude.
AnalysisRange symmetricRange(AnalysisRange range);

// The panel's typed range fields show their values in this printf format
// and take what they show on Enter; a range copied into them is rounded so
// first (rangeAsFieldsShow), or Enter on an unchanged field would move that
// end alone (a symmetric range's middle tick off 0 by the rounding).
inline constexpr const char* rangeFieldFormat = "%.4g";
double asRangeFieldShows(double value);
AnalysisRange rangeAsFieldsShow(AnalysisRange range);

}  // namespace donut::editor
