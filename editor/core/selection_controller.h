#pragma once
// The selection commands: the Selection (selection.h) of the document's net
// changed by picks, steps, toggles, boxes and the pointer-free commands, with
// the hover and the occluder (pick_cache.h). A command that changes the
// selection first ends the edit in progress (`finishEdits`, the Editor's).
#include "editor/core/display_settings.h"
#include "editor/core/editor_document.h"
#include "editor/core/editor_view.h"
#include "editor/core/pick_cache.h"
#include "editor/core/picking.h"
#include "editor/core/selection.h"
#include "editor/core/status_line.h"

#include <glm/vec2.hpp>

#include <functional>
#include <optional>

namespace donut::editor {

class SelectionController {
public:
    SelectionController(const EditorDocument& document, const EditorView& view, const DisplaySettings& display,
                        StatusLine& status, float pickRadiusPixels, std::function<void()> finishEdits);

    const Selection& current() const { return selection_; }
    std::optional<int> hovered() const { return cache_.hovered(); }
    void select(std::optional<int> point);  // the point alone (active), or nothing
    void selectNext() { select(selection_.stepped(+1)); }
    void selectPrevious() { select(selection_.stepped(-1)); }
    // The point under a screen position (normalised device coordinates).
    std::optional<int> pointUnder(glm::vec2 screen) const;
    // Where the ray through a screen position meets the surface (patch, local u, v), if it does.
    std::optional<SurfaceHit> surfaceUnder(glm::vec2 screen) const;
    void hoverAt(std::optional<glm::vec2> screen);  // empty: no pointer
    // The pointer as the last hoverAt() had it (none while a drag or nudge moves the net).
    std::optional<glm::vec2> pointer() const { return pointer_; }
    // Selects the point under the pointer, or clears the selection.
    bool pickAt(glm::vec2 screen);
    // The point under the pointer joins or leaves the set.
    void toggleAt(glm::vec2 screen);
    void change(SelectionCommand command);
    // Box selection: from where it began (anchored in the scene, so a gamepad
    // crosshair spans a box as the view moves) to the pointer; the points
    // inside that picking could see join, or leave with `remove`.
    void beginBox(glm::vec2 screen);
    void boxTo(glm::vec2 screen) { if (box_) box_->now = screen; }
    void finishBox(bool remove);
    void cancelBox() { box_.reset(); }
    // Pixels, while a box is drawn.
    std::optional<ScreenRect> boxRect() const;

    // The net was replaced (undo, redo, reset, load, refine): a net of another
    // size deselects everything; the hover is picked again.
    void netReplaced();
    // The same points on a refined net (refinedSelection).
    void replace(Selection selection) { selection_ = std::move(selection); }

private:
    PickQuery query(glm::vec2 screen) const { return {screen, pickRadius_, display_.xray}; }

    const EditorDocument& document_;
    const EditorView& view_;
    const DisplaySettings& display_;
    StatusLine& status_;
    float pickRadius_;
    std::function<void()> finishEdits_;
    Selection selection_;
    PickCache cache_;
    std::optional<SelectionBox> box_;
    std::optional<glm::vec2> pointer_;
};

}  // namespace donut::editor
