// Replays what the fuzzers found (tests/fuzz_regressions/<target>/) and their
// seed corpora (fuzz/corpus/<target>/) through the parsers with the fuzz
// targets' contract: a file is either read or refused with donut::Error, never
// another exception or a crash (the ASan build of scripts/test runs this too).
// fuzz_surface and fuzz_editor are linked in and run as they are.
#include "engine/base/atomic_file.h"
#include "engine/base/error.h"
#include "engine/io/bump_file.h"
#include "engine/io/net_file.h"
#include "engine/scene/bump_image.h"
#include "engine/scene/render_config.h"
#if DONUT_FUZZ_WITH_INPUT
#include "editor/input/editor_actions.h"
#include "input/bindings_file.h"
#include "input/trace.h"
#endif

#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

using namespace donut;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputsOf(const std::string& target) {
    std::vector<fs::path> files;
    for (const fs::path& dir : {fs::path(DONUT_FUZZ_REGRESSIONS_DIR) / target, fs::path(DONUT_FUZZ_CORPUS_DIR) / target})
        if (fs::is_directory(dir))
            for (const auto& entry : fs::directory_iterator(dir))
                if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

// Reads or refuses; only donut::Error counts as a refusal.
void readOrRefuse(const std::function<void(std::string_view, const std::string&)>& parse, const fs::path& file) {
    try {
        parse(readFile(file.string()), file.filename().string());
    } catch (const Error&) {
    }
}

void replayAll(const std::string& target, const std::function<void(std::string_view, const std::string&)>& parse) {
    const auto files = inputsOf(target);
    REQUIRE(!files.empty());  // at least the seed corpus
    for (const auto& file : files) {
        INFO(file.string());
        CHECK_NOTHROW(readOrRefuse(parse, file));
    }
}

}  // namespace

extern "C" int fuzzNetInput(const std::uint8_t* data, std::size_t size);

TEST_CASE("fuzz regressions: net files are read or refused with a message", "[fuzz]") {
    replayAll("net", [](std::string_view text, const std::string& name) { parseNet(text, name); });
    // fuzz_net's invariants too (the acceptance rule as docs/nets.md states
    // it, the round trip): they abort on failure.
    replayAll("net", [](std::string_view text, const std::string&) {
        fuzzNetInput(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    });
}

// The hand-made seeds of the NURBS fields (issue 36): each bad_* one breaks
// the rule of docs/nets.md in one place, which the refusal names; the others
// are nets the rule accepts.
TEST_CASE("fuzz regressions: the NURBS seeds are refused where they break the rule and the others are read", "[fuzz]") {
    using Catch::Contains;
    const std::string dir = std::string(DONUT_FUZZ_CORPUS_DIR) + "/net/";
    const std::vector<std::pair<std::string, std::string>> refused = {
        {"bad_knots_multiplicity4.json", "u.knots[1]: knot 1 (knots[1]) has multiplicity 4"},
        {"bad_knots_seam_multiplicity.json", "u.knots[0]: knot 0 (knots[0]) has multiplicity 4, counted across the seam"},
        {"bad_knots_decreasing.json", "v.knots[2]: knots[2] = 1 is below knots[1] = 2"},
        {"bad_clamped_end_repeat.json", "u.knots[1]: knots[1] repeats the end knot 0"},
        {"bad_knots_empty_domain.json", "u.knots: all knots are 2: the domain is empty"},
        {"bad_knot_count_periodic.json", "v.knots: has 6 knots; a periodic direction of 4 points has 4 spans, so it needs 5"},
        {"bad_knot_count.json", "u.knots: has 3 knots; a clamped direction of 4 points has 1 spans, so it needs 2"},
        {"bad_knot_beyond_bound.json", "u.knots[1]: knots[1] = 2e+12 is beyond +-1e+12"},
        {"bad_knot_nan.json", "malformed JSON"},
        {"bad_knot_string.json", "u.knots[2]: expected a number, got \"2\""},
        {"bad_knots_object.json", "u.knots: expected an array of numbers, got object"},
        {"bad_direction_array.json", "v: expected an object"},
        {"bad_closure.json", "u.closure: expected \"periodic\" or \"clamped\", got \"open\""},
        {"bad_weight_zero.json", "weights[5] (row 1, col 1): w = 0 is not positive"},
        {"bad_weight_negative.json", "weights[9] (row 2, col 1): w = -2 is not positive"},
        {"bad_weight_nan.json", "malformed JSON"},
        {"bad_weight_infinity.json", "malformed JSON"},
        {"bad_weight_beyond_float.json", "weights[5] (row 1, col 1): w = 1e+39 is beyond the largest float"},
        {"bad_weight_below_float.json", "weights[5] (row 1, col 1): w = 1e-50 is below the smallest positive float"},
        {"bad_weight_spread_float_rounding.json", "weights: the weights span"},
        {"bad_weights_spread.json", "weights: the weights span 1"},
        {"bad_weights_count.json", "weights: expected one per point, rows x cols = 4 x 4 = 16, got 15"},
        {"bad_weights_object.json", "weights: expected an array of rows x cols = 16 numbers, got object"},
        {"bad_weight_string.json", "weights[5] (row 1, col 1): expected a number, got \"2\""},
    };
    for (const auto& [file, why] : refused) {
        INFO(file);
        CHECK_THROWS_WITH(parseNet(readFile(dir + file), file), Contains(file + ": ") && Contains(why));
    }
    struct Accepted {
        std::string file;
        Closure u, v;
        std::size_t uKnots, vKnots;
        bool rational;
    };
    const auto P = Closure::periodic, C = Closure::clamped;
    const std::vector<Accepted> accepted = {
        {"mix_clamped_u_periodic_v_triple_rational.json", C, P, 5, 7, true},
        {"mix_periodic_u_clamped_v_uneven.json", P, C, 7, 5, false},
        {"seam_multiplicity_3.json", P, P, 6, 6, false},
        {"clamped_both_triple_rational.json", C, C, 6, 5, true},
        {"spread_at_bound.json", P, P, 0, 0, true},
        {"weights_all_one.json", C, P, 0, 0, false},  // all 1: the non-rational net
        {"knots_at_bound.json", C, P, 2, 6, false},
        {"closure_only_periodic.json", P, P, 0, 0, false},
    };
    for (const Accepted& a : accepted) {
        INFO(a.file);
        const ControlNet net = parseNet(readFile(dir + a.file), a.file);
        CHECK(net.uDirection().closure == a.u);
        CHECK(net.vDirection().closure == a.v);
        CHECK(net.uDirection().knots.size() == a.uKnots);
        CHECK(net.vDirection().knots.size() == a.vKnots);
        CHECK(net.rational() == a.rational);
    }
}

TEST_CASE("fuzz regressions: render configs are read or refused with a message", "[fuzz]") {
    replayAll("render_config", [](std::string_view text, const std::string& name) { parseRenderConfig(text, name); });
}

TEST_CASE("fuzz regressions: bump PNGs are read or refused with a message", "[fuzz]") {
    replayAll("bump_png", [](std::string_view bytes, const std::string& name) { decodeBumpImage(bytes, name); });
}

// Found by `scripts/fuzz 120` in fuzz_bump_png when PNGs were read with
// stb_image: a PNG whose first IDAT chunk is empty made UBSan report "applying
// zero offset to null pointer" in stbi__parse_png_file. libspng now decodes
// user PNGs; it refuses the file.
TEST_CASE("fuzz regressions: a PNG whose first IDAT chunk is empty is refused naming the file", "[fuzz]") {
    const auto bytes = readFile(std::string(DONUT_FUZZ_REGRESSIONS_DIR) + "/bump_png/empty_first_idat_stb_ubsan.png");
    CHECK_THROWS_WITH(decodeBumpImage(bytes, "empty_idat.png"), Catch::Contains("empty_idat.png: cannot decode the PNG"));
}

// Found by fuzz_net / fuzz_render_config: nlohmann::json throws out_of_range
// (not parse_error) for a number beyond a double, which escaped both parsers.
TEST_CASE("fuzz regressions: a number beyond the range of a double is refused, not thrown through", "[fuzz]") {
    using Catch::Contains;
    std::string points;
    for (int i = 0; i < 16; ++i) points += std::string(i ? "," : "") + (i == 3 ? "[1, 2, 5.5e308]" : "[1, 2, 3]");
    CHECK_THROWS_AS(parseNet("{\"rows\": 4, \"cols\": 4, \"points\": [" + points + "]}", "n.json"), Error);
    CHECK_THROWS_WITH(parseNet("{\"rows\": 4, \"cols\": 4, \"points\": [" + points + "]}", "n.json"),
                      Contains("n.json: number: too large to read"));
    CHECK_THROWS_WITH(parseNet("{\"rows\": 1e400}", "n.json"), Contains("n.json: number: too large to read"));
    CHECK_THROWS_AS(parseRenderConfig("{\"material\": {\"shininess\": -1e400}}", "r.json"), Error);
    CHECK_THROWS_WITH(parseRenderConfig("{\"material\": {\"shininess\": -1e400}}", "r.json"),
                      Contains("r.json: number: too large to read"));
}

extern "C" int fuzzSurfaceInput(const std::uint8_t* data, std::size_t size);

TEST_CASE("fuzz regressions: surface inputs keep fuzz_surface's invariants", "[fuzz]") {
    replayAll("surface", [](std::string_view bytes, const std::string&) {
        fuzzSurfaceInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    });
}

#if DONUT_FUZZ_WITH_EDITOR
extern "C" int fuzzEditorInput(const std::uint8_t* data, std::size_t size);

TEST_CASE("fuzz regressions: editing sequences keep fuzz_editor's invariants", "[fuzz]") {
    replayAll("editor", [](std::string_view bytes, const std::string&) {
        fuzzEditorInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    });
}

TEST_CASE("fuzz regressions: pseudo-random editing sequences with selections, transforms and refinement", "[fuzz]") {
    // Random bytes, a quarter of them 22 or 23: where act() reads one as its
    // command it takes the issue-21 ones (selections, transforms, soft
    // edits, refinement). The invariants abort on failure.
    std::mt19937 random(21);
    for (int run = 0; run < 40; ++run) {
        std::vector<std::uint8_t> bytes(600);
        for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = std::uint8_t(k % 4 == 1 ? 22 + random() % 2 : random());
        fuzzEditorInput(bytes.data(), bytes.size());
    }
}

TEST_CASE("fuzz regressions: pseudo-random editing sequences with weights and knots and New and load on every kind", "[fuzz]") {
    // The first byte picks the starting net by its value mod 8: 4 a preset, 5 a
    // random NURBS net, 6 a net of any kind from bytes. Then a quarter of the
    // bytes are 24 or 25: where act() reads one as its command it takes the
    // issue-36 ones (weights, insert knot, refine all, New, load), each judged
    // as one step. The invariants abort on failure.
    // 12 runs: each costs about 0.3 s under the sanitizers (the occluder
    // and refinement budgets of fuzz_editor.cpp).
    std::mt19937 random(36);
    for (int run = 0; run < 12; ++run) {
        std::vector<std::uint8_t> bytes(600);
        for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = std::uint8_t(k % 4 == 1 ? 24 + random() % 2 : random());
        bytes[0] = std::uint8_t(4 + run % 3);
        fuzzEditorInput(bytes.data(), bytes.size());
    }
}
#endif

#if DONUT_FUZZ_WITH_INPUT
TEST_CASE("fuzz regressions: bindings files are read or refused with a message", "[fuzz]") {
    replayAll("bindings", [](std::string_view text, const std::string& name) {
        input::parseBindings(text, name, editor::editorActions());
    });
}

TEST_CASE("fuzz regressions: replay traces are read or refused with a message", "[fuzz]") {
    replayAll("trace", [](std::string_view text, const std::string& name) { input::TracePlayer::parse(text, name); });
}

// Found by fuzz_trace (and the same in the bindings file): as above.
TEST_CASE("fuzz regressions: a number beyond a double in a trace or bindings file is refused", "[fuzz]") {
    using Catch::Contains;
    const std::string trace = "{\"t\": 0, \"device\": \"keyboard\"}\n{\"t\": 1e340, \"device\": \"keyboard\"}\n";
    CHECK_THROWS_AS(input::TracePlayer::parse(trace, "t.jsonl"), Error);
    CHECK_THROWS_WITH(input::TracePlayer::parse(trace, "t.jsonl"), Contains("t.jsonl:2:") && Contains("too large"));
    const std::string bindings = "{\"version\": 1, \"contexts\": [{\"name\": \"c\", \"priority\": 1e400}]}";
    CHECK_THROWS_AS(input::parseBindings(bindings, "b.json", editor::editorActions()), Error);
    CHECK_THROWS_WITH(input::parseBindings(bindings, "b.json", editor::editorActions()),
                      Contains("b.json") && Contains("too large"));
}
#endif
