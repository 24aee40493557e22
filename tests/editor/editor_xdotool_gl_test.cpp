// The real GLFW path: the windowed editor under Xvfb, driven with XTEST key
// events by xdotool (tests/editor/xdotool_keys.sh), each as fast as a tool
// or a fast typist sends them (press and release about 12 ms apart). The
// script waits for what the editor logs; this checks what it saved and said.
#include "editor_gl_support.h"

#include "support/scratch_dir.h"

#include "engine/control_net.h"
#include "engine/net_file.h"
#include "engine/render_config.h"

#include "editor/core/editor.h"
#include "editor/core/window_layout.h"
#include "editor/core/picking.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <sys/wait.h>

using namespace donut;
using namespace donut::editor::gltest;

#if defined(DONUT_XVFB_RUN) && defined(DONUT_XDOTOOL)
namespace {

struct Session {
    int exitCode = -1;
    std::filesystem::path dir;
    std::vector<std::string> log;

    long count(const std::string& text) const {
        return std::count_if(log.begin(), log.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
    }
    std::string logText() const {
        std::string all;
        for (const auto& l : log) all += l + "\n";
        return all;
    }
};

std::string lastWith(const std::vector<std::string>& log, const std::string& text) {
    for (auto it = log.rbegin(); it != log.rend(); ++it)
        if (it->find(text) != std::string::npos) return *it;
    return "";
}

Session runScenario(const std::string& scenario, const std::string& arguments = "") {
    Session s;
    s.dir = donut::test::scratchDir("editor_xdotool_" + scenario);
    saveNet((s.dir / "start.json").string(), ControlNet::defaultDonut());
    const std::string command = "'" DONUT_XVFB_RUN "' -a -s '-screen 0 1280x1024x24' bash '" +
                                donut::test::sourcePath("tests/editor/xdotool_keys.sh").string() + "' '" DONUT_BINARY
                                "' '" + s.dir.string() + "' " + scenario + " " + arguments + " > '" + (s.dir / "script.txt").string() +
                                "' 2>&1";
    INFO(command);
    const int status = std::system(command.c_str());
    s.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(s.dir / "log.txt");
    for (std::string line; std::getline(in, line);) s.log.push_back(line);
    return s;
}

}  // namespace

TEST_CASE("xdotool: a fast Tab selects - a held Up nudges - fast ctrl+s ctrl+z ctrl+s save the edit then the original") {
    const Session s = runScenario("edit");
    INFO("editor log:\n" << s.logText() << "script output: " << (s.dir / "script.txt").string());
    REQUIRE(s.exitCode == 0);

    // Tab selected point 0 and Up moved it along the camera's up. How far
    // depends on the frames the hold spanned (a loaded machine may draw one
    // frame in it), so only the direction is exact.
    const ControlNet original = ControlNet::defaultDonut();
    const ControlNet first = loadNet((s.dir / "first.json").string());
    const glm::vec3 moved = first.point(0) - original.point(0);
    REQUIRE(glm::length(moved) > 0.0f);
    CHECK(glm::dot(glm::normalize(moved), cameraUp) > 0.999f);
    for (int i = 1; i < original.pointCount(); ++i) {
        INFO("point " << i);
        REQUIRE(first.point(i) == original.point(i));
    }
    // ctrl+z undid the nudge (Ctrl seen at Z's moment: no axis lock), so
    // the second save is the original net, exactly.
    CHECK(s.count("undid nudge point 0") == 1);
    CHECK(s.count("axis lock") == 0);
    REQUIRE(loadNet((s.dir / "second.json").string()) == original);
    CHECK(s.count("keyboard: panel") == 0);
}

TEST_CASE("xdotool: three fast right-bracket taps raise N by three - Tabs never give the panel the keyboard") {
    const Session s = runScenario("keys");
    INFO("editor log:\n" << s.logText() << "script output: " << (s.dir / "script.txt").string());
    REQUIRE(s.exitCode == 0);
    CHECK(s.count("tessellation level N = 34") == 1);
    CHECK(s.count("tessellation level N = 35") == 1);
    CHECK(s.count("tessellation level N = 36") == 1);
    CHECK(s.count("tessellation level N =") == 3);
    // Five Tabs from no selection select point 4, and the Up after them still
    // reaches the editor: the panel never took the keyboard.
    CHECK(s.count("moving point 4") == 1);
    CHECK(s.count("moved point 4") == 1);
    CHECK(s.count("keyboard: panel") == 0);
    // The held Up sends one key event; the window must still draw while it
    // moves the point (it once drew only the 3 frames that follow an event,
    // then slept until the release: the moving point was on screen for about
    // 50 ms of the 1 s hold). What was shown, however slow the frames: the
    // frames showing the point on its way (neither the first net nor the
    // last) were on screen for most of the hold.
    std::ifstream framesFile(s.dir / "frames.json");
    REQUIRE(framesFile);
    const auto frames = nlohmann::json::parse(framesFile).at("frames");
    REQUIRE(frames.size() >= 2);
    const auto first = frames.front().at("net_revision").get<std::uint64_t>();
    const auto last = frames.back().at("net_revision").get<std::uint64_t>();
    double movingOnScreenMs = 0.0;
    for (const auto& frame : frames) {
        const auto revision = frame.at("net_revision").get<std::uint64_t>();
        if (revision != first && revision != last && !frame.value("after_idle", false))
            movingOnScreenMs += frame.at("ms").get<double>();
    }
    CHECK(movingOnScreenMs >= 500.0);
}
TEST_CASE("xdotool: a ctrl+click on the N slider gives the panel the keyboard until Enter gives it back") {
    const Session s = runScenario("panel");
    INFO("editor log:\n" << s.logText() << "script output: " << (s.dir / "script.txt").string());
    REQUIRE(s.exitCode == 0);
    // Typed into the field: 40 (the field applies 4 on the way). The ] typed
    // there never reached the editor: no 34.
    REQUIRE(s.count("tessellation level N =") >= 1);
    CHECK(lastWith(s.log, "tessellation level N =") == "tessellation level N = 40");
    CHECK(s.count("tessellation level N = 34") == 0);
    CHECK(s.count("keyboard: panel") == 1);
    CHECK(s.count("keyboard: editor") == 1);
    // Back with the editor: Tab selects, Up moves.
    CHECK(s.count("moving point 0") == 1);
}

TEST_CASE("xdotool: shift-click three points, box-select one more, rotate them held, proportional radius on the wheel, undo") {
    // Where the points are in the 1024 x 768 window at the start (the
    // editor's own layout, framing and picking, as test set-up): visible ones
    // in the view beside the docked panel, clear of the HUD (top right).
    Logger quiet([](LogLevel, std::string_view) {}, LogLevel::error);
    const editor::PixelBox view = editor::layoutWindow(1024, 768, 1.0f, true).view;
    editor::EditorSettings settings;
    settings.viewport = {view.width, view.height};
    settings.config = loadRenderConfig(donut::test::sourcePath("config/render.json").string(), quiet);
    const editor::Editor layout(ControlNet::defaultDonut(), settings, quiet);
    std::vector<glm::vec2> clear;
    for (int i = 0; i < 16; ++i) {
        const glm::vec2 inView = editor::projectToScreen(layout.camera(), layout.viewport(), layout.net().point(i))->pixel;
        const glm::vec2 ndc(2.0f * inView.x / float(view.width) - 1.0f, 1.0f - 2.0f * inView.y / float(view.height));
        const glm::vec2 p = inView + glm::vec2(float(view.x), float(view.y));  // in the window
        if (inView.x > 20.0f && (p.x < 620.0f || p.y > 260.0f) && p.y < 750.0f && layout.pointUnder(ndc) == i)
            clear.push_back(p);
    }
    REQUIRE(clear.size() >= 4);
    std::string arguments;
    for (int k = 0; k < 3; ++k) arguments += fmt::format("{} {} ", int(clear[k].x), int(clear[k].y));
    arguments += fmt::format("{} {} {} {}", int(clear[3].x) - 8, int(clear[3].y) - 8, int(clear[3].x) + 8, int(clear[3].y) + 8);

    const Session s = runScenario("select", arguments);
    INFO("editor log:\n" << s.logText() << "script output: " << (s.dir / "script.txt").string());
    REQUIRE(s.exitCode == 0);
    CHECK(s.count("3 selected") == 1);
    CHECK(s.count("box select: 4 selected") == 1);
    CHECK(s.count("rotated 4 points") == 1);
    CHECK(s.count("radius 2.66") == 1);
    CHECK(s.count("undid rotate 4 points") == 1);
    // Undone: the net saved is the one it opened.
    CHECK(loadNet((s.dir / "saved.json").string()) == ControlNet::defaultDonut());
}
#endif
