#pragma once
// The selection of control points: one active point plus a set, on a
// rows x cols net (point r * cols + c). Rows run around the tube (fixed r),
// columns around the ring (fixed c); a point's net neighbours are (r +- 1, c)
// and (r, c +- 1), mod the net's size in a periodic direction and stopping
// at the ends of a clamped (open) one. The active point, when there is one,
// is always in the set. No GL in here.
#include "engine/surface/net_refine.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace donut::editor {

class Selection {
public:
    Selection() = default;
    // `wrapRows`: the rows index wraps (u periodic); `wrapCols` the same for v.
    Selection(int rows, int cols, bool wrapRows = true, bool wrapCols = true);
    // The size and closures of `net`.
    static Selection of(const ControlNet& net);

    int rows() const { return rows_; }
    int cols() const { return cols_; }
    bool wrapRows() const { return wrapRows_; }
    bool wrapCols() const { return wrapCols_; }
    // A net of another size: everything is deselected.
    void resize(int rows, int cols);
    // The net's closures changed (same size): the set is kept.
    void setWrap(bool wrapRows, bool wrapCols) { wrapRows_ = wrapRows, wrapCols_ = wrapCols; }

    std::optional<int> active() const { return active_; }
    bool contains(int point) const { return point >= 0 && point < int(member_.size()) && member_[std::size_t(point)]; }
    int count() const { return count_; }
    bool empty() const { return count_ == 0; }
    // The selected points in increasing order.
    std::vector<int> points() const;

    // The point `step` after the active one, wrapping (the first or last without one).
    int stepped(int step) const;
    // The set becomes `point` alone (it is active); empty: nothing selected.
    void only(std::optional<int> point);
    // The point joins the set (if it is not in) and becomes active.
    void makeActive(int point);
    // The point joins the set and becomes active, or leaves it (and stops
    // being active) when it was in.
    void toggle(int point);
    // Every point of the active point's row (a loop around the tube) or column
    // (around the ring) joins; nothing without an active point (false).
    bool addRow();
    bool addColumn();
    void all();
    void none();
    void invert();   // the active point stays active only if still selected
    void more();     // every net neighbour of a selected point joins
    void less();     // a point with an unselected neighbour leaves
    // Several points join (add) or leave (!add); the active point is kept if still in.
    void set(const std::vector<int>& points, bool add);

    bool operator==(const Selection&) const = default;

private:
    void put(int point, bool in);
    std::vector<int> neighbours(int point) const;

    int rows_ = 0, cols_ = 0;
    bool wrapRows_ = true, wrapCols_ = true;
    std::vector<std::uint8_t> member_;
    int count_ = 0;
    std::optional<int> active_;
};

// The same points on the net refined along `direction` (engine/surface/net_refine.h:
// old point k along it is new point 2k - 1).
Selection refinedSelection(const Selection& selection, RefineDirection direction);
// The same points on `refined.net` (refineNetTracked, insertKnotTracked):
// old row / column k along `direction` is new refined.newIndex[k].
Selection trackedSelection(const Selection& selection, RefineDirection direction, const TrackedNet& refined);

// The selection actions that need no pointer.
enum class SelectionCommand { row, column, all, none, invert, more, less };
const char* toString(SelectionCommand command);  // "select row", ...
// Applies it; false when it needs an active point and there is none (row, column).
bool apply(Selection& selection, SelectionCommand command);

}  // namespace donut::editor
