// The real GLFW path: the windowed editor under Xvfb, driven with XTEST key
// events by xdotool (tests/editor/xdotool_keys.sh), each as fast as a tool
// or a fast typist sends them (press and release about 12 ms apart). The
// script waits for what the editor logs; this checks what it saved and said.
#include "tests/editor/editor_gl_support.h"

#include "tests/support/scratch_dir.h"

#include "engine/io/image.h"
#include "engine/io/net_file.h"
#include "engine/scene/render_config.h"
#include "engine/surface/control_net.h"

#include "editor/core/editor.h"
#include "editor/core/picking.h"
#include "editor/core/window_layout.h"
#include "render/analysis_legend.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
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

// The session's --frame-stats entries (written when the editor exits).
nlohmann::json framesOf(const Session& s) {
    std::ifstream file(s.dir / "frames.json");
    REQUIRE(file);
    return nlohmann::json::parse(file).at("frames");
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
    const auto frames = framesOf(s);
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
        const glm::vec2 inView = editor::projectToScreen(layout.view().camera(), layout.view().viewport(), layout.net().point(i))->pixel;
        const glm::vec2 ndc(2.0f * inView.x / float(view.width) - 1.0f, 1.0f - 2.0f * inView.y / float(view.height));
        const glm::vec2 p = inView + glm::vec2(float(view.x), float(view.y));  // in the window
        if (inView.x > 20.0f && (p.x < 620.0f || p.y > 260.0f) && p.y < 750.0f && layout.selector().pointUnder(ndc) == i)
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
#ifdef DONUT_X_CAPTURE
namespace {

// A binary PPM (P6, maxval 255) as donut_x_capture writes it, as RGBA.
Image readPpm(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    int width = 0, height = 0, maximum = 0;
    in >> magic >> width >> height >> maximum;
    in.get();  // the one whitespace byte before the pixels
    REQUIRE((magic == "P6" && maximum == 255 && width > 0 && height > 0));
    std::vector<char> rgb(std::size_t(width) * std::size_t(height) * 3);
    REQUIRE(in.read(rgb.data(), std::streamsize(rgb.size())));
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 4, 255)};
    for (std::size_t i = 0; i < std::size_t(width) * std::size_t(height); ++i)
        for (std::size_t c = 0; c < 3; ++c) image.rgba[i * 4 + c] = std::uint8_t(rgb[i * 3 + c]);
    return image;
}

struct BoxDifference {
    int largest = 0;          // of any channel, 0 .. 255
    long pixelsAbove8 = 0;    // pixels with a channel more than 8/255 apart
};

BoxDifference difference(const Image& a, const Image& b, const editor::PixelBox& box) {
    BoxDifference d;
    for (int y = box.y; y < box.y + box.height; ++y)
        for (int x = box.x; x < box.x + box.width; ++x) {
            int most = 0;
            for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
            d.largest = std::max(d.largest, most);
            d.pixelsAbove8 += most > 8 ? 1 : 0;
        }
    return d;
}

}  // namespace

TEST_CASE("xdotool: fast chords whose modifier is let go first fire the chord alone - Ctrl during a held R or S is no chord") {
    const Session s = runScenario("chords");
    INFO("editor log:\n" << s.logText() << "script output: " << (s.dir / "script.txt").string());
    REQUIRE(s.exitCode == 0);
    CHECK(s.count("select all: 16 selected") == 2);
    CHECK(s.count("select none: 0 selected") == 1);
    CHECK(s.count("select more: 16 selected") == 1);
    CHECK(s.count("tessellation level N =") == 0);  // the keypad's + alone raises N
    // Shift+Space toggled nothing (no point under the pointer); Space alone
    // would have picked nothing and emptied the set, which the invert shows.
    CHECK(s.count("select invert: 0 selected") == 1);
    // Ctrl during a held R and a held S: both transforms ran to their end,
    // and neither Ctrl+R (reset) nor Ctrl+S (save) fired.
    CHECK(s.count("rotated 16 points") == 1);
    CHECK(s.count("scaled 16 points") == 1);
    CHECK(s.count("reset to the default donut") == 0);
    CHECK(s.count("saved ") == 1);  // the save at exit (SIGTERM) alone
    // A alone toggles adaptive mode: only the last, plain A did.
    const auto frames = framesOf(s);
    REQUIRE(frames.size() >= 2);
    int switches = 0;
    for (std::size_t i = 1; i < frames.size(); ++i)
        switches += frames[i].value("adaptive", false) != frames[i - 1].value("adaptive", false) ? 1 : 0;
    CHECK_FALSE(frames.front().value("adaptive", false));
    CHECK(frames.back().value("adaptive", false));
    CHECK(switches == 1);
}

TEST_CASE("xdotool: the panel's Save field saves on Enter - a refused path keeps the net and Ctrl+S's last good path") {
    const Session s = runScenario("file");
    INFO("editor log:\n" << s.logText() << "script output: " << (s.dir / "script.txt").string());
    REQUIRE(s.exitCode == 0);
    // Enter in the field is its Save button: the missing folder refused, nothing written.
    const auto missing = s.dir / "missing" / "net.json";
    CHECK(s.count(missing.string()) >= 1);
    CHECK(lastWith(s.log, "the net is still here, unsaved").find(missing.string()) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(s.dir / "missing"));
    // Ctrl+S then saved the nudged net where it was last saved (the --save path), not the refused one.
    REQUIRE(s.count("moved point 0") == 1);
    CHECK(s.count("saved " + (s.dir / "saved.json").string()) >= 1);
    const ControlNet nudged = loadNet((s.dir / "saved.json").string());
    CHECK(nudged.point(0) != ControlNet::defaultDonut().point(0));
    // A good path typed and Enter saves there, and Ctrl+S goes on saving there.
    CHECK(s.count("saved " + (s.dir / "other.json").string()) == 2);
    CHECK(loadNet((s.dir / "other.json").string()).point(0) == nudged.point(0));
}

TEST_CASE("xdotool: frames that present their view alone leave the panel on screen and show the view they drew") {
    const Session s = runScenario("present", DONUT_X_CAPTURE);
    INFO("editor log:\n" << s.logText() << "script output: " << (s.dir / "script.txt").string());
    REQUIRE(s.exitCode == 0);
    // The device tuning asks for it on a software rasteriser; llvmpipe's GLX
    // offers GLX_MESA_copy_sub_buffer, zink's does not (every frame whole):
    // either way the window must show what the frames drew.
    const bool regions = s.count("frames present their view alone while the panel on screen is unchanged") == 1;
    REQUIRE((regions || s.count("this window cannot present a region") == 1));
    const auto frames = framesOf(s);
    const long viewOnly = std::count_if(frames.begin(), frames.end(), [](const auto& f) { return f.value("view_only", false); });
    INFO(viewOnly << " of " << frames.size() << " frames presented their view alone");
    if (regions)
        REQUIRE(viewOnly >= 1);
    else
        REQUIRE(viewOnly == 0);

    // A screenshot is F12's frame: the panel copied into it (it is read from
    // the frame), presented as the orbit's frames are (with regions, its view
    // alone when nothing outside the view changed), and logged after it was
    // presented. The window was read from the X server after that log line,
    // and every frame since (the key's release) presented the same view, at
    // most with new numbers on the HUD. So the screen must show that frame:
    // after the orbit, and after the resize (read after the second F12 there).
    for (const auto& [shotFile, shownFile] : {std::pair{"donut-screenshot-001.png", "window.ppm"},
                                              std::pair{"donut-screenshot-003.png", "resized.ppm"}}) {
        INFO(shotFile << " against " << shownFile);
        const Image shot = readPng((s.dir / shotFile).string());
        const Image shown = readPpm(s.dir / shownFile);
        REQUIRE((shown.width == shot.width && shown.height == shot.height));
        const editor::WindowLayout layout = editor::layoutWindow(shot.width, shot.height, 1.0f, true);
        // The panel: sent to the screen only by frames drawn whole; the same
        // pixels as the screenshot's, exactly. (Right after a resize, a frame
        // drawn at the old size would have shifted it.)
        CHECK(difference(shot, shown, layout.panel).largest == 0);
        // The view: the orbit's last, as F12's frame drew it. Had the frames
        // that present their view alone sent nothing, the window would still
        // show the view before the drag, which moved the donut by about 120 px:
        // tens of thousands of pixels apart. The HUD's numbers (a frame time)
        // change a few thousand at most.
        const BoxDifference view = difference(shot, shown, layout.view);
        INFO("view: largest difference " << view.largest << ", " << view.pixelsAbove8 << " pixels above 8/255");
        CHECK(view.pixelsAbove8 <= long(layout.view.width) * layout.view.height / 100);
    }
    CHECK(readPng((s.dir / "donut-screenshot-003.png").string()).width == 1200);
}

TEST_CASE("xdotool: V steps the shading and the HUD names each mode - Gaussian curvature shows its legend at the view's left") {
    const Session s = runScenario("analysis");
    INFO("editor log:\n" << s.logText() << "script output: " << (s.dir / "script.txt").string());
    REQUIRE(s.exitCode == 0);
    std::vector<std::string> hud;  // the HUD's shading line, as logged once a mode
    for (const std::string& line : s.log)
        if (const auto at = line.find("HUD: "); at != std::string::npos) hud.push_back(line.substr(at + 5));
    REQUIRE(hud.size() == 7);
    CHECK(hud[0] == "shading: Phong");
    CHECK(hud[1] == "shading: normals");
    CHECK(hud[2] == "shading: patch id");
    CHECK(hud[3] == "zebra 16 stripes vertical, width 0.5");
    CHECK(hud[4] == "isophotes 12 bands");
    CHECK(hud[6] == "isophotes 12 bands");  // Shift+V: back one
    // K's automatic range, symmetric about 0: "K  -m .. m 1/L^2 (automatic)".
    double low = 0.0, high = 0.0;
    char units[32] = {};
    REQUIRE(std::sscanf(hud[5].c_str(), "K  %lf .. %lf %31s (automatic)", &low, &high, units) == 3);
    CHECK(std::string(units) == "1/L^2");
    CHECK(high > 0.0);
    CHECK(low == -high);
    CHECK(hud[5].find("(automatic)") != std::string::npos);

    // F12 in the Gaussian view: the legend's bar at the view's left, as legendBox lays it out
    // for the view (render's PNG puts the same box at the right), red at the high end, blue at the low.
    const Image shot = readPng((s.dir / "donut-screenshot-001.png").string());
    const editor::PixelBox view = editor::layoutWindow(shot.width, shot.height, 1.0f, true).view;
    const LegendBox right = legendBox(view.width, view.height);
    const LegendBox box = movedLegendBox(right, view.x + 6 * right.scale - right.x, view.y);
    REQUIRE(box.x >= view.x);
    const auto colourAt = [&](int row) {
        const std::uint8_t* p = shot.pixel(box.barX + box.barWidth / 2, row);
        return glm::vec3(p[0], p[1], p[2]) / 255.0f;
    };
    const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) <= 3.0f / 255.0f; };
    CHECK(near(colourAt(box.barTop), colourMapColour(1.0)));
    CHECK(near(colourAt(box.barTop + box.barHeight / 2), colourMapColour(0.5)));
    CHECK(near(colourAt(box.barTop + box.barHeight - 1), colourMapColour(0.0)));
}
#endif
#endif
