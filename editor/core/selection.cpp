#include "editor/core/selection.h"

namespace donut::editor {

Selection::Selection(int rows, int cols, bool wrapRows, bool wrapCols) : wrapRows_(wrapRows), wrapCols_(wrapCols) {
    resize(rows, cols);
}

Selection Selection::of(const ControlNet& net) {
    return Selection(net.rows(), net.cols(), net.uDirection().closure == Closure::periodic,
                     net.vDirection().closure == Closure::periodic);
}

void Selection::resize(int rows, int cols) {
    rows_ = rows;
    cols_ = cols;
    member_.assign(std::size_t(rows) * std::size_t(cols), 0);
    count_ = 0;
    active_.reset();
}

std::vector<int> Selection::points() const {
    std::vector<int> result;
    result.reserve(std::size_t(count_));
    for (std::size_t i = 0; i < member_.size(); ++i)
        if (member_[i]) result.push_back(int(i));
    return result;
}

void Selection::put(int point, bool in) {
    std::uint8_t& m = member_[std::size_t(point)];
    count_ += int(in) - int(m);
    m = in;
    if (!in && active_ == point) active_.reset();
}

int Selection::stepped(int step) const {
    const int n = int(member_.size());
    if (!active_) return step > 0 ? 0 : n - 1;
    return ((*active_ + step) % n + n) % n;
}

void Selection::only(std::optional<int> point) {
    none();
    if (point) makeActive(*point);
}

void Selection::makeActive(int point) {
    if (point < 0 || point >= int(member_.size())) return;
    put(point, true);
    active_ = point;
}

void Selection::toggle(int point) {
    if (contains(point)) put(point, false);
    else makeActive(point);
}

bool Selection::addRow() {
    if (!active_) return false;
    const int r = *active_ / cols_;
    for (int c = 0; c < cols_; ++c) put(r * cols_ + c, true);
    return true;
}

bool Selection::addColumn() {
    if (!active_) return false;
    const int c = *active_ % cols_;
    for (int r = 0; r < rows_; ++r) put(r * cols_ + c, true);
    return true;
}

void Selection::all() {
    for (std::size_t i = 0; i < member_.size(); ++i) put(int(i), true);
}

void Selection::none() {
    member_.assign(member_.size(), 0);
    count_ = 0;
    active_.reset();
}

void Selection::invert() {
    for (std::size_t i = 0; i < member_.size(); ++i) put(int(i), !member_[i]);
}

std::vector<int> Selection::neighbours(int point) const {
    const int r = point / cols_, c = point % cols_;
    std::vector<int> result;
    const auto add = [&](int row, int col) {
        // An open direction ends at its boundary rows: no neighbour past them.
        if ((!wrapRows_ && (row < 0 || row >= rows_)) || (!wrapCols_ && (col < 0 || col >= cols_))) return;
        result.push_back(((row + rows_) % rows_) * cols_ + (col + cols_) % cols_);
    };
    add(r - 1, c);
    add(r + 1, c);
    add(r, c - 1);
    add(r, c + 1);
    return result;
}

void Selection::more() {
    const std::vector<int> before = points();
    for (int p : before)
        for (int q : neighbours(p)) put(q, true);
}

void Selection::less() {
    std::vector<int> leaving;
    for (int p : points())
        for (int q : neighbours(p))
            if (!contains(q)) {
                leaving.push_back(p);
                break;
            }
    for (int p : leaving) put(p, false);
}

void Selection::set(const std::vector<int>& points, bool add) {
    for (int p : points)
        if (p >= 0 && p < int(member_.size())) put(p, add);
}

Selection refinedSelection(const Selection& selection, RefineDirection direction) {
    const bool rows = direction == RefineDirection::rows;
    Selection refined(rows ? 2 * selection.rows() : selection.rows(), rows ? selection.cols() : 2 * selection.cols());
    const auto mapped = [&](int p) {
        const int r = p / selection.cols(), c = p % selection.cols();
        const int nr = rows ? (2 * r - 1 + refined.rows()) % refined.rows() : r;
        const int nc = rows ? c : (2 * c - 1 + refined.cols()) % refined.cols();
        return nr * refined.cols() + nc;
    };
    std::vector<int> points = selection.points();
    for (int& p : points) p = mapped(p);
    refined.set(points, true);
    if (selection.active()) refined.makeActive(mapped(*selection.active()));
    return refined;
}

Selection trackedSelection(const Selection& selection, RefineDirection direction, const TrackedNet& refined) {
    const bool rows = direction == RefineDirection::rows;
    Selection result = Selection::of(refined.net);
    const auto mapped = [&](int p) {
        const int r = p / selection.cols(), c = p % selection.cols();
        const int nr = rows ? refined.newIndex[std::size_t(r)] : r, nc = rows ? c : refined.newIndex[std::size_t(c)];
        return nr * result.cols() + nc;
    };
    std::vector<int> points = selection.points();
    for (int& p : points) p = mapped(p);
    result.set(points, true);
    if (selection.active()) result.makeActive(mapped(*selection.active()));
    return result;
}

const char* toString(SelectionCommand command) {
    switch (command) {
        case SelectionCommand::row: return "select row";
        case SelectionCommand::column: return "select column";
        case SelectionCommand::all: return "select all";
        case SelectionCommand::none: return "select none";
        case SelectionCommand::invert: return "select invert";
        case SelectionCommand::more: return "select more";
        case SelectionCommand::less: return "select less";
    }
    return "?";
}

bool apply(Selection& selection, SelectionCommand command) {
    switch (command) {
        case SelectionCommand::row: return selection.addRow();
        case SelectionCommand::column: return selection.addColumn();
        case SelectionCommand::all: selection.all(); break;
        case SelectionCommand::none: selection.none(); break;
        case SelectionCommand::invert: selection.invert(); break;
        case SelectionCommand::more: selection.more(); break;
        case SelectionCommand::less: selection.less(); break;
    }
    return true;
}

}  // namespace donut::editor
