#include "edit_region.h"

#include <algorithm>

namespace donut {

std::vector<int> movedPoints(const ControlNet& before, const ControlNet& after, std::size_t limit) {
    std::vector<int> moved;
    const auto& a = before.points();
    const auto& b = after.points();
    for (std::size_t i = 0; i < a.size() && moved.size() <= limit; ++i)
        if (a[i] != b[i]) moved.push_back(int(i));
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

// The runs [first, end) of used patches along row r.
std::vector<std::pair<int, int>> rowRuns(const std::vector<char>& used, int r, int cols) {
    std::vector<std::pair<int, int>> runs;
    const char* row = used.data() + std::size_t(r) * std::size_t(cols);
    for (int c = 0; c < cols;) {
        if (!row[c]) {
            ++c;
            continue;
        }
        const int first = c;
        while (c < cols && row[c]) ++c;
        runs.emplace_back(first, c);
    }
    return runs;
}

}  // namespace

std::vector<PatchRect> patchesUsing(int rows, int cols, const std::vector<int>& points) {
    const std::vector<char> used = patchMask(rows, cols, points);
    // Each run of a row extends the rectangle of the same run in the row
    // above, or starts a new one: the 4 x 4 blocks of one point give one
    // rectangle, or up to 4 where they wrap over the seams.
    std::vector<PatchRect> done, open;
    for (int r = 0; r < rows; ++r) {
        std::vector<PatchRect> next;
        for (const auto& run : rowRuns(used, r, cols)) {
            // Named copies: clang 14 (the fuzz build) cannot capture structured bindings.
            const int first = run.first, end = run.second;
            auto above = std::find_if(open.begin(), open.end(),
                                      [&](const PatchRect& o) { return o.col == first && o.cols == end - first; });
            if (above != open.end()) {
                ++above->rows;
                next.push_back(*above);
                open.erase(above);
            } else {
                next.push_back({r, first, 1, end - first});
            }
        }
        done.insert(done.end(), open.begin(), open.end());
        open = std::move(next);
    }
    done.insert(done.end(), open.begin(), open.end());
    std::sort(done.begin(), done.end(),
              [](const PatchRect& a, const PatchRect& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    return done;
}

int patchCount(const std::vector<PatchRect>& rects) {
    int count = 0;
    for (const PatchRect& rect : rects) count += rect.patchCount();
    return count;
}

}  // namespace donut
