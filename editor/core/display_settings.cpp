#include "editor/core/display_settings.h"

namespace donut::editor {

DisplaySettings DisplaySettings::fromConfig(const RenderConfig& config) {
    DisplaySettings d;
    d.surface.bump = config.bump.enabled;
    d.surface.bumpStrength = config.bump.strength;
    d.surface.light = config.light;
    d.surface.material = config.material;
    return d;
}

SurfaceStyle surfaceStyle(const SceneStyle& style) {
    if (!style.fill) return SurfaceStyle::wire;
    return style.wireframe ? SurfaceStyle::shadedWire : SurfaceStyle::shaded;
}

void setSurfaceStyle(SceneStyle& style, SurfaceStyle surface) {
    style.fill = surface != SurfaceStyle::wire;
    style.wireframe = surface != SurfaceStyle::shaded;
}

const char* toString(SurfaceStyle style) {
    switch (style) {
        case SurfaceStyle::shaded: return "shaded";
        case SurfaceStyle::shadedWire: return "shaded + wireframe";
        case SurfaceStyle::wire: return "wireframe";
    }
    return "?";
}

SurfaceStyle nextStyle(SurfaceStyle style) {
    switch (style) {
        case SurfaceStyle::shaded: return SurfaceStyle::shadedWire;
        case SurfaceStyle::shadedWire: return SurfaceStyle::wire;
        case SurfaceStyle::wire: return SurfaceStyle::shaded;
    }
    return SurfaceStyle::shaded;
}

}  // namespace donut::editor
