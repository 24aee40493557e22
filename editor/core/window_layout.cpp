#include "editor/core/window_layout.h"

#include <algorithm>
#include <cmath>

namespace donut::editor {

WindowLayout layoutWindow(int width, int height, float pixelsPerUnit, bool panelShown) {
    width = std::max(width, 0);
    height = std::max(height, 0);
    WindowLayout layout;
    layout.view = {0, 0, width, height};
    if (!panelShown || width == 0 || height == 0) return layout;
    const int preferred = int(std::lround(PanelDock::preferredUnits * std::max(pixelsPerUnit, 0.0f)));
    const int panelWidth = std::min(preferred, int(std::floor(PanelDock::maxWidthFraction * float(width))));
    if (panelWidth <= 0) return layout;
    layout.panel = {0, 0, panelWidth, height};
    layout.view = {panelWidth, 0, width - panelWidth, height};
    return layout;
}

HudBox placeHud(const PixelBox& view, float pixelsPerUnit) {
    if (view.empty() || !(pixelsPerUnit > 0.0f)) return {};
    const float unit = 1.0f / pixelsPerUnit;
    const float width = float(view.width) * unit - 2.0f * HudDock::marginUnits;
    const float height = float(view.height) * unit - 2.0f * HudDock::marginUnits;
    if (width < HudDock::minimumUnits || height <= 0.0f) return {};
    return {float(view.x + view.width) * unit - HudDock::marginUnits, float(view.y) * unit + HudDock::marginUnits,
            std::min(width, HudDock::preferredUnits), height};
}

}  // namespace donut::editor
