#include "benchmarks/patch_major.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace donut;

TEST_CASE("patch-major layout: every unique vertex comes from the sample of the patch that owns it", "[bench]") {
    const SurfaceGrid grid{3, 4, 5};
    REQUIRE(bench::patchMajorSampleCount(grid) == std::size_t(3 * 4 * 25));
    std::vector<int> visits(grid.vertexCount(), 0);
    bench::forEachOwnedSample(grid, [&](std::size_t unique, std::size_t sample) {
        ++visits[unique];
        // Decode the sample index by hand: patch, then i along u, then j along v.
        const int patch = int(sample / 25), i = int(sample % 25) / 5, j = int(sample % 5);
        CHECK(i < grid.span());
        CHECK(j < grid.span());
        CHECK(grid.vertexIndex(patch / grid.cols, patch % grid.cols, i, j) == unique);
    });
    for (int count : visits) REQUIRE(count == 1);
}

TEST_CASE("patch-major layout: a seam sample is the next patch's first row", "[bench]") {
    const SurfaceGrid grid{2, 2, 3};
    // Patch (0, 0), i = N - 1 (its last ring row) is the seam with patch (1, 0), i = 0.
    CHECK(grid.vertexIndex(0, 0, 2, 1) == grid.vertexIndex(1, 0, 0, 1));
    CHECK(bench::patchMajorIndex(grid, 1, 0, 0, 1) == std::size_t(2 * 9 + 1));
}
