#include "engine/surface/tessellation_limits.h"

#include <catch2/catch.hpp>

using namespace donut;

TEST_CASE("tessellation limits: the maximum fits the budget and one more does not", "[limits]") {
    GpuLimits limits;
    limits.maxStorageBlockBytes = 128ll << 20;
    limits.memoryBudgetBytes = 1024ll << 20;
    const int maxLevel = maxTessellationLevel(4, 4, limits);
    // 16 patches * (N-1)^2 vertices * 16 bytes per array <= 128 MiB -> N-1 <= 724.
    CHECK(maxLevel == 725);
    CHECK(checkTessellationLevel(maxLevel, 4, 4, limits).empty());
    const std::string tooHigh = checkTessellationLevel(maxLevel + 1, 4, 4, limits);
    CHECK_THAT(tooHigh, Catch::Contains("tessellation level 726 is above the maximum 725 for a 4 x 4 net") &&
                            Catch::Contains("storage block limit"));
    CHECK_THAT(checkTessellationLevel(1, 4, 4, limits), Catch::Contains("below the minimum 2"));
    // A bigger net gets a lower ceiling.
    CHECK(maxTessellationLevel(64, 64, limits) < maxLevel);
}

TEST_CASE("tessellation limits: an open direction's closing vertex row counts", "[limits]") {
    GpuLimits limits;
    limits.maxStorageBlockBytes = 128ll << 20;  // 8 388 608 vertices of 16 bytes
    limits.memoryBudgetBytes = 1024ll << 20;
    // Closed 4 x 4 patches at N = 725: (4 * 724)^2 = 8 386 816 vertices fit. Open
    // in u: (4 * 724 + 1) * 2896 = 8 389 712 do not, N = 724: 2893 * 2892 do.
    CHECK(maxTessellationLevel(4, 4, limits) == 725);
    CHECK(maxTessellationLevel(4, 4, limits, true, false) == 724);
    CHECK(maxTessellationLevel(4, 4, limits, false, true) == 724);
    CHECK(maxTessellationLevel(4, 4, limits, true, true) == 724);
    CHECK_THAT(checkTessellationLevel(725, 4, 4, limits, true, false), Catch::Contains("above the maximum 724"));
    CHECK(checkTessellationLevel(725, 4, 4, limits).empty());
}
