#pragma once
// A fresh directory per test under the build tree, so file tests never touch
// the source tree and leave their output for a person to look at.
#include <filesystem>
#include <string>

namespace donut::test {

inline std::filesystem::path scratchDir(const std::string& name) {
    auto dir = std::filesystem::path(DONUT_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::filesystem::path sourcePath(const std::string& relative) {
    return std::filesystem::path(DONUT_SOURCE_DIR) / relative;
}

}  // namespace donut::test
