#pragma once
// The names of the screenshots F12 takes when no --screenshot path was
// given: donut-screenshot-001.png, -002, ... in the order they are taken,
// in the working directory (three digits at least; the 1000th is -1000).
#include <fmt/format.h>

#include <string>

namespace donut::editor {

class ScreenshotNamer {
public:
    std::string next() { return fmt::format("donut-screenshot-{:03d}.png", ++count_); }

private:
    int count_ = 0;
};

}  // namespace donut::editor
