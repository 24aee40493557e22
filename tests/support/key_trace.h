#pragma once
// Keyboard-only input traces (input/trace.h format) written as data: one
// line per (time, keys held).
#include <fmt/format.h>

#include <string>
#include <vector>

namespace donut::test {

// A struct (not a pair), so operator+ below is found for vectors of them.
struct KeyLine {
    double time = 0.0;
    std::vector<std::string> keys;
};

inline std::string keyTrace(const std::vector<KeyLine>& lines) {
    std::string text;
    for (const auto& [time, keys] : lines) {
        std::string names;
        for (const auto& k : keys) names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", k);
        text += fmt::format("{{\"t\": {}, \"device\": \"keyboard\", \"keys\": [{}]}}\n", time, names);
    }
    return text;
}

// A chord as xdotool types it (`xdotool key ctrl+z`): modifier down, key
// down, key up, modifier up, each 12 ms after the last, from `at`.
inline std::vector<KeyLine> xdotoolChord(double at, const std::string& modifier, const std::string& key) {
    return {{at, {modifier}}, {at + 0.012, {modifier, key}}, {at + 0.024, {modifier}}, {at + 0.036, {}}};
}

// A 12 ms tap of `key` at `at`, then nothing held.
inline std::vector<KeyLine> tap(double at, const std::string& key) { return {{at, {key}}, {at + 0.012, {}}}; }

inline std::vector<KeyLine> operator+(std::vector<KeyLine> a, const std::vector<KeyLine>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

}  // namespace donut::test
