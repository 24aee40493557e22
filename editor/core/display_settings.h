#pragma once
// What the user sees and can switch: surface style, debug shading, bump,
// the control net overlay, light and material. Plain data; the GL side
// reads it each frame.
#include "engine/render_config.h"
#include "engine/shading.h"

namespace donut::editor {

enum class SurfaceStyle { shaded, shadedWire, wire };
enum class DebugShading { phong, normals, patchId };

struct DisplaySettings {
    SurfaceStyle style = SurfaceStyle::shaded;
    DebugShading shading = DebugShading::phong;
    bool bump = true;
    float bumpStrength = 0.15f;
    bool controlNet = true;
    bool xray = false;  // overlay drawn through the surface, and hidden points pickable
    bool exactDraw = false;  // draw every evaluated vertex, not the level of detail (engine/draw_level.h)
    // Adaptive tessellation (docs/adaptive.md): per-patch levels for this
    // screen tolerance, instead of N; drawn lit by the headlight only.
    bool adaptive = false;
    float adaptivePixels = 0.5f;
    Light light;
    Material material;

    // The config's light, material and bump settings (what "reset" returns to).
    static DisplaySettings fromConfig(const RenderConfig& config);
};

const char* toString(SurfaceStyle style);
SurfaceStyle nextStyle(SurfaceStyle style);  // shaded -> shaded + wire -> wire -> shaded

}  // namespace donut::editor
