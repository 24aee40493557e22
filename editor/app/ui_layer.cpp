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

// One draw list: what it draws, and the box of its vertices (ImGui's y goes
// down, as PixelBox's), within the framebuffer.
LayerWindow describe(const ImDrawList& list, int width, int height) {
    Hash h;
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
    const int x0 = std::clamp(int(std::floor(minX)), 0, width), y0 = std::clamp(int(std::floor(minY)), 0, height);
    const int x1 = std::clamp(int(std::ceil(maxX)), 0, width), y1 = std::clamp(int(std::ceil(maxY)), 0, height);
    return {h.value, PixelBox{x0, y0, x1 - x0, y1 - y0}};
}

}  // namespace

PixelRect glWindowRect(const PixelBox& box, int height) {
    return {box.x, height - box.y - box.height, box.x + box.width, height - box.y};
}

void UiLayer::render(ImDrawData& data, const LayerPlan& plan, int width, int height) {
    if (plan.everything) {
        layer_.beginRedraw(width, height);
        ImGui_ImplOpenGL3_RenderDrawData(&data);
        return;
    }
    std::vector<PixelRect> regions;
    for (const PixelBox& box : plan.clear) regions.push_back(glWindowRect(box, height));
    layer_.beginPartialRedraw(regions);
    // The same frame with only the windows that changed, in their order.
    std::vector<ImDrawList*> lists;
    ImDrawData some = data;
    some.TotalVtxCount = some.TotalIdxCount = 0;
    for (int i : plan.windows) {
        ImDrawList* list = data.CmdLists[i];
        lists.push_back(list);
        some.TotalVtxCount += list->VtxBuffer.Size;
        some.TotalIdxCount += list->IdxBuffer.Size;
    }
    some.CmdLists = lists.data();
    some.CmdListsCount = int(lists.size());
    ImGui_ImplOpenGL3_RenderDrawData(&some);
}

bool UiLayer::draw(ImDrawData* data, int width, int height, const PixelBox& opaque, const PixelBox& view, bool copyPanel) {
    if (data == nullptr || width <= 0 || height <= 0) return false;
    std::vector<LayerWindow> now;
    for (int n = 0; n < data->CmdListsCount; ++n) now.push_back(describe(*data->CmdLists[n], width, height));
    LayerPlan plan = planLayerRedraw(layer_.sized(width, height) ? cached_ : std::vector<LayerWindow>{}, now);
    bool changedOutsideView = false;
    if (!plan.nothing()) {
        changedOutsideView = changesOutside(plan, view);
        render(*data, plan, width, height);
        cached_ = std::move(now);
        ++redraws_;
    }
    // A pixel in from its sides: a fractional UI scale may leave its edge pixels partly covered.
    const PixelBox inset{opaque.x + 1, opaque.y + 1, opaque.width - 2, opaque.height - 2};
    const PixelBox shown = intersection(inset, PixelBox{0, 0, width, height});
    if (!shown.empty() && (copyPanel || changedOutsideView)) layer_.copy(0, glWindowRect(shown, height));
    std::vector<PixelBox> boxes;
    for (const LayerWindow& window : cached_) boxes.push_back(window.box);
    for (const PixelBox& part : coverOnce(boxes, shown)) layer_.composite(0, glWindowRect(part, height));
    return changedOutsideView;
}

}  // namespace donut::editor
