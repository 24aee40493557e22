#include "editor/core/display_settings.h"

namespace donut::editor {

DisplaySettings DisplaySettings::fromConfig(const RenderConfig& config) {
    DisplaySettings d;
    d.bump = config.bump.enabled;
    d.bumpStrength = config.bump.strength;
    d.light = config.light;
    d.material = config.material;
    return d;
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
