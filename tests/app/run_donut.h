#pragma once
// Runs the real `donut` binary and captures its exit code and output.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace donut::test {

struct RunResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

inline RunResult runDonut(const std::string& arguments) {
    RunResult result;
    const std::string command = std::string(DONUT_BINARY) + " " + arguments + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return result;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

}  // namespace donut::test
