#include "editor/core/pick_cache.h"

namespace donut::editor {

std::optional<int> PickCache::pointUnder(const PickQuery& query) const {
    return pickControlPoint(document_.net(), view_.camera(), view_.viewport(), query, [this] { return occluder(); });
}

std::vector<int> PickCache::pointsIn(const ScreenRect& rect, bool xray) const {
    return pointsInRect(document_.net(), view_.camera(), view_.viewport(), rect, xray, [this] { return occluder(); });
}

void PickCache::hoverAt(const std::optional<PickQuery>& query) {
    if (!query) return clearHover();
    // Called every frame: a resting pointer over an unchanged scene is not
    // picked again (picking casts rays against the surface).
    const OrbitCamera& camera = view_.camera();
    const HoverKey key{query->screen,         document_.netRevision(),  camera.view(), camera.fovDegrees(),
                       view_.viewport().width, view_.viewport().height, query->xray};
    if (hoverKey_ && *hoverKey_ == key) return;
    hovered_ = pointUnder(*query);
    hoverKey_ = key;
}

void PickCache::clearHover() {
    hovered_.reset();
    hoverKey_.reset();
}

const SurfaceRaycaster* PickCache::occluder() const {
    if (!occluder_ || occluderRevision_ != document_.netRevision()) {
        occluder_ = std::make_unique<SurfaceRaycaster>(document_.net(), occluderLevel(document_.net()));
        occluderRevision_ = document_.netRevision();
    }
    return occluder_.get();
}

}  // namespace donut::editor
