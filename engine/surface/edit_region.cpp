#include "engine/surface/edit_region.h"

namespace donut {

std::vector<int> movedPoints(const ControlNet& before, const ControlNet& after, std::size_t limit) {
    std::vector<int> moved;
    const auto& a = before.points();
    const auto& b = after.points();
    const bool weighted = before.rational() || after.rational();
    for (std::size_t i = 0; i < a.size() && moved.size() <= limit; ++i)
        if (a[i] != b[i] || (weighted && before.weight(int(i)) != after.weight(int(i)))) moved.push_back(int(i));
    return moved;
}

namespace {

// One flag per patch, row-major: does the patch use a moved point?
std::vector<char> patchMask(int rows, int cols, const std::vector<int>& points) {
    std::vector<char> used(std::size_t(rows) * std::size_t(cols), 0);
    for (int point : points) {
        const int pr = point / cols, pc = point % cols;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                const int r = (pr - i + rows) % rows, c = (pc - j + cols) % cols;
                used[std::size_t(r) * std::size_t(cols) + std::size_t(c)] = 1;
            }
    }
    return used;
}

// For each point line (row or column) of a direction, the patch lines that
// use it: patch p uses lines span(p) .. span(p)+3, mod `points` when periodic.
std::vector<std::vector<int>> patchesUsingLine(const std::vector<int>& spans, int points, bool periodic) {
    std::vector<std::vector<int>> users(static_cast<std::size_t>(points));
    for (std::size_t p = 0; p < spans.size(); ++p)
        for (int i = 0; i < 4; ++i) {
            const int line = spans[p] + i;
            if (line < points) users[std::size_t(line)].push_back(int(p));
            else if (periodic) users[std::size_t(line % points)].push_back(int(p));
        }
    return users;
}

std::vector<int> patchSpans(const ControlNet& net, bool rows) {
    std::vector<int> spans;
    for (int p = 0; p < (rows ? net.patchRows() : net.patchCols()); ++p)
        spans.push_back(rows ? net.patchRowSpan(p) : net.patchColSpan(p));
    return spans;
}

std::vector<char> patchMask(const ControlNet& net, const std::vector<int>& points) {
    const auto rowUsers = patchesUsingLine(patchSpans(net, true), net.rows(),
                                           net.uDirection().closure == Closure::periodic);
    const auto colUsers = patchesUsingLine(patchSpans(net, false), net.cols(),
                                           net.vDirection().closure == Closure::periodic);
    const auto patchCols = std::size_t(net.patchCols());
    std::vector<char> used(std::size_t(net.patchRows()) * patchCols, 0);
    for (int point : points)
        for (int r : rowUsers[std::size_t(point / net.cols())])
            for (int c : colUsers[std::size_t(point % net.cols())]) used[std::size_t(r) * patchCols + std::size_t(c)] = 1;
    return used;
}

std::vector<PatchRun> runsOfMask(int rows, int cols, const std::vector<char>& used) {
    std::vector<PatchRun> runs;
    for (int r = 0; r < rows; ++r) {
        const char* row = used.data() + std::size_t(r) * std::size_t(cols);
        for (int c = 0; c < cols;) {
            if (!row[c]) {
                ++c;
                continue;
            }
            const int first = c;
            while (c < cols && row[c]) ++c;
            runs.push_back({r, first, c});
        }
    }
    return runs;
}

std::vector<PatchRun> wholeNetIfMost(int rows, int cols, std::vector<PatchRun> runs) {
    // "Most": three quarters. Past that the runs' gaps save less than their
    // extra window columns and workgroups cost (evaluate.comp).
    if (4 * patchCount(runs) > 3 * rows * cols) return allPatchRuns(rows, cols);
    return runs;
}

}  // namespace

std::vector<PatchRun> patchRunsUsing(int rows, int cols, const std::vector<int>& points) {
    return runsOfMask(rows, cols, patchMask(rows, cols, points));
}

std::vector<PatchRun> patchRunsUsing(const ControlNet& net, const std::vector<int>& points) {
    return runsOfMask(net.patchRows(), net.patchCols(), patchMask(net, points));
}

std::vector<PatchRun> patchRunsToEvaluate(const ControlNet& net, const std::vector<int>& points) {
    return wholeNetIfMost(net.patchRows(), net.patchCols(), patchRunsUsing(net, points));
}

std::vector<PatchRun> allPatchRuns(int rows, int cols) {
    std::vector<PatchRun> runs;
    for (int r = 0; r < rows; ++r) runs.push_back({r, 0, cols});
    return runs;
}

std::vector<PatchRun> patchRunsToEvaluate(int rows, int cols, const std::vector<int>& points) {
    return wholeNetIfMost(rows, cols, patchRunsUsing(rows, cols, points));
}

int patchCount(const std::vector<PatchRun>& runs) {
    int count = 0;
    for (const PatchRun& run : runs) count += run.patchCount();
    return count;
}

}  // namespace donut
