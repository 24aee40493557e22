#pragma once
// ImGui's panel and HUD through a CachedLayer: rendered again only when its
// draw data changed (a hash of the vertices, indices and commands), blended
// over every frame inside the rectangles of its windows.
#include "passes/cached_layer.h"

#include <cstdint>
#include <vector>

struct ImDrawData;

namespace donut::editor {

class UiLayer {
public:
    explicit UiLayer(const std::string& shaderDir) : layer_({"editor panel", shaderDir}) {}

    // Over the window's framebuffer (0) of width x height.
    void draw(ImDrawData* data, int width, int height);
    int redraws() const { return redraws_; }  // how often ImGui was rendered (logs, tests)

private:
    CachedLayer layer_;
    std::uint64_t drawn_ = 0;
    std::vector<PixelRect> rects_;  // one per ImGui window: the panel and the HUD are far apart
    int redraws_ = 0;
};

}  // namespace donut::editor
