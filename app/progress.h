#pragma once
// Progress of a long command, on stderr, only when stderr is a terminal: one
// line rewritten in place ("export: writing 41% (3.1 s left)") at most ten
// times a second or when the stage changes, and cleared when the work ends, so that logs, pipes and
// tests see nothing extra.
#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace donut {

class Progress {
public:
    // Shown only when `enabled` (typically !quiet) and stderr is a terminal.
    Progress(std::string what, bool enabled, std::FILE* terminal = stderr);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // `fraction` of the whole work (0 .. 1) is done, now in `stage`; the time
    // left is estimated from the time so far.
    void update(double fraction, std::string_view stage);
    bool shown() const { return out_ != nullptr; }

    static bool isTerminal(std::FILE* stream);

private:
    std::string what_, stage_;
    std::FILE* out_;
    std::chrono::steady_clock::time_point start_, lastDrawn_{};
    std::size_t drawnWidth_ = 0;
};

}  // namespace donut
