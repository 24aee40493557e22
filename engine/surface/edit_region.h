#pragma once
// Which patches an edit changes, so the compute pass can re-evaluate only
// those. Patch (r, c) uses points (r+i, c+j) mod the net's size, i, j in 0..3
// (control_net.h), so point (pr, pc) is used by the 4 x 4 patches
// r = pr-3 .. pr, c = pc-3 .. pc, both mod the net's size. In a general net
// patch row r uses point rows patchRowSpan(r) .. +3, wrapping only where the
// direction is periodic (the same for columns): the overloads taking a net.
// No GL in here.
#include "engine/surface/control_net.h"

#include <cstddef>
#include <vector>

namespace donut {

// Patches [firstCol, endCol) of patch row `row`; never wraps past the net's last column.
struct PatchRun {
    int row = 0;
    int firstCol = 0;
    int endCol = 0;

    int patchCount() const { return endCol - firstCol; }
    bool operator==(const PatchRun&) const = default;
};

// The indices of the points where `before` and `after` (the same size)
// differ (in position or weight: a new weight moves the point in
// homogeneous space), in increasing order; stops after limit + 1, so a
// caller that takes at most `limit` learns cheaply that there were more.
std::vector<int> movedPoints(const ControlNet& before, const ControlNet& after, std::size_t limit);

// The maximal runs of patches of a rows x cols net that use any of `points`
// (point indices r * cols + c), any number of them: every such patch in
// exactly one run, no other. Ordered by row, then column.
std::vector<PatchRun> patchRunsUsing(int rows, int cols, const std::vector<int>& points);

// One run per patch row, the whole net.
std::vector<PatchRun> allPatchRuns(int rows, int cols);

// What to re-evaluate after moving `points`: their runs, or the whole net
// when they cover most of it (whole rows then cost about the same, with
// fewer and longer runs).
std::vector<PatchRun> patchRunsToEvaluate(int rows, int cols, const std::vector<int>& points);

// The same for any net: runs of its patches (patchRows x patchCols).
std::vector<PatchRun> patchRunsUsing(const ControlNet& net, const std::vector<int>& points);
std::vector<PatchRun> patchRunsToEvaluate(const ControlNet& net, const std::vector<int>& points);

int patchCount(const std::vector<PatchRun>& runs);

}  // namespace donut
