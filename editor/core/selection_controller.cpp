#include "editor/core/selection_controller.h"

#include <fmt/format.h>

namespace donut::editor {

SelectionController::SelectionController(const EditorDocument& document, const EditorView& view,
                                         const DisplaySettings& display, StatusLine& status, float pickRadiusPixels,
                                         std::function<void()> finishEdits)
    : document_(document), view_(view), display_(display), status_(status), pickRadius_(pickRadiusPixels),
      finishEdits_(std::move(finishEdits)), selection_(Selection::of(document.net())),
      cache_(document, view) {}

void SelectionController::select(std::optional<int> point) {
    if (point && (*point < 0 || *point >= document_.net().pointCount())) point.reset();
    if (point != selection_.active() || selection_.count() != (point ? 1 : 0)) finishEdits_();
    selection_.only(point);
}

std::optional<int> SelectionController::pointUnder(glm::vec2 screen) const { return cache_.pointUnder(query(screen)); }

std::optional<SurfaceHit> SelectionController::surfaceUnder(glm::vec2 screen) const {
    const SurfaceRaycaster* surface = cache_.occluder();
    return surface ? surface->cast(view_.pointerRay(screen)) : std::nullopt;
}

void SelectionController::hoverAt(std::optional<glm::vec2> screen) {
    pointer_ = screen;
    cache_.hoverAt(screen ? std::optional(query(*screen)) : std::nullopt);
}

bool SelectionController::pickAt(glm::vec2 screen) {
    finishEdits_();
    select(pointUnder(screen));
    return selection_.active().has_value();
}

void SelectionController::toggleAt(glm::vec2 screen) {
    finishEdits_();
    if (const auto point = pointUnder(screen)) selection_.toggle(*point);
    status_.say(LogLevel::info, fmt::format("{} selected", selection_.count()));
}

void SelectionController::change(SelectionCommand command) {
    finishEdits_();
    if (!apply(selection_, command))
        return status_.say(LogLevel::info,
                           fmt::format("{}: pick a point first (it names the row or column)", toString(command)));
    status_.say(LogLevel::info, fmt::format("{}: {} selected", toString(command), selection_.count()));
}

void SelectionController::beginBox(glm::vec2 screen) {
    finishEdits_();
    box_ = SelectionBox::begin(view_.camera(), view_.viewport(), screen);
}

std::optional<ScreenRect> SelectionController::boxRect() const {
    return box_ ? box_->rect(view_.camera(), view_.viewport()) : std::nullopt;
}

void SelectionController::finishBox(bool remove) {
    const auto rect = boxRect();
    box_.reset();
    if (!rect) return;
    selection_.set(cache_.pointsIn(*rect, display_.xray), !remove);
    status_.say(LogLevel::info, fmt::format("box {}: {} selected", remove ? "deselect" : "select", selection_.count()));
}

void SelectionController::netReplaced() {
    const ControlNet& net = document_.net();
    if (selection_.rows() != net.rows() || selection_.cols() != net.cols()) selection_.resize(net.rows(), net.cols());
    const Selection shape = Selection::of(net);
    selection_.setWrap(shape.wrapRows(), shape.wrapCols());
    cache_.clearHover();
}

}  // namespace donut::editor
