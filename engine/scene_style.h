#pragma once
// How the surface looks: the one style struct that the editor's display
// settings hold, `donut render`'s options fill, SceneRenderer turns into a
// level of detail and SurfacePass draws (SurfaceDrawParams carries it with
// the matrices). Plain data, no GL.
#include "engine/shading.h"

namespace donut {

// The colour the fragment shader writes (the values are its uMode).
enum class SurfaceShading { shaded = 0, normals = 1, patchId = 2 };

struct SceneStyle {
    SurfaceShading shading = SurfaceShading::shaded;
    bool bump = true;  // drawn only where a bump map is set
    float bumpStrength = 0.15f;
    bool fill = true;        // the shaded surface
    bool wireframe = false;  // grid lines, over the fill or alone
    Light light;
    Material material;
    // Draw every evaluated vertex, not the level of detail (engine/draw_level.h).
    bool exact = false;
};

}  // namespace donut
