#include "render/layer_plan.h"

#include <algorithm>

namespace donut {

bool overlaps(const PixelBox& a, const PixelBox& b) {
    return !a.empty() && !b.empty() && a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height &&
           b.y < a.y + a.height;
}

PixelBox boundingBox(const PixelBox& a, const PixelBox& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const int x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

PixelBox intersection(const PixelBox& a, const PixelBox& b) {
    if (!overlaps(a, b)) return {};
    const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const int x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

std::vector<PixelBox> subtract(const PixelBox& box, const PixelBox& hole) {
    if (box.empty()) return {};
    if (!overlaps(box, hole)) return {box};
    const int x0 = box.x, y0 = box.y, x1 = box.x + box.width, y1 = box.y + box.height;
    const PixelBox inside = intersection(box, hole);
    const int hx0 = inside.x, hy0 = inside.y, hx1 = inside.x + inside.width, hy1 = inside.y + inside.height;
    std::vector<PixelBox> parts;
    const auto add = [&](int ax0, int ay0, int ax1, int ay1) {
        if (ax1 > ax0 && ay1 > ay0) parts.push_back({ax0, ay0, ax1 - ax0, ay1 - ay0});
    };
    add(x0, y0, x1, hy0);    // above the hole, full width
    add(x0, hy1, x1, y1);    // below it
    add(x0, hy0, hx0, hy1);  // beside it, its height
    add(hx1, hy0, x1, hy1);
    return parts;
}

std::vector<PixelBox> coverOnce(const std::vector<PixelBox>& boxes, const PixelBox& hole) {
    std::vector<PixelBox> cover;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        std::vector<PixelBox> parts = subtract(boxes[i], hole);
        for (std::size_t earlier = 0; earlier < i; ++earlier) {
            std::vector<PixelBox> left;
            for (const PixelBox& part : parts)
                for (const PixelBox& piece : subtract(part, boxes[earlier])) left.push_back(piece);
            parts = std::move(left);
        }
        cover.insert(cover.end(), parts.begin(), parts.end());
    }
    return cover;
}

LayerPlan planLayerRedraw(const std::vector<LayerWindow>& cached, const std::vector<LayerWindow>& now) {
    LayerPlan plan;
    // A window came or went (a popup, a tooltip): their order may have changed too.
    if (cached.empty() || cached.size() != now.size()) {
        plan.everything = true;
        return plan;
    }
    for (std::size_t i = 0; i < now.size(); ++i)
        if (cached[i] != now[i]) {
            plan.windows.push_back(int(i));
            plan.clear.push_back(boundingBox(cached[i].box, now[i].box));
        }
    for (std::size_t i = 0; i < now.size(); ++i) {
        if (std::find(plan.windows.begin(), plan.windows.end(), int(i)) != plan.windows.end()) continue;
        for (const PixelBox& area : plan.clear)
            if (overlaps(area, now[i].box)) return LayerPlan{true, {}, {}};
    }
    return plan;
}

bool changesOutside(const LayerPlan& plan, const PixelBox& inside) {
    if (plan.everything) return true;
    return std::any_of(plan.clear.begin(), plan.clear.end(),
                       [&](const PixelBox& area) { return !subtract(area, inside).empty(); });
}

}  // namespace donut
