#include "app/progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <unistd.h>

namespace donut {

bool Progress::isTerminal(std::FILE* stream) { return stream != nullptr && ::isatty(::fileno(stream)) == 1; }

Progress::Progress(std::string what, bool enabled, std::FILE* terminal)
    : what_(std::move(what)), out_(enabled && isTerminal(terminal) ? terminal : nullptr),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
    if (out_ == nullptr || drawnWidth_ == 0) return;
    fmt::print(out_, "\r{}\r", std::string(drawnWidth_, ' '));
    std::fflush(out_);
}

void Progress::update(double fraction, std::string_view stage) {
    if (out_ == nullptr) return;
    const auto now = std::chrono::steady_clock::now();
    if (drawnWidth_ > 0 && stage == stage_ && now - lastDrawn_ < std::chrono::milliseconds(100)) return;
    lastDrawn_ = now;
    stage_ = stage;
    fraction = std::clamp(fraction, 0.0, 1.0);
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::string left =
        fraction > 0.02 ? fmt::format(" ({:.1f} s left)", elapsed * (1.0 - fraction) / fraction) : std::string();
    const std::string line = fmt::format("{}: {} {:.0f}%{}", what_, stage, fraction * 100.0, left);
    // Pad over a longer previous line.
    fmt::print(out_, "\r{:<{}}", line, drawnWidth_);
    drawnWidth_ = std::max(drawnWidth_, line.size());
    std::fflush(out_);
}

}  // namespace donut
