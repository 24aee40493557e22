#include "engine/base/error.h"
#include "engine/io/net_file.h"
#include "testing/sample_nets.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace donut;

namespace {

std::string netJson(int rows, int cols, const std::string& pointsText) {
    return "{\"rows\": " + std::to_string(rows) + ", \"cols\": " + std::to_string(cols) + ", \"points\": " + pointsText + "}";
}

// n copies of `one`, or n distinct points [i, 2, 3] when it is empty.
std::string points(int n, const std::string& one = "") {
    std::string s = "[";
    for (int i = 0; i < n; ++i) {
        if (i > 0) s += ",";
        s += one.empty() ? fmt::format("[{}, 2, 3]", i) : one;
    }
    return s + "]";
}

void writeText(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("net file: round trip keeps every float exactly", "[netfile]") {
    auto dir = test::scratchDir("net_roundtrip");
    std::vector<glm::vec3> pts;
    for (int i = 0; i < 35; ++i) pts.emplace_back(0.1f * i, -1.0f / float(i + 3), 1e-7f * float(i) + 3.14159265f);
    const ControlNet net(7, 5, pts);
    saveNet((dir / "n.json").string(), net);
    CHECK(loadNet((dir / "n.json").string()) == net);
}

TEST_CASE("net file: extra keys are allowed", "[netfile]") {
    CHECK_NOTHROW(parseNet("{\"rows\":4,\"cols\":4,\"name\":\"x\",\"points\":" + points(16) + "}", "t.json"));
}

TEST_CASE("net file: every bad input is refused with where and why", "[netfile]") {
    using Catch::Contains;
    CHECK_THROWS_WITH(parseNet("{\"rows\": 4,", "a.json"), Contains("a.json: byte") && Contains("malformed JSON"));
    CHECK_THROWS_WITH(parseNet("[1,2]", "a.json"), Contains("a.json: top level: expected an object, got array"));
    CHECK_THROWS_WITH(parseNet(netJson(4, 4, points(15)), "a.json"),
                      Contains("a.json: points: expected rows x cols = 4 x 4 = 16 points, got 15"));
    CHECK_THROWS_WITH(parseNet(netJson(3, 4, points(12)), "a.json"), Contains("a.json: rows: 3 is out of range (4..256)"));
    CHECK_THROWS_WITH(parseNet(netJson(4, 300, points(1200)), "a.json"), Contains("a.json: cols: 300 is out of range"));
    CHECK_THROWS_WITH(parseNet("{\"rows\": 18446744073709551615, \"cols\": 4, \"points\": []}", "a.json"),
                      Contains("a.json: rows: 18446744073709551615 is out of range (4..256)"));
    CHECK_THROWS_WITH(parseNet("{\"rows\": -9223372036854775808, \"cols\": 4, \"points\": []}", "a.json"),
                      Contains("a.json: rows: -9223372036854775808 is out of range (4..256)"));
    CHECK_THROWS_WITH(parseNet("{\"rows\": 4.5, \"cols\": 4, \"points\": []}", "a.json"),
                      Contains("a.json: rows: expected an integer 4..256, got number"));
    CHECK_THROWS_WITH(parseNet("{\"cols\": 4, \"points\": []}", "a.json"), Contains("a.json: rows: missing"));
    CHECK_THROWS_WITH(parseNet(netJson(4, 4, points(16, "[1, \"2\", 3]")), "a.json"),
                      Contains("a.json: points[0][1]: expected a number, got string"));
    CHECK_THROWS_WITH(parseNet(netJson(4, 4, points(16, "[1, 2]")), "a.json"),
                      Contains("a.json: points[0]: expected [x, y, z], got 2 numbers"));
    CHECK_THROWS_WITH(parseNet(netJson(4, 4, points(16, "[1, 2, 1e39]")), "a.json"),
                      Contains("a.json: points[0] (row 0, col 0): z = 1e+39 is beyond +-1e+18"));
    // JSON has no NaN/Infinity literals: nlohmann rejects them as malformed.
    CHECK_THROWS_WITH(parseNet(netJson(4, 4, points(16, "[1, 2, NaN]")), "a.json"), Contains("malformed JSON"));
    CHECK_THROWS_WITH(parseNet(netJson(4, 4, points(16, "[1, 2, Infinity]")), "a.json"), Contains("malformed JSON"));
    CHECK_THROWS_WITH(loadNet("/nonexistent/dir/x.json"), Contains("cannot read '/nonexistent/dir/x.json'"));
    // The acceptance rule of docs/nets.md, named with the file and the point.
    CHECK_THROWS_WITH(parseNet(netJson(4, 4, points(16, "[0, 0, 0]")), "zeros.json"),
                      Contains("zeros.json: points: all 16 points coincide at (0, 0, 0): the net has no extent"));
    std::string big = "[";
    for (int i = 0; i < 16; ++i) big += fmt::format("{}{}", i ? "," : "", i == 5 ? "[2e37, 0, 0]" : "[0, 0, 0]");
    CHECK_THROWS_WITH(parseNet(netJson(4, 4, big + "]"), "big.json"),
                      Contains("big.json: points[5] (row 1, col 1): x = 2e+37 is beyond +-1e+18"));
}

TEST_CASE("net file: a save interrupted before the rename leaves the old file intact", "[netfile]") {
    auto dir = test::scratchDir("net_interrupted");
    const auto path = (dir / "net.json").string();
    const ControlNet original = ControlNet::defaultDonut();
    saveNet(path, original);
    ControlNet edited = original;
    edited.setPoint(3, glm::vec3(9.0f, 9.0f, 9.0f));
    AtomicWriteHooks crash;
    crash.beforeRename = [](const std::string&) { throw Error("simulated crash"); };
    CHECK_THROWS_WITH(saveNet(path, edited, crash), "simulated crash");
    CHECK(loadNet(path) == original);
    // No temporary file is left behind.
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
    CHECK(files == 1);
}

TEST_CASE("net file: a save into a missing or read-only place fails and keeps the old file", "[netfile]") {
    using Catch::Contains;
    const ControlNet net = ControlNet::defaultDonut();
    CHECK_THROWS_WITH(saveNet("/nonexistent/dir/net.json", net), Contains("cannot write '/nonexistent/dir/net.json'"));
    auto dir = test::scratchDir("net_readonly");
    const auto path = (dir / "net.json").string();
    writeText(path, "old contents");
    std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    if (::geteuid() != 0) {  // root ignores directory permissions
        CHECK_THROWS_WITH(saveNet(path, net), Contains("cannot write") && Contains("Permission denied"));
    }
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    if (::geteuid() != 0) CHECK(text == "old contents");
}

// The rest of the net (docs/nets.md, "The file"): "u" and "v" (closure and
// knots) and "weights", optional, written only where they are not the default.
namespace {

// A rows x cols file of distinct points with `extra` keys after them.
std::string netFile(int rows, int cols, const std::string& extra) {
    return "{\"rows\": " + std::to_string(rows) + ", \"cols\": " + std::to_string(cols) +
           ", \"points\": " + points(rows * cols) + (extra.empty() ? "" : ", " + extra) + "}";
}

// n weights of 1 but `at`, which is `value` (a JSON number or anything else).
std::string weightList(int n, int at = -1, const std::string& value = "1") {
    std::string s = "[";
    for (int i = 0; i < n; ++i) s += fmt::format("{}{}", i ? ", " : "", i == at ? value : "1");
    return s + "]";
}

std::vector<glm::vec3> distinctPoints(int rows, int cols) {
    std::vector<glm::vec3> pts;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) pts.emplace_back(0.5f * float(r) - 0.1f * float(c), float(c * c) / 3.0f, float((r + c) % 3));
    return pts;
}

std::string refusalOf(const std::string& text) {
    try {
        parseNet(text, "a.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

TEST_CASE("net file: a net of the seed's kind is written byte for byte as before", "[netfile]") {
    // Today's format, written out by hand, not by the program.
    const std::string seed =
        "{\n  \"rows\": 4,\n  \"cols\": 4,\n  \"points\": [\n"
        "    [2, 2, -2],\n    [6, 6, -2],\n    [6, 6, 2],\n    [2, 2, 2],\n"
        "    [-2, 2, -2],\n    [-6, 6, -2],\n    [-6, 6, 2],\n    [-2, 2, 2],\n"
        "    [-2, -2, -2],\n    [-6, -6, -2],\n    [-6, -6, 2],\n    [-2, -2, 2],\n"
        "    [2, -2, -2],\n    [6, -6, -2],\n    [6, -6, 2],\n    [2, -2, 2]\n"
        "  ]\n}\n";
    CHECK(formatNet(ControlNet::defaultDonut()) == seed);
    CHECK(parseNet(seed, "seed.json") == ControlNet::defaultDonut());

    ControlNet edited = ControlNet::defaultDonut();
    edited.setPoint(0, glm::vec3(0.1f, -0.25f, 1e-7f));
    edited.setPoint(15, glm::vec3(1e18f, 3.5f, -1.0f / 3.0f));
    const std::string expected =
        "{\n  \"rows\": 4,\n  \"cols\": 4,\n  \"points\": [\n"
        "    [0.1, -0.25, 1e-07],\n    [6, 6, -2],\n    [6, 6, 2],\n    [2, 2, 2],\n"
        "    [-2, 2, -2],\n    [-6, 6, -2],\n    [-6, 6, 2],\n    [-2, 2, 2],\n"
        "    [-2, -2, -2],\n    [-6, -6, -2],\n    [-6, -6, 2],\n    [-2, -2, 2],\n"
        "    [2, -2, -2],\n    [6, -6, -2],\n    [6, -6, 2],\n    [1e+18, 3.5, -0.33333334]\n"
        "  ]\n}\n";
    CHECK(formatNet(edited) == expected);
    CHECK(parseNet(expected, "edited.json") == edited);

    // Explicit defaults read as the seed's kind and are written as today's
    // format: all weights 1, a periodic direction without knots.
    const ControlNet same = parseNet(
        netFile(4, 4, "\"u\": {\"closure\": \"periodic\"}, \"v\": {}, \"weights\": " + weightList(16)), "d.json");
    CHECK(same == parseNet(netFile(4, 4, ""), "plain.json"));
    CHECK(same.uniformPeriodic());
    CHECK_FALSE(same.rational());
    CHECK(formatNet(same) == formatNet(parseNet(netFile(4, 4, ""), "plain.json")));
    CHECK(formatNet(same).find("\"u\"") == std::string::npos);
    CHECK(formatNet(same).find("\"weights\"") == std::string::npos);
}

TEST_CASE("net file: the new keys as written", "[netfile]") {
    std::vector<float> weights(16, 1.0f);
    weights[1] = 0.5f;
    weights[14] = 2.25f;
    const ControlNet net(4, 4, distinctPoints(4, 4), {Closure::clamped, {}}, {Closure::periodic, {0, 0.1, 0.5, 1.0 / 3.0 + 1, 2}},
                         weights);
    const std::string text = formatNet(net);
    INFO(text);
    CHECK(text.rfind("{\n  \"rows\": 4,\n  \"cols\": 4,\n"
                     "  \"u\": {\"closure\": \"clamped\"},\n"
                     "  \"v\": {\"closure\": \"periodic\", \"knots\": [0, 0.1, 0.5, 1.3333333333333333, 2]},\n"
                     "  \"points\": [\n    [0, 0, 0],\n",
                     0) == 0);
    const std::string tail = "  ],\n  \"weights\": [\n    1, 0.5, 1, 1,\n    1, 1, 1, 1,\n    1, 1, 1, 1,\n    1, 1, 2.25, 1\n  ]\n}\n";
    REQUIRE(text.size() > tail.size());
    CHECK(text.substr(text.size() - tail.size()) == tail);
    CHECK(parseNet(text, "n.json") == net);
    // Knots are doubles: the shortest text that reads back as the same double.
    const ControlNet fine(4, 4, distinctPoints(4, 4), {Closure::periodic, {0.1, 0.2, 0.1 + 0.2, 0.7, 1e12}}, {});
    CHECK_THAT(formatNet(fine),
               Catch::Contains("\"u\": {\"closure\": \"periodic\", \"knots\": [0.1, 0.2, 0.30000000000000004, 0.7, "
                               "1000000000000]},"));
    CHECK(parseNet(formatNet(fine), "fine.json") == fine);
}

TEST_CASE("net file: files of every kind are read", "[netfile]") {
    SECTION("clamped in u only: 4 rows give 1 span") {
        const ControlNet net = parseNet(netFile(4, 5, "\"u\": {\"closure\": \"clamped\"}"), "c.json");
        CHECK(net.uDirection() == SplineDirection{Closure::clamped, {}});
        CHECK(net.vDirection() == SplineDirection{});
        CHECK(net.patchRows() == 1);
        CHECK(net.patchCols() == 5);
        CHECK_FALSE(net.uniformPeriodic());
    }
    SECTION("clamped in v only, with knots") {
        const ControlNet net = parseNet(netFile(4, 5, "\"v\": {\"closure\": \"clamped\", \"knots\": [0, 0.5, 2]}"), "c.json");
        CHECK(net.vDirection() == SplineDirection{Closure::clamped, {0, 0.5, 2}});
        CHECK(net.patchCols() == 2);
    }
    SECTION("clamped both ways with a triple interior knot") {
        const ControlNet net =
            parseNet(netFile(7, 4, "\"u\": {\"closure\": \"clamped\", \"knots\": [0, 2, 2, 2, 3]}, \"v\": {\"closure\": "
                                   "\"clamped\", \"knots\": [-1, 1]}"),
                     "c.json");
        CHECK(net.uDirection().knots == std::vector<double>{0, 2, 2, 2, 3});
        CHECK(net.patchRows() == 2);  // spans 0 and 3; 1 and 2 are empty
        CHECK(net.patchCols() == 1);
    }
    SECTION("periodic with knots of its own (closure left out), a triple knot at the seam") {
        const ControlNet net = parseNet(netFile(4, 4, "\"u\": {\"knots\": [0, 1, 1, 1, 2]}, \"v\": {\"knots\": [0, 0, 0, 1, 2]}"), "p.json");
        CHECK(net.uDirection() == SplineDirection{Closure::periodic, {0, 1, 1, 1, 2}});
        CHECK(net.patchRows() == 2);
        CHECK(net.patchCols() == 2);
    }
    SECTION("an empty knot list is the uniform one; integers and unsigned integers are knots") {
        CHECK(parseNet(netFile(4, 4, "\"u\": {\"knots\": []}"), "e.json").uDirection() == SplineDirection{});
        CHECK(parseNet(netFile(4, 4, "\"u\": {\"knots\": [-3, 0, 1000000000000, 1000000000000, 1000000000000]}"), "e.json")
                  .uDirection()
                  .knots == std::vector<double>{-3, 0, 1e12, 1e12, 1e12});
    }
    SECTION("weights, row-major") {
        const ControlNet net = parseNet(netFile(4, 5, "\"weights\": " + weightList(20, 7, "0.001")), "w.json");
        CHECK(net.rational());
        CHECK(net.weight(7) == 0.001f);
        CHECK(net.weight(6) == 1.0f);
        CHECK(parseNet(netFile(4, 4, "\"weights\": " + weightList(16, 3, "10000")), "w.json").weight(3) == 10000.0f);
        CHECK_FALSE(net.uniformPeriodic());
    }
    SECTION("keys inside u and v other than closure and knots are ignored, like those outside") {
        CHECK(parseNet(netFile(4, 4, "\"u\": {\"note\": 1, \"closure\": \"clamped\"}"), "x.json").uDirection().closure ==
              Closure::clamped);
    }
}

TEST_CASE("net file: every bad direction or weight is refused with where and why", "[netfile]") {
    using Catch::Contains;
    // Types and counts.
    CHECK(refusalOf(netFile(4, 4, "\"u\": [0, 1]")) ==
          "a.json: u: expected an object {\"closure\": \"periodic\" | \"clamped\", \"knots\": [...]}, got array");
    CHECK(refusalOf(netFile(4, 4, "\"v\": null")) ==
          "a.json: v: expected an object {\"closure\": \"periodic\" | \"clamped\", \"knots\": [...]}, got null");
    CHECK(refusalOf(netFile(4, 4, "\"u\": {\"closure\": \"open\"}")) ==
          "a.json: u.closure: expected \"periodic\" or \"clamped\", got \"open\"");
    CHECK(refusalOf(netFile(4, 4, "\"v\": {\"closure\": 1}")) ==
          "a.json: v.closure: expected \"periodic\" or \"clamped\", got number");
    CHECK(refusalOf(netFile(4, 4, "\"u\": {\"knots\": {\"0\": 1}}")) == "a.json: u.knots: expected an array of numbers, got object");
    CHECK(refusalOf(netFile(4, 4, "\"u\": {\"knots\": [0, 1, \"2\", 3, 4]}")) ==
          "a.json: u.knots[2]: expected a number, got \"2\"");
    CHECK(refusalOf(netFile(4, 4, "\"v\": {\"knots\": [0, 1, [2], 3, 4]}")) == "a.json: v.knots[2]: expected a number, got array");
    CHECK(refusalOf(netFile(4, 4, "\"u\": {\"knots\": [0, 1, 2, 3]}")) ==
          "a.json: u.knots: has 4 knots; a periodic direction of 4 points has 4 spans, so it needs 5 (one per span end)");
    CHECK_THAT(refusalOf(netFile(6, 4, "\"u\": {\"closure\": \"clamped\", \"knots\": [0, 1, 2, 3, 4, 5, 6]}")),
               Contains("a.json: u.knots: has 7 knots; a clamped direction of 6 points has 3 spans, so it needs 4"));
    // The rule of checkDirection, placed on the knot it names.
    CHECK(refusalOf(netFile(4, 5, "\"v\": {\"knots\": [0, 1, 2, 1, 3, 4]}")) ==
          "a.json: v.knots[3]: knots[3] = 1 is below knots[2] = 2: knots must not decrease");
    CHECK(refusalOf(netFile(8, 4, "\"u\": {\"knots\": [0, 1, 2, 2, 2, 2, 3, 4, 5]}")) ==
          "a.json: u.knots[2]: knot 2 (knots[2]) has multiplicity 4: at most 3 (a crease); more would cut the surface "
          "apart");
    CHECK(refusalOf(netFile(8, 4, "\"u\": {\"knots\": [0, 0, 0, 1, 2, 3, 4, 5, 5]}")) ==
          "a.json: u.knots[0]: knot 0 (knots[0]) has multiplicity 4, counted across the seam: at most 3 (a crease); "
          "more would cut the surface apart");
    CHECK(refusalOf(netFile(6, 4, "\"u\": {\"closure\": \"clamped\", \"knots\": [0, 0, 1, 2]}")) ==
          "a.json: u.knots[1]: knots[1] repeats the end knot 0: a clamped end already has multiplicity 4");
    CHECK(refusalOf(netFile(4, 6, "\"v\": {\"closure\": \"clamped\", \"knots\": [0, 1, 2, 2]}")) ==
          "a.json: v.knots[2]: knots[2] repeats the end knot 2: a clamped end already has multiplicity 4");
    CHECK(refusalOf(netFile(4, 4, "\"u\": {\"knots\": [1, 1, 1, 1, 1]}")) ==
          "a.json: u.knots: all knots are 1: the domain is empty, so there is no surface");
    CHECK(refusalOf(netFile(4, 4, "\"u\": {\"knots\": [0, 2e12, 3e12, 4e12, 5e12]}")) ==
          "a.json: u.knots[1]: knots[1] = 2e+12 is beyond +-1e+12, the largest knot (docs/nets.md)");
    CHECK(refusalOf(netFile(4, 4, "\"u\": {\"knots\": [-1000000000001, 0, 1, 2, 3]}")) ==
          "a.json: u.knots[0]: knots[0] = -1e+12 is beyond +-1e+12, the largest knot (docs/nets.md)");
    CHECK_THAT(refusalOf(netFile(4, 4, "\"u\": {\"knots\": [0, 1, 2, 3, 1e400]}")), Contains("a.json: number: too large to read"));
    CHECK_THAT(refusalOf(netFile(4, 4, "\"u\": {\"knots\": [0, 1, 2, 3, NaN]}")), Contains("malformed JSON"));

    // Weights.
    CHECK(refusalOf(netFile(4, 4, "\"weights\": {\"0\": 1}")) ==
          "a.json: weights: expected an array of rows x cols = 16 numbers, got object");
    CHECK(refusalOf(netFile(4, 4, "\"weights\": " + weightList(15))) ==
          "a.json: weights: expected one per point, rows x cols = 4 x 4 = 16, got 15");
    CHECK(refusalOf(netFile(4, 4, "\"weights\": " + weightList(17))) ==
          "a.json: weights: expected one per point, rows x cols = 4 x 4 = 16, got 17");
    CHECK(refusalOf(netFile(4, 4, "\"weights\": []")) == "a.json: weights: expected one per point, rows x cols = 4 x 4 = 16, got 0");
    CHECK(refusalOf(netFile(4, 4, "\"weights\": " + weightList(16, 5, "\"2\""))) ==
          "a.json: weights[5] (row 1, col 1): expected a number, got \"2\"");
    CHECK(refusalOf(netFile(4, 4, "\"weights\": " + weightList(16, 5, "null"))) ==
          "a.json: weights[5] (row 1, col 1): expected a number, got null");
    CHECK(refusalOf(netFile(4, 4, "\"weights\": " + weightList(16, 5, "0"))) ==
          "a.json: weights[5] (row 1, col 1): w = 0 is not positive (a weight must be > 0)");
    CHECK(refusalOf(netFile(4, 5, "\"weights\": " + weightList(20, 13, "-2"))) ==
          "a.json: weights[13] (row 2, col 3): w = -2 is not positive (a weight must be > 0)");
    CHECK(refusalOf(netFile(4, 4, "\"weights\": " + weightList(16, 5, "1e39"))) ==
          "a.json: weights[5] (row 1, col 1): w = 1e+39 is beyond the largest float, 3.40282e+38");
    CHECK(refusalOf(netFile(4, 4, "\"weights\": " + weightList(16, 5, "1e-50"))) ==
          "a.json: weights[5] (row 1, col 1): w = 1e-50 is below the smallest positive float, 1.4013e-45");
    CHECK_THAT(refusalOf(netFile(4, 4, "\"weights\": " + weightList(16, 5, "NaN"))), Contains("malformed JSON"));
    CHECK(refusalOf(netFile(4, 4, "\"weights\": " + weightList(16, 5, "10001"))) ==
          "a.json: weights: the weights span 1 (point 0 (row 0, col 0)) to 10001 (point 5 (row 1, col 1)), a ratio of "
          "1e+04: at most 10000 (docs/nets.md: beyond it float evaluation loses the tangents' digits)");
    CHECK_THAT(refusalOf(netFile(4, 4, "\"weights\": " + weightList(16, 9, "0.00009"))),
               Contains("a.json: weights: the weights span 9e-05 (point 9 (row 2, col 1)) to 1 (point 15 (row 3, col 3))"));

    // A refused file changes nothing: the caller's net stays as it was.
    ControlNet current = ControlNet::defaultDonut();
    CHECK_THROWS_AS(current = parseNet(netFile(4, 4, "\"weights\": " + weightList(16, 5, "0")), "a.json"), Error);
    CHECK(current == ControlNet::defaultDonut());
}

TEST_CASE("net file: nets of every kind save and load as the same net", "[netfile]") {
    auto dir = test::scratchDir("net_kinds_roundtrip");
    std::vector<float> weights;
    for (int i = 0; i < 7 * 6; ++i) weights.push_back(i % 5 == 0 ? 1e-4f * float(i + 1) : 1.0f / float(i + 3));
    std::vector<float> spread(7 * 6, 1e4f);
    spread[17] = 1.0f;
    const std::vector<ControlNet> nets = {
        ControlNet(7, 6, distinctPoints(7, 6)),
        ControlNet(7, 6, distinctPoints(7, 6), {Closure::periodic, {-0.1, 0.2, 0.2, 0.2, 1.0 / 7.0 + 1, 2, 3, 4e11}}, {}),
        ControlNet(7, 6, distinctPoints(7, 6), {Closure::clamped, {}}, {}),
        ControlNet(7, 6, distinctPoints(7, 6), {}, {Closure::clamped, {1e-9, 2e-9, 3.000000001e-9, 1}}),
        ControlNet(7, 6, distinctPoints(7, 6), {Closure::clamped, {0, 1, 1, 1, 2}}, {Closure::clamped, {}}, weights),
        ControlNet(7, 6, distinctPoints(7, 6), {Closure::periodic, {0, 0, 0, 1, 2, 3, 4, 5}},
                   {Closure::periodic, {-1e12, -1, 0, 0, 0, 1e12, 1e12}}, spread),
        ControlNet(7, 6, distinctPoints(7, 6), {}, {}, weights),
    };
    for (std::size_t k = 0; k < nets.size(); ++k) {
        INFO("net " << k << ":\n" << formatNet(nets[k]));
        const auto path = (dir / fmt::format("net{}.json", k)).string();
        saveNet(path, nets[k]);
        const ControlNet back = loadNet(path);
        CHECK(back == nets[k]);
        CHECK(back.weights() == nets[k].weights());
        CHECK(formatNet(back) == formatNet(nets[k]));
    }
}

TEST_CASE("net file: random nets of all 16 kinds read back as the same net", "[netfile]") {
    int nets = 0;
    for (const NurbsKind& kind : allNurbsKinds())
        for (unsigned seed = 1; seed <= 8; ++seed) {
            const ControlNet net = randomNurbsNet(kind, seed);
            const std::string text = formatNet(net);
            INFO(text);
            REQUIRE(parseNet(text, "random.json") == net);
            // Only what is not the default is written.
            CHECK((text.find("\"u\"") != std::string::npos) == !(net.uDirection() == SplineDirection{}));
            CHECK((text.find("\"v\"") != std::string::npos) == !(net.vDirection() == SplineDirection{}));
            CHECK((text.find("\"weights\"") != std::string::npos) == net.rational());
            ++nets;
        }
    CHECK(nets == 128);
}

TEST_CASE("net file: STEP and IGES names go to the CAD reader, and with none installed one line says what to install",
          "[netfile]") {
    CHECK(isCadNetPath("dir.json/x.STEP"));
    CHECK(isCadNetPath("x.stp"));
    CHECK(isCadNetPath("x.iges"));
    CHECK(isCadNetPath("x.IGS"));
    CHECK_FALSE(isCadNetPath("x.step.json"));
    CHECK_FALSE(isCadNetPath("step"));
    // The engine's tests install no reader (the app does, where OpenCASCADE is built).
    CHECK_THROWS_WITH(loadNet("missing.step"),
                      "cannot read 'missing.step': STEP and IGES need OpenCASCADE, which this build of donut lacks "
                      "(install libocct-data-exchange-dev libocct-modeling-algorithms-dev, as scripts/setup does, and "
                      "build with DONUT_WITH_OCCT=ON)");
    // The editor saves to where it loaded from: never JSON under a CAD name.
    const auto dir = test::scratchDir("net_file_cad_save");
    const std::string step = (dir / "torus.step").string();
    CHECK_THROWS_WITH(saveNet(step, ControlNet::defaultDonut()),
                      fmt::format("cannot save '{}': nets are saved as JSON (a .json name); `donut export --out "
                                  "torus.step` writes STEP and IGES",
                                  step));
    CHECK_FALSE(std::filesystem::exists(step));
}
