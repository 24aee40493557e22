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

}  // namespace donut::editor
