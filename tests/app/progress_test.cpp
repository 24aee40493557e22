#include "app/progress.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <string>
#include <unistd.h>

using namespace donut;

namespace {

// A pseudo-terminal: what the program writes to `terminal` is read from the master side.
struct PseudoTerminal {
    PseudoTerminal() {
        master = ::posix_openpt(O_RDWR | O_NOCTTY);
        REQUIRE(master >= 0);
        REQUIRE(::grantpt(master) == 0);
        REQUIRE(::unlockpt(master) == 0);
        terminal = std::fopen(::ptsname(master), "w");
        REQUIRE(terminal != nullptr);
        ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    }
    ~PseudoTerminal() {
        std::fclose(terminal);
        ::close(master);
    }
    std::string written() const {
        std::string text;
        char buffer[4096];
        for (ssize_t n = 0; (n = ::read(master, buffer, sizeof buffer)) > 0;) text.append(buffer, std::size_t(n));
        return text;
    }
    int master = -1;
    std::FILE* terminal = nullptr;
};

}  // namespace

TEST_CASE("progress: on a terminal one line is drawn and cleared at the end", "[progress]") {
    PseudoTerminal pty;
    {
        Progress progress("export", true, pty.terminal);
        CHECK(progress.shown());
        progress.update(0.5, "writing");
        progress.update(0.7, "done soon");  // another stage: drawn at once, however soon
    }
    const std::string text = pty.written();
    CHECK_THAT(text, Catch::StartsWith("\rexport: writing 50%"));
    CHECK_THAT(text, Catch::Contains("\rexport: done soon 70%"));
    CHECK(text.find('\n') == std::string::npos);
    // Cleared: the last thing written is blanks over the line and a return.
    CHECK_THAT(text, Catch::EndsWith("   \r"));
}

TEST_CASE("progress: nothing is written when quiet or when the stream is not a terminal", "[progress]") {
    PseudoTerminal pty;
    {
        Progress quiet("check", false, pty.terminal);
        quiet.update(0.5, "convergence");
        CHECK_FALSE(quiet.shown());
    }
    CHECK(pty.written().empty());

    std::FILE* file = std::tmpfile();
    REQUIRE(file != nullptr);
    {
        Progress toFile("check", true, file);
        toFile.update(0.5, "convergence");
        CHECK_FALSE(toFile.shown());
    }
    CHECK(std::ftell(file) == 0);
    std::fclose(file);
}
