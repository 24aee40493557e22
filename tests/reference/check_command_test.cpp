// `donut check` as a user runs it: the real binary, headless.
#include "reference_test_support.h"

#include "engine/net_file.h"
#include "engine/sample_nets.h"
#include "support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

using namespace donut;

namespace {

struct Run {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

Run runDonut(const std::string& arguments) {
    Run run;
    FILE* pipe = ::popen((std::string(DONUT_BINARY) + " " + arguments + " 2>&1").c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::array<char, 4096> buffer{};
    for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
        run.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

}  // namespace

TEST_CASE("donut check passes on the default donut and prints the table", "[cli][check]") {
    const Run run = runDonut("check --tess 9");
    INFO(run.output);
    CHECK(run.exitCode == 0);
    CHECK(run.output.find("level N = 9") != std::string::npos);
    for (const char* name : {"pointwise.position", "pointwise.tangent", "pointwise.normal", "mesh.closed",
                             "mesh.orientation", "mesh.hausdorff", "convergence"})
        CHECK(run.output.find(std::string(name)) != std::string::npos);
    CHECK(run.output.find("FAIL") == std::string::npos);
    CHECK(run.output.find("rel.error") != std::string::npos);  // the convergence table
    CHECK(run.output.find("all checks passed") != std::string::npos);
}

TEST_CASE("donut check --json prints one JSON report", "[cli][check]") {
    const auto dir = test::scratchDir("check_json");
    const auto path = dir / "net.json";
    saveNet(path.string(), test::randomNet(5, 7, 101));
    const Run run = runDonut("check --tess 5 --json --net " + path.string());
    INFO(run.output);
    CHECK(run.exitCode == 0);
    const auto doc = nlohmann::json::parse(run.output);
    CHECK(doc["passed"] == true);
    CHECK(doc["rows"] == 5);
    CHECK(doc["cols"] == 7);
    CHECK(doc["checks"].size() == 7);
    CHECK(doc["convergence"]["rows"].size() >= 3);
}

TEST_CASE("donut check fails naming the checks a folded net fails", "[cli][check]") {
    // A planar periodic net folds the surface onto itself: it encloses no
    // volume and its vertices coincide, so the mesh is not a manifold torus.
    std::vector<glm::vec3> points;
    for (int i = 0; i < 30; ++i) points.emplace_back(float(i % 6), float(i / 6), 0.0f);
    const auto dir = test::scratchDir("check_folded");
    const auto path = dir / "flat.json";
    saveNet(path.string(), ControlNet(5, 6, points));
    const Run run = runDonut("check --tess 9 --net " + path.string());
    INFO(run.output);
    CHECK(run.exitCode == 1);
    const auto failedAt = run.output.rfind("FAILED: ");
    REQUIRE(failedAt != std::string::npos);
    const std::string failed = run.output.substr(failedAt);
    CHECK(failed.find("mesh.closed") != std::string::npos);
    CHECK(run.output.find("mesh.closed          FAIL") != std::string::npos);
}

TEST_CASE("donut check refuses a bad net file or level with one line and exit 1", "[cli][check]") {
    const auto dir = test::scratchDir("check_bad");
    const auto bad = dir / "bad.json";
    { std::ofstream(bad) << R"({"rows": 4, "cols": 4, "points": [[0, 0]]})"; }
    for (const auto& [arguments, message] : std::vector<std::pair<std::string, std::string>>{
             {"check --net " + bad.string(), "bad.json"},
             {"check --net " + (dir / "missing.json").string(), "missing.json"},
             {"check --tess 1", "below the minimum 2"},
             {"check --tess 100000", "above the maximum"}}) {
        const Run run = runDonut(arguments);
        INFO(arguments << "\n" << run.output);
        CHECK(run.exitCode == 1);
        CHECK(run.output.find(message) != std::string::npos);
        CHECK(run.output.find("donut check:") == std::string::npos);  // no report started
    }
}

TEST_CASE("donut check explains a collapsed ring row and refuses a net with no extent", "[cli][check]") {
    const auto dir = test::scratchDir("check_collapsed");
    const auto path = dir / "collapsed.json";
    saveNet(path.string(), collapseRingRow(ControlNet::defaultDonut(), 0));
    const Run run = runDonut("check --tess 9 --net " + path.string());
    INFO(run.output);
    CHECK(run.exitCode == 1);
    CHECK(run.output.find("FAILED: mesh.closed\n") != std::string::npos);
    CHECK(run.output.find("mesh.closed fails because the surface touches itself: 12 pairs") != std::string::npos);
    CHECK(run.output.find("2 singular points") != std::string::npos);
    CHECK(run.output.find("Euler characteristic 0: closed") != std::string::npos);
    for (const char* notFinite : {"nan", "inf"}) CHECK(run.output.find(notFinite) == std::string::npos);
    const Run json = runDonut("check --tess 9 --json --net " + path.string());
    INFO(json.output);
    const auto doc = nlohmann::json::parse(json.output);
    CHECK(doc["diagnosis"]["touching_pair_count"] == 12);
    CHECK(json.output.find("null") == std::string::npos);  // every figure has a value

    std::string zeros = R"({"rows": 4, "cols": 4, "points": [[0,0,0])";
    for (int i = 1; i < 16; ++i) zeros += ",[0,0,0]";
    { std::ofstream(dir / "zeros.json") << zeros << "]}"; }
    const Run refused = runDonut("check --net " + (dir / "zeros.json").string());
    CHECK(refused.exitCode == 1);
    CHECK(refused.output.find("zeros.json: points: all 16 points coincide at (0, 0, 0)") != std::string::npos);
    CHECK(refused.output.find("donut check:") == std::string::npos);
}

TEST_CASE("donut check --deflection: the default donut within 1e-3, with the uniform comparison", "[cli][check][adaptive]") {
    const Run run = runDonut("check --deflection 1e-3 --json");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    const auto doc = nlohmann::json::parse(run.output);
    CHECK(doc["passed"] == true);
    CHECK(doc["max_deviation"].get<double>() <= 1e-3);
    CHECK(doc["samples"].get<double>() > 1e6);
    CHECK(doc["levels"]["min"].get<int>() >= 2);
    CHECK(doc["levels"]["min"].get<int>() <= doc["levels"]["max"].get<int>());
    // Today's export at N = 33 misses 1e-3 (issue 15: 2.4e-3), so the uniform level is finer.
    CHECK(doc["uniform"]["level"].get<int>() > 33);
    // Issue 23: levels lowered by sampling beat the coarsest uniform square grid, and say so.
    CHECK(doc["triangles"].get<double>() <= 0.8 * doc["uniform"]["triangles"].get<double>());
    CHECK(doc["triangles"].get<double>() < doc["bounded_triangles"].get<double>());
    CHECK(doc["guarantee"].get<std::string>().find("sampled: every triangle within 0.001") == 0);
    // The best uniform grid per direction is no worse than the square one.
    CHECK(doc["uniform_grid"]["triangles"].get<double>() <= doc["uniform"]["triangles"].get<double>());
    CHECK(doc["uniform_grid"]["level_u"].get<int>() != doc["uniform_grid"]["level_v"].get<int>());
    std::vector<std::string> names;
    for (const auto& c : doc["checks"]) names.push_back(c["name"]);
    CHECK(names == std::vector<std::string>{"adaptive.deviation", "mesh.closed", "mesh.orientation"});
}

TEST_CASE("donut check --deflection: random nets within 1e-3 of the reference", "[cli][check][adaptive]") {
    const auto dir = test::scratchDir("check_adaptive_random");
    for (unsigned seed : {3u, 14u}) {
        const auto path = dir / ("net" + std::to_string(seed) + ".json");
        saveNet(path.string(), test::randomNet(4 + int(seed % 2), 5, seed));
        const Run run = runDonut("check --deflection 1e-3 --json --net " + path.string());
        INFO(run.output);
        REQUIRE(run.exitCode == 0);
        const auto doc = nlohmann::json::parse(run.output);
        CHECK(doc["max_deviation"].get<double>() <= 1e-3);
        std::vector<std::string> names;
        for (const auto& c : doc["checks"]) {
            names.push_back(c["name"].get<std::string>());
            CHECK(c["passed"] == true);
        }
        CHECK(names == std::vector<std::string>{"adaptive.deviation", "mesh.closed", "mesh.orientation"});
    }
}

TEST_CASE("donut check --deflection: the bumped 24 x 24 net needs at most 25 percent of uniform", "[cli][check][adaptive]") {
    const auto dir = test::scratchDir("check_adaptive_bump");
    const auto path = dir / "bumped.json";
    saveNet(path.string(), bumpedTorus(24, 24));
    const Run run = runDonut("check --deflection 2e-3 --net " + path.string());
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    CHECK(run.output.find("adaptive / uniform = 0.") != std::string::npos);
    CHECK(run.output.find("levels sampled: every triangle within 0.002 at its barycentric points (i, j, k) / 12") !=
          std::string::npos);
    CHECK(run.output.find("coarsest uniform grid meeting it: N_u x N_v = ") != std::string::npos);
    const Run json = runDonut("check --deflection 2e-3 --json --net " + path.string());
    const auto doc = nlohmann::json::parse(json.output);
    CHECK(doc["triangles"].get<double>() <= 0.25 * doc["uniform"]["triangles"].get<double>());
}
