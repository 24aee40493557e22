#pragma once
// Runs the real `donut` binary and captures its exit code and output.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace donut::test {

struct RunResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

// `command` is run by the shell as given, with stderr joined to stdout.
inline RunResult runCommand(const std::string& commandLine) {
    RunResult result;
    const std::string command = commandLine + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return result;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

inline RunResult runDonut(const std::string& arguments) { return runCommand(std::string(DONUT_BINARY) + " " + arguments); }

struct FailingRun {
    std::string args;
    std::string message;  // part of the one line the run must print
};

// Every run fails (non-zero exit) with exactly one line containing its message.
inline void checkEachFailsWithOneLine(const std::vector<FailingRun>& runs) {
    for (const auto& c : runs) {
        const auto run = runDonut(c.args);
        INFO(c.args << "\n" << run.output);
        CHECK(run.exitCode != 0);
        CHECK_THAT(run.output, Catch::Contains(c.message));
        CHECK(std::count(run.output.begin(), run.output.end(), '\n') == 1);
    }
}

}  // namespace donut::test
