#pragma once
// The analysis shading modes' rules on the CPU (docs/analysis.md), mirrored
// by shaders/analysis.glsl: the colour map and its range, the zebra stripes
// and isophote bands, and which value each mode shows. The curvature comes as
// the analysis pass writes it per vertex: (K, H, k1, 1 where singular), the
// conventions of engine/surface/curvature.h (outward normal, convex < 0).
#include "shaders/shading_modes.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <string>
#include <vector>

namespace donut {

enum class SurfaceShading;

// A colour map's range: values below `low` take the first colour, above
// `high` the last (as Rhino does).
struct AnalysisRange {
    double low = -1.0;
    double high = 1.0;
};

enum class ZebraDirection { vertical, horizontal };  // stripes parallel to the view's up or right

// The analysis modes' parameters (SceneStyle::analysis; `render` options).
struct AnalysisStyle {
    int zebraStripes = 16;        // light and dark together, even (it wraps around the view)
    ZebraDirection zebraDirection = ZebraDirection::vertical;
    double zebraWidth = 0.5;      // of each light + dark pair, the dark share, in (0, 1)
    int isophoteBands = 12;       // bands of n.l over [-1, 1]
    glm::vec3 isophoteLight{0.0f, 0.0f, 1.0f};  // eye space, toward the light (unit)
    glm::vec3 pullDirection{0.0f, 0.0f, 1.0f};  // world space, the draft's pull (unit)
    std::optional<AnalysisRange> range;         // typed; none: automaticRange
};

inline constexpr glm::vec3 singularGrey{0.5f, 0.5f, 0.5f};

bool analysisMode(SurfaceShading mode);   // reads the analysis pass's curvature
bool colourMapMode(SurfaceShading mode);  // a value over a range: the curvatures and draft
// The value a curvature mode shows of a vertex's (K, H, k1, singular): K, H,
// k2 = 2H - k1 or k1, for the normal t_u x t_v; `orientation` -1 (a net whose
// t_u x t_v points in, netOrientation) turns them to the outward normal's:
// -H, and k1, k2 = -k2, -k1.
double curvatureValue(SurfaceShading mode, glm::vec4 curvature, float orientation = 1.0f);
// "1/L^2" for K, "1/L" for H and k1,2 (L: the net's length unit), "deg" for draft.
std::string analysisUnits(SurfaceShading mode);
// The legend's title: "K", "H", "k2 (min)", "k1 (max)", "draft".
std::string analysisSymbol(SurfaceShading mode);

// From the surface's own values: symmetric about 0, [-m, m] with m the 99th
// percentile of |value| over the regular vertices (so one near-singular
// vertex does not wash the map out); m = 1e-30 for a flat surface. Draft:
// [-90, 90] degrees.
AnalysisRange automaticRange(SurfaceShading mode, const std::vector<glm::vec4>& curvature, float orientation = 1.0f);

// The colour map: hue from blue (t = 0) through cyan, green (t = 1/2) and
// yellow to red (t = 1), Rhino's; t clamped to [0, 1].
glm::vec3 colourMapColour(double t);
glm::vec3 analysisColour(double value, AnalysisRange range);

// The stripe rules, for unit vectors in one space (the view's): whether the
// pixel is light. Zebra: the view direction v (eye toward the point)
// reflected about n, r = v - 2 (v.n) n, its angle about `axis` from
// `reference` (curvature.h's zebraBand) in `stripes` equal parts, each pair
// dark over its last `width`. Isophotes: n.l in [-1, 1] in `bands` equal
// parts, even ones light.
bool zebraLight(glm::dvec3 normal, glm::dvec3 view, glm::dvec3 axis, glm::dvec3 reference, int stripes, double width);
bool isophoteLight(glm::dvec3 normal, glm::dvec3 light, int bands);
// The zebra's axis and reference in eye space for a direction.
glm::dvec3 zebraAxis(ZebraDirection direction);
glm::dvec3 zebraReference();

}  // namespace donut
