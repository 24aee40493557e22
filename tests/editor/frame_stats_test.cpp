#include "editor/core/frame_stats.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <limits>

using donut::editor::FrameRecord;
using donut::editor::FrameStats;

TEST_CASE("frame stats: the HUD median is of the last frames and leaves idle waits out", "[frame_stats]") {
    FrameStats stats;
    CHECK(stats.medianMilliseconds() == 0.0);
    CHECK(stats.framesPerSecond() == 0.0);
    for (double ms : {10.0, 30.0, 20.0}) stats.add({ms, 33, 33, false});
    CHECK(stats.medianMilliseconds() == 20.0);
    CHECK(stats.framesPerSecond() == Approx(50.0));
    stats.add({40.0, 33, 33, false});
    CHECK(stats.medianMilliseconds() == 25.0);  // even count: the mean of the middle two
    stats.add({5000.0, 33, 33, true});          // asleep for five seconds: not a frame's cost
    CHECK(stats.medianMilliseconds() == 25.0);
    // Only the last medianWindow frames count.
    for (std::size_t k = 0; k < FrameStats::medianWindow; ++k) stats.add({16.0, 65, 33, false});
    CHECK(stats.medianMilliseconds() == 16.0);
}

TEST_CASE("frame stats: the file lists every presented frame with its levels", "[frame_stats]") {
    FrameStats stats;
    stats.add({16.25, 33, 33, false, 7});
    stats.add({1200.0, 257, 65, true});
    stats.add({std::numeric_limits<double>::quiet_NaN(), 9, 9, false, 0, true});  // never written as NaN; view only
    stats.add({12.5, 33, 33, false, 7, false, true});                             // adaptive
    const auto parsed = nlohmann::json::parse(stats.json());
    REQUIRE(parsed.at("frames").size() == 4);
    const auto& first = parsed["frames"][0];
    CHECK(first.at("ms").get<double>() == Approx(16.25));
    CHECK(first.at("level").get<int>() == 33);
    CHECK(first.at("drawn_level").get<int>() == 33);
    CHECK(first.at("net_revision").get<std::uint64_t>() == 7);
    CHECK_FALSE(first.contains("after_idle"));
    CHECK_FALSE(first.contains("view_only"));
    CHECK_FALSE(first.contains("adaptive"));
    CHECK(parsed["frames"][1].at("drawn_level").get<int>() == 65);
    CHECK(parsed["frames"][1].at("after_idle").get<bool>());
    CHECK(parsed["frames"][2].at("ms").get<double>() == 0.0);
    CHECK(parsed["frames"][2].at("view_only").get<bool>());
    CHECK_FALSE(parsed["frames"][2].contains("adaptive"));
    CHECK(parsed["frames"][3].at("adaptive").get<bool>());
    CHECK_FALSE(parsed["frames"][3].contains("view_only"));
    CHECK(nlohmann::json::parse(FrameStats{}.json()).at("frames").empty());
}
