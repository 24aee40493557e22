#pragma once
// Runs the real `donut` binary and captures its exit code and output.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace donut::test {

struct RunResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together (stdout alone from runDonutStdout)
    std::string errors;  // stderr, from runDonutStdout
};

// `command` is run by the shell as given, with stderr joined to stdout (or
// sent where `stderrTo` names).
inline RunResult runCommand(const std::string& commandLine, const std::string& stderrTo = "&1") {
    RunResult result;
    const std::string command = commandLine + " 2>" + stderrTo;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return result;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

// Every test runs donut as with --gl-debug (DONUT_GL_DEBUG=1, tests/CMakeLists.txt):
// a run that opened a context fails on any GL error or KHR_debug warning,
// and says so. A run expected to fail for a reason of its own must not have
// said it either, so no GL problem hides behind an expected exit status.
inline void checkNoGlProblems(const RunResult& run) {
    INFO(run.output << run.errors);
    CHECK_THAT(run.output + run.errors, !Catch::Contains("--gl-debug: the driver reported"));
}

inline RunResult runDonut(const std::string& arguments) {
    RunResult result = runCommand(std::string(DONUT_BINARY) + " " + arguments);
    checkNoGlProblems(result);
    return result;
}

// stdout alone in `output`, stderr in `errors`: for --json, whose stdout is the document (the log,
// --gl-debug's messages too, goes to stderr).
inline RunResult runDonutStdout(const std::string& arguments) {
    char path[] = "/tmp/donut-stderr-XXXXXX";
    const int fd = ::mkstemp(path);
    REQUIRE(fd >= 0);
    ::close(fd);
    RunResult result = runCommand(std::string(DONUT_BINARY) + " " + arguments, path);
    std::ifstream in(path);
    result.errors.assign(std::istreambuf_iterator<char>(in), {});
    std::remove(path);
    checkNoGlProblems(result);
    return result;
}

// `output` less the one line --gl-debug adds to every run that opens a context
// (DONUT_GL_DEBUG=1 is set for every test): its marker that the route to the
// log works. Any other GL message stays, and so fails a one-line check.
inline std::string withoutGlDebugMarker(const std::string& output) {
    std::string kept;
    std::size_t start = 0;
    while (start < output.size()) {
        std::size_t end = output.find('\n', start);
        end = end == std::string::npos ? output.size() : end + 1;
        const std::string line = output.substr(start, end - start);
        if (line.rfind("GL marker (application, id 1): KHR_debug messages are logged", 0) != 0) kept += line;
        start = end;
    }
    return kept;
}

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
        const std::string shown = withoutGlDebugMarker(run.output);
        CHECK(std::count(shown.begin(), shown.end(), '\n') == 1);
    }
}

}  // namespace donut::test
