// Soak: the real editor, headless, driven by a long generated trace of random
// keys, mouse moves, buttons and wheel, gamepad connects, disconnects and
// states with extreme values (input/trace.h's format, written here as text,
// so the test depends on the file format only). The run must end cleanly, the
// saved net must be one the net rule accepts, and peak memory must not grow
// with the length of the run. In the ASan build (scripts/test stage 2) any
// memory error ends the run. 20 000 steps by default (about half a minute in
// the Release build); DONUT_SOAK_STEPS=200000 for a long run by hand.
#include "engine/net_file.h"
#include "support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <vector>

using namespace donut;

namespace {

// No key or button that raises N (its frames would get slow) or writes a
// screenshot; everything else, saves included, is fair game.
const std::vector<std::string> keys = {"left", "right", "up", "down", "page_up", "page_down", "tab", "left_shift",
                                       "left_control", "space", "x", "y", "z", "m", "b", "w", "n", "home", "f",
                                       "minus", "equal", "escape", "r", "s", "left_bracket", "kp_subtract", "q"};
const std::vector<std::string> buttons = {"a", "b", "x", "y", "back", "start", "left_bumper", "right_bumper",
                                          "dpad_left", "dpad_right", "dpad_down", "left_thumb"};
const std::vector<std::string> extremes = {"0", "1", "-1", "0.5", "-0.25", "1e30", "-1e30", "1e-30", "7", "-3"};

class TraceWriter {
public:
    explicit TraceWriter(unsigned seed) : rng_(seed) {}

    std::string trace(int steps) {
        std::string out = R"({"t": 0, "device": "mouse", "position": [8, 8], "buttons": [], "window": [16, 16]})" "\n";
        for (int i = 1; i <= steps; ++i) out += line(double(i) / 64.0) + "\n";  // one line per replay step
        return out;
    }

private:
    std::size_t below(std::size_t n) { return std::size_t(rng_() % n); }
    template <class List>
    std::string someOf(const List& list, std::size_t most) {
        std::set<std::string> chosen;
        for (std::size_t k = below(most + 1); k > 0; --k) chosen.insert(list[below(list.size())]);
        std::string out;
        for (const auto& name : chosen) out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", name);
        return out;
    }
    const std::string& extreme() { return extremes[below(extremes.size())]; }
    // A coordinate on the 16 x 16 window, or far off it.
    std::string pixel() { return below(4) == 0 ? extreme() : std::to_string(int(below(40)) - 12); }

    std::string line(double t) {
        const std::size_t kind = below(20);
        if (kind < 6) return fmt::format(R"({{"t": {}, "device": "keyboard", "keys": [{}]}})", t, someOf(keys, 3));
        if (kind < 12)
            return fmt::format(R"({{"t": {}, "device": "mouse", "position": [{}, {}], "buttons": [{}], "scroll": [0, {}], "window": [16, 16]}})",
                               t, pixel(), pixel(), someOf(std::vector<std::string>{"left", "right", "middle"}, 1),
                               below(8) == 0 ? extreme() : "0");
        const int id = int(below(2));
        if (kind < 13 || !connected_.count(id)) {
            const bool connect = !connected_.count(id);
            if (connect) connected_.insert(id);
            else connected_.erase(id);
            return connect ? fmt::format(R"({{"t": {}, "device": "gamepad", "id": {}, "event": "connect", "name": "Soak Pad"}})", t, id)
                           : fmt::format(R"({{"t": {}, "device": "gamepad", "id": {}, "event": "disconnect"}})", t, id);
        }
        return fmt::format(R"({{"t": {}, "device": "gamepad", "id": {}, "buttons": [{}], "left_stick": [{}, {}], "right_stick": [{}, {}], "triggers": [{}, {}]}})",
                           t, id, someOf(buttons, 2), extreme(), extreme(), extreme(), extreme(), extreme(), extreme());
    }

    std::mt19937 rng_;
    std::set<int> connected_;
};

struct SoakRun {
    int exitCode = -1;
    std::string output;
    long peakKiB = 0;  // the largest child so far (getrusage)
};

SoakRun replay(const std::filesystem::path& trace, const std::filesystem::path& net) {
    // A small ASan quarantine, so that freed memory held back for checking
    // does not read as growth (no effect without ASan).
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string command = fmt::format(
        "ASAN_OPTIONS='{}{}quarantine_size_mb=16' exec '{}' --replay '{}' --headless --exit-after-replay "
        "--replay-step 0.015625 --size 16x16 --tess 2 --save '{}' 2>&1",
        asan ? asan : "", asan && *asan ? ":" : "", DONUT_BINARY, trace.string(), net.string());
    SoakRun run;
    FILE* pipe = ::popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::array<char, 4096> buffer{};
    for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) run.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    rusage usage{};
    ::getrusage(RUSAGE_CHILDREN, &usage);
    run.peakKiB = usage.ru_maxrss;
    return run;
}

std::string tail(const std::string& text, std::size_t chars = 3000) {
    return text.size() > chars ? "..." + text.substr(text.size() - chars) : text;
}

}  // namespace

TEST_CASE("soak: a long random replay of keys, mouse and gamepads ends cleanly, saves a valid net, memory flat", "[soak]") {
    const char* env = std::getenv("DONUT_SOAK_STEPS");
    const int steps = env ? std::max(1000, std::atoi(env)) : 20000;
    const auto dir = test::scratchDir("soak");
    // A tenth of the run first: the long one may not need more memory.
    const auto shortTrace = dir / "short.jsonl", longTrace = dir / "long.jsonl";
    std::ofstream(shortTrace) << TraceWriter(2027).trace(steps / 10);
    std::ofstream(longTrace) << TraceWriter(2026).trace(steps);

    const SoakRun first = replay(shortTrace, dir / "short_net.json");
    INFO("short run: " << tail(first.output));
    REQUIRE(first.exitCode == 0);
    const SoakRun run = replay(longTrace, dir / "net.json");
    INFO("long run (" << steps << " steps): " << tail(run.output));
    REQUIRE(run.exitCode == 0);
    CHECK(run.output.find("replay of " + longTrace.string() + " finished") != std::string::npos);
    // The saved net reads back, so the rule accepts it: every coordinate finite, within +-1e18.
    const ControlNet net = loadNet((dir / "net.json").string());
    CHECK(checkNet(net.rows(), net.cols(), net.points()).empty());
    INFO("peak memory: " << first.peakKiB / 1024 << " MiB for " << steps / 10 << " steps, " << run.peakKiB / 1024
                         << " MiB for " << steps);
    CHECK(run.peakKiB <= first.peakKiB + std::max(32L * 1024, first.peakKiB / 8));
}
