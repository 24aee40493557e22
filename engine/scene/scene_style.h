#pragma once
// How the surface looks: the one style struct that the editor's display
// settings hold, `donut render`'s options fill, SceneRenderer turns into a
// level of detail and SurfacePass draws (SurfaceDrawParams carries it with
// the matrices). Plain data, no GL.
#include "engine/scene/shading.h"
#include "engine/scene/surface_analysis.h"
#include "shaders/shading_modes.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace donut {

// The colour the fragment shader writes: its SURFACE_MODE, one row of
// shaders/shading_modes.h each.
enum class SurfaceShading {
#define DONUT_SHADING_ENUMERATOR(number, enumerator, name, label, chosen) enumerator = number,
    DONUT_SURFACE_MODES(DONUT_SHADING_ENUMERATOR)
#undef DONUT_SHADING_ENUMERATOR
};

struct SurfaceShadingMode {
    SurfaceShading mode;
    const char* name;   // what `render --shading` takes
    const char* label;  // the panel's
    bool chosen;        // by a person (the flat colour is the wireframe's)
};

// Every mode, in SURFACE_MODE order.
inline constexpr std::array<SurfaceShadingMode, SURFACE_MODE_COUNT> surfaceShadingModes{{
#define DONUT_SHADING_ROW(number, enumerator, name, label, chosen) {SurfaceShading::enumerator, name, label, chosen},
    DONUT_SURFACE_MODES(DONUT_SHADING_ROW)
#undef DONUT_SHADING_ROW
}};

// The mode `render --shading NAME` names; none for another name.
std::optional<SurfaceShading> shadingNamed(std::string_view name);
// The names a person may choose, as a list for a message: "phong, normals or patches".
std::string chosenShadingNames();

struct SceneStyle {
    SurfaceShading shading = SurfaceShading::shaded;
    bool bump = true;  // drawn only where a bump map is set
    float bumpStrength = 0.15f;
    bool fill = true;        // the shaded surface
    bool wireframe = false;  // grid lines, over the fill or alone
    Light light;
    Material material;
    // Draw every evaluated vertex, not the level of detail (engine/scene/draw_level.h).
    bool exact = false;
    // The analysis modes' parameters (docs/analysis.md); unused by the others.
    AnalysisStyle analysis;
};

}  // namespace donut
