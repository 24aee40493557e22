#include "tests/app/run_donut.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace donut;

TEST_CASE("donut --bindings prints the legend of config/bindings.json", "[bindings]") {
    const auto run = test::runDonut("--bindings");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    // config/bindings.json binds undo to Ctrl+Z and the gamepad's Back button,
    // and tessellation up to ']' with repeat.
    CHECK_THAT(run.output, Catch::Contains("undo") && Catch::Contains("Ctrl+Z") && Catch::Contains("Back"));
    CHECK_THAT(run.output, Catch::Contains("tessellation_up") && Catch::Contains("] (repeat)"));
}

TEST_CASE("donut --bindings with a bad bindings file names the file and fails", "[bindings]") {
    const auto dir = test::scratchDir("bindings_legend_bad");
    const auto path = (dir / "bindings.json").string();
    std::ofstream(path) << R"({"contexts": [{"name": "edit", "priority": 1, "bindings": [{"action": "no_such_action", "input": "/keyboard/key/q"}]}]})";
    const auto run = test::runDonut("--bindings --bindings-file " + path);
    INFO(run.output);
    CHECK(run.exitCode == 1);
    CHECK_THAT(run.output, Catch::Contains(path));
}
