#pragma once
// Which patches an edit changes, so the compute pass can re-evaluate only
// those. Patch (r, c) uses points (r+i, c+j) mod the net's size, i, j in 0..3
// (control_net.h), so point (pr, pc) is used by the 4 x 4 patches
// r = pr-3 .. pr, c = pc-3 .. pc, both mod the net's size. No GL in here.
#include "control_net.h"

#include <cstddef>
#include <vector>

namespace donut {

// Patches [row, row + rows) x [col, col + cols); never wraps past the net's last row or column.
struct PatchRect {
    int row = 0;
    int col = 0;
    int rows = 0;
    int cols = 0;

    int patchCount() const { return rows * cols; }
    bool operator==(const PatchRect&) const = default;
};

// The indices of the points where `before` and `after` (the same size)
// differ, in increasing order; stops after limit + 1, so a caller that takes
// at most `limit` learns cheaply that there were more.
std::vector<int> movedPoints(const ControlNet& before, const ControlNet& after, std::size_t limit);

// Rectangles that together cover every patch of a rows x cols net using any
// of `points` (point indices r * cols + c) exactly once: no two overlap,
// none wraps. Ordered by first row, then first column.
std::vector<PatchRect> patchesUsing(int rows, int cols, const std::vector<int>& points);

int patchCount(const std::vector<PatchRect>& rects);

}  // namespace donut
