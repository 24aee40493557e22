#include "editor/app/ui_layer.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace donut::editor {

namespace {

// FNV-1a over raw bytes: the content, not its identity.
struct Hash {
    std::uint64_t value = 1469598103934665603ull;
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) value = (value ^ p[i]) * 1099511628211ull;
    }
    template <class T>
    void add(const T& v) {
        add(&v, sizeof(v));
    }
};

struct Content {
    std::uint64_t hash = 0;
    std::vector<PixelRect> rects;
};

Content describe(const ImDrawData& data, int width, int height) {
    Hash h;
    h.add(width);
    h.add(height);
    Content content;
    // ImGui's y goes down; GL's window y goes up.
    const auto clampX = [&](float x) { return std::clamp(int(x), 0, width); };
    const auto clampY = [&](float y) { return std::clamp(int(y), 0, height); };
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList& list = *data.CmdLists[n];
        h.add(list.VtxBuffer.Data, std::size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
        h.add(list.IdxBuffer.Data, std::size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list.CmdBuffer) {
            h.add(cmd.ClipRect);
            h.add(cmd.TextureId);
            h.add(cmd.ElemCount);
            h.add(cmd.IdxOffset);
            h.add(cmd.VtxOffset);
        }
        float minX = float(width), minY = float(height), maxX = 0.0f, maxY = 0.0f;
        for (const ImDrawVert& v : list.VtxBuffer) {
            minX = std::min(minX, v.pos.x);
            minY = std::min(minY, v.pos.y);
            maxX = std::max(maxX, v.pos.x);
            maxY = std::max(maxY, v.pos.y);
        }
        const PixelRect rect{clampX(std::floor(minX)), clampY(float(height) - std::ceil(maxY)), clampX(std::ceil(maxX)),
                             clampY(float(height) - std::floor(minY))};
        if (!rect.empty()) content.rects.push_back(rect);
    }
    content.hash = h.value;
    return content;
}

}  // namespace

void UiLayer::draw(ImDrawData* data, int width, int height) {
    if (data == nullptr || width <= 0 || height <= 0) return;
    const Content content = describe(*data, width, height);
    if (content.hash != drawn_ || !layer_.sized(width, height)) {
        layer_.beginRedraw(width, height);
        ImGui_ImplOpenGL3_RenderDrawData(data);
        drawn_ = content.hash;
        rects_ = content.rects;
        ++redraws_;
    }
    for (const PixelRect& rect : rects_) layer_.composite(0, rect);
}

}  // namespace donut::editor
