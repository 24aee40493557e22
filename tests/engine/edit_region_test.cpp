#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/edit_region.h"
#include "engine/surface/surface_error.h"
#include "testing/sample_nets.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace donut;

namespace {

// How many times the runs cover each patch, checking none leaves the net
// and each is maximal (two runs of a row never touch).
std::vector<int> coverCount(int rows, int cols, const std::vector<PatchRun>& runs) {
    std::vector<int> count(std::size_t(rows * cols), 0);
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const PatchRun& run = runs[k];
        REQUIRE(run.row >= 0);
        REQUIRE(run.row < rows);
        REQUIRE(run.firstCol >= 0);
        REQUIRE(run.firstCol < run.endCol);
        REQUIRE(run.endCol <= cols);
        if (k > 0 && runs[k - 1].row == run.row) REQUIRE(runs[k - 1].endCol < run.firstCol);
        if (k > 0) REQUIRE(runs[k - 1].row <= run.row);
        for (int c = run.firstCol; c < run.endCol; ++c) ++count[std::size_t(run.row * cols + c)];
    }
    return count;
}

// From the definition: the patches whose 16 control points (the seed's
// connectivity) include one of `points`.
std::vector<int> patchesNaming(const ControlNet& net, const std::vector<int>& points) {
    const std::set<int> moved(points.begin(), points.end());
    const auto connectivity = net.connectivity();
    std::vector<int> used(std::size_t(net.patchCount()), 0);
    for (int patch = 0; patch < net.patchCount(); ++patch)
        for (int k = 0; k < 16; ++k)
            if (moved.count(connectivity[std::size_t(patch * 16 + k)])) used[std::size_t(patch)] = 1;
    return used;
}

int sum(const std::vector<int>& values) {
    int total = 0;
    for (int v : values) total += v;
    return total;
}

void checkExactCover(const ControlNet& net, const std::vector<int>& points) {
    const auto runs = patchRunsUsing(net.rows(), net.cols(), points);
    const auto count = coverCount(net.rows(), net.cols(), runs);
    const auto expected = patchesNaming(net, points);
    REQUIRE(count == expected);
    CHECK(patchCount(runs) == sum(expected));
}

std::vector<int> randomPoints(std::mt19937& rng, int count, int pointCount) {
    std::vector<int> points(static_cast<std::size_t>(count));
    for (int& p : points) p = int(rng() % unsigned(pointCount));
    return points;
}

}  // namespace

TEST_CASE("edit region: an interior point is used by the 4 x 4 patches before it", "[edit]") {
    // Patch (r, c) uses points (r..r+3, c..c+3): point (10, 20) is in patches 7..10 x 17..20.
    CHECK(patchRunsUsing(64, 64, {10 * 64 + 20}) ==
          std::vector<PatchRun>{{7, 17, 21}, {8, 17, 21}, {9, 17, 21}, {10, 17, 21}});
}

TEST_CASE("edit region: a corner point's patches wrap over both seams", "[edit]") {
    // Point (0, 0): patch rows 0, 61, 62, 63 and the same columns.
    const std::vector<PatchRun> wrapped = {{0, 0, 1}, {0, 61, 64}};
    std::vector<PatchRun> expected = wrapped;
    for (int r : {61, 62, 63})
        for (const PatchRun& run : wrapped) expected.push_back({r, run.firstCol, run.endCol});
    CHECK(patchRunsUsing(64, 64, {0}) == expected);
    // Point (6, 1) of a 7 x 5 net: rows 3..6, columns 3, 4, 0, 1.
    CHECK(patchRunsUsing(7, 5, {6 * 5 + 1}) ==
          std::vector<PatchRun>{{3, 0, 2}, {3, 3, 5}, {4, 0, 2}, {4, 3, 5}, {5, 0, 2}, {5, 3, 5}, {6, 0, 2}, {6, 3, 5}});
}

TEST_CASE("edit region: on a 4 x 4 net every point is used by every patch", "[edit]") {
    for (int point = 0; point < 16; ++point) CHECK(patchRunsUsing(4, 4, {point}) == allPatchRuns(4, 4));
}

TEST_CASE("edit region: the runs cover each patch using a moved point exactly once", "[edit]") {
    for (const auto& [rows, cols] : std::vector<std::pair<int, int>>{{4, 4}, {5, 7}, {7, 5}, {9, 64}, {64, 64}}) {
        INFO(rows << " x " << cols);
        const ControlNet net = randomNet(rows, cols, 1);
        for (int point = 0; point < net.pointCount(); ++point) checkExactCover(net, {point});
        std::mt19937 rng(unsigned(rows * 1000 + cols));
        for (int trial = 0; trial < 200; ++trial) checkExactCover(net, randomPoints(rng, 1 + trial % 20, net.pointCount()));
    }
}

TEST_CASE("edit region: selections of any size, blocks and random ones, give exactly their patches", "[edit]") {
    const ControlNet net = randomNet(64, 64, 4);
    std::mt19937 rng(21);
    for (int count : {65, 256, 1000, 4096}) {
        INFO(count << " random points");
        checkExactCover(net, randomPoints(rng, count, net.pointCount()));
    }
    // A 16 x 16 block across both seams: rows 56..71, columns 60..75 (mod 64)
    // are used by the 19 x 19 patches from (53, 57).
    std::vector<int> block;
    for (int r = 56; r < 72; ++r)
        for (int c = 60; c < 76; ++c) block.push_back((r % 64) * 64 + c % 64);
    checkExactCover(net, block);
    CHECK(patchCount(patchRunsUsing(64, 64, block)) == 19 * 19);
    // Every point: the whole net, one run per row.
    std::vector<int> all(4096);
    for (int i = 0; i < 4096; ++i) all[std::size_t(i)] = i;
    CHECK(patchRunsUsing(64, 64, all) == allPatchRuns(64, 64));
}

TEST_CASE("edit region: the runs to evaluate are the whole net only when the edit covers most of it", "[edit]") {
    std::vector<int> block;  // a 16 x 16 block: 19 x 19 of 64 x 64 patches
    for (int r = 0; r < 16; ++r)
        for (int c = 0; c < 16; ++c) block.push_back(r * 64 + c);
    CHECK(patchRunsToEvaluate(64, 64, block) == patchRunsUsing(64, 64, block));
    // Every other point of every other row of an 8 x 8 net: each patch uses one.
    std::vector<int> sparse;
    for (int r = 0; r < 8; r += 2)
        for (int c = 0; c < 8; c += 2) sparse.push_back(r * 8 + c);
    REQUIRE(patchCount(patchRunsUsing(8, 8, sparse)) == 64);
    CHECK(patchRunsToEvaluate(8, 8, sparse) == allPatchRuns(8, 8));
    // Points of rows 3..47, every column: patch rows 0..47, exactly three quarters, stay runs.
    std::vector<int> quarters;
    for (int r = 3; r < 48; ++r)
        for (int c = 0; c < 64; ++c) quarters.push_back(r * 64 + c);
    CHECK(patchRunsToEvaluate(64, 64, quarters) == patchRunsUsing(64, 64, quarters));
    CHECK(patchCount(patchRunsToEvaluate(64, 64, quarters)) == 48 * 64);
    std::vector<int> wide;  // rows 0..15, every column: patch rows 61..63 and 0..15 whole
    for (int r = 0; r < 16; ++r)
        for (int c = 0; c < 64; ++c) wide.push_back(r * 64 + c);
    CHECK(patchCount(patchRunsToEvaluate(64, 64, wide)) == 19 * 64);
    for (int r = 16; r < 48; ++r)
        for (int c = 0; c < 64; ++c) wide.push_back(r * 64 + c);  // patch rows 61..63, 0..47: 51 of 64 rows
    CHECK(patchRunsToEvaluate(64, 64, wide) == allPatchRuns(64, 64));
}

TEST_CASE("edit region: moved points are the ones that differ, counted up to one past the limit", "[edit]") {
    const ControlNet before = randomNet(7, 5, 3);
    ControlNet after = before;
    CHECK(movedPoints(before, after, 8).empty());
    after.setPoint(4, before.point(4) + glm::vec3(0.0f, 0.0f, 1e-6f));
    after.setPoint(0, before.point(30));
    after.setPoint(34, before.point(34) * 2.0f);
    CHECK(movedPoints(before, after, 8) == std::vector<int>{0, 4, 34});
    CHECK(movedPoints(before, after, 1) == std::vector<int>{0, 4});
    CHECK(movedPoints(before, after, 0) == std::vector<int>{0});
}

TEST_CASE("edit region: bitwise comparison counts vertices that differ in any bit", "[edit]") {
    CpuEvaluator cpu;
    cpu.evaluate(randomNet(5, 6, 2), 4);
    const SurfaceSamples a = cpu.samples();
    SurfaceSamples b = a;
    CHECK(bitwiseDifferentVertices(a, b) == 0);
    b.tangentsV[7].y = std::nextafter(b.tangentsV[7].y, 1e9f);
    REQUIRE(a.tangentsU[9].w == 0.0f);
    b.tangentsU[9].w = -0.0f;  // equal to +0 as a float, not as bits
    b.positions[a.positions.size() - 1].x += 1.0f;
    CHECK(bitwiseDifferentVertices(a, b) == 3);
    SurfaceSamples other = a;
    other.grid.level = 5;
    CHECK(bitwiseDifferentVertices(a, other) == std::numeric_limits<std::size_t>::max());
}

TEST_CASE("edit region: the runs of any kind of net are exactly the patches whose points moved", "[edit]") {
    // The definition: ControlNet::connectivity() names each patch's 16 points
    // from its spans (clamped directions never wrap).
    std::mt19937 rng(36);
    unsigned seed = 1;
    for (const NurbsKind kind : allNurbsKinds())
        for (int trial = 0; trial < 3; ++trial) {
            const ControlNet net = randomNurbsNet(kind, seed++);
            std::vector<int> points;
            for (int k = 0; k <= trial; ++k) points.push_back(int(rng() % unsigned(net.pointCount())));
            INFO(net.rows() << " x " << net.cols() << " net, " << net.patchRows() << " x " << net.patchCols()
                            << " patches, " << points.size() << " points");
            const auto runs = patchRunsUsing(net, points);
            const auto expected = patchesNaming(net, points);
            CHECK(coverCount(net.patchRows(), net.patchCols(), runs) == expected);
            CHECK(patchCount(runs) == sum(expected));
        }
}

TEST_CASE("edit region: a corner point of a clamped net is used by one patch, of a periodic one by 16", "[edit]") {
    std::vector<glm::vec3> points;
    for (int i = 0; i < 10 * 10; ++i) points.emplace_back(float(i % 10), float(i / 10), float((i * 7) % 5));
    const ControlNet clamped(10, 10, points, {Closure::clamped, {}}, {Closure::clamped, {}});
    const ControlNet periodic(10, 10, points, {}, {}, std::vector<float>(100, 2.0f));
    // Clamped: 7 x 7 patches; point (0, 0) only in patch (0, 0); point (5, 5)
    // in patch rows and columns 2 .. 5.
    CHECK(patchRunsUsing(clamped, {0}) == std::vector<PatchRun>{{0, 0, 1}});
    CHECK(patchRunsUsing(clamped, {55}) ==
          std::vector<PatchRun>{{2, 2, 6}, {3, 2, 6}, {4, 2, 6}, {5, 2, 6}});
    // Periodic: 10 x 10 patches; point (0, 0) in rows and columns 7, 8, 9, 0.
    CHECK(patchCount(patchRunsUsing(periodic, {0})) == 16);
    CHECK(patchRunsUsing(periodic, {0}).front() == PatchRun{0, 0, 1});
    // A triple knot: 11 rows, breakpoints 0 1 2 3 3 3 4 5 6, spans 3 and 4
    // empty, patch rows = spans 0 1 2 5 6 7. Point row 5 is in spans 2 .. 5,
    // of which 2 and 5 are patches (rows 2 and 3); point row 3 in spans 0 .. 3:
    // patch rows 0, 1, 2.
    std::vector<glm::vec3> more = points;
    for (int i = 0; i < 10; ++i) more.emplace_back(float(i), 10.0f, 0.0f);
    const ControlNet crease(11, 10, more, {Closure::clamped, {0, 1, 2, 3, 3, 3, 4, 5, 6}}, {Closure::clamped, {}});
    REQUIRE(crease.patchRows() == 6);
    CHECK(patchRunsUsing(crease, {50}) == std::vector<PatchRun>{{2, 0, 1}, {3, 0, 1}});
    CHECK(patchRunsUsing(crease, {30}) == std::vector<PatchRun>{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}});
}

TEST_CASE("edit region: a new weight is a moved point", "[edit]") {
    ControlNet net = randomNet(6, 6, 4);
    const ControlNet before = net;
    net.setWeight(7, 3.0f);
    CHECK(movedPoints(before, net, 36) == std::vector<int>{7});
    const ControlNet weighted = net;
    net.setWeight(7, 1.0f);  // back to non-rational
    CHECK(movedPoints(weighted, net, 36) == std::vector<int>{7});
    net.setWeight(12, 2.0f);
    net.setWeight(13, 2.0f);
    CHECK(movedPoints(before, net, 36) == std::vector<int>{12, 13});
}
