// The real `donut` binary on replays of the editing actions (issue 21), with
// a bindings file that is not the default one: the saved nets are compared
// with the documented rules worked out here, to 1e-5.
#include "tests/editor/editor_gl_support.h"

#include "tests/support/scratch_dir.h"

#include "engine/io/image.h"
#include "engine/io/net_file.h"
#include "engine/surface/control_net.h"
#include "engine/surface/cpu_evaluator.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <sys/wait.h>

using namespace donut;
using namespace donut::editor::gltest;

namespace {

// A keyboard trace written key by key: taps of 1/16 s, holds as long as asked.
class KeyTrace {
public:
    KeyTrace& tap(const std::string& key) { return hold(key, 0.0625); }
    KeyTrace& hold(const std::string& key, double seconds) {
        line(fmt::format(R"({{"t": {}, "device": "keyboard", "keys": ["{}"]}})", t_, key));
        t_ += seconds;
        line(fmt::format(R"({{"t": {}, "device": "keyboard"}})", t_));
        t_ += 0.0625;
        return *this;
    }
    std::string write(const std::filesystem::path& file) {
        std::ofstream out(file);
        out << R"({"t": 0, "device": "keyboard"})" << '\n' << text_;
        out << fmt::format(R"({{"t": {}, "device": "keyboard"}})", t_ + 0.25) << '\n';
        return file.string();
    }

private:
    void line(const std::string& l) { text_ += l + '\n'; }
    double t_ = 0.125;
    std::string text_;
};

struct Replayed {
    ControlNet net;
    Image screenshot;
};

Replayed replay(const std::string& name, KeyTrace& trace) {
    const auto dir = donut::test::scratchDir("editor_editing_replay_" + name);
    const std::string net = (dir / "net.json").string(), log = (dir / "log.txt").string();
    const std::string png = (dir / "screenshot.png").string();
    const std::string command = "'" DONUT_BINARY "' --headless --size 320x240 --replay '" + trace.write(dir / "trace.jsonl") +
                                "' --replay-step 0.015625 --exit-after-replay --bindings-file '" +
                                donut::test::sourcePath("tests/editor/editing_bindings.json").string() +
                                "' --save '" + net + "' --screenshot '" + png + "' > '" + log + "' 2>&1";
    INFO(command);
    REQUIRE(std::system(command.c_str()) == 0);
    return {loadNet(net), readPng(png)};
}

// Pixels near an overlay colour (OverlayDrawParams: the selection's orange
// 1, 0.6, 0.1; a full soft weight's 1, 0.95, 0.3).
int pixelsNear(const Image& image, int r, int g, int b) {
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            count += std::abs(p[0] - r) <= 12 && std::abs(p[1] - g) <= 12 && std::abs(p[2] - b) <= 12;
        }
    return count;
}

void requireNetWithinExtent(const ControlNet& actual, const ControlNet& expected) {
    REQUIRE(actual.rows() == expected.rows());
    REQUIRE(actual.cols() == expected.cols());
    const double tolerance = 1e-5 * expected.extent();
    for (int i = 0; i < expected.pointCount(); ++i) {
        INFO("point " << i << ": (" << actual.point(i).x << ", " << actual.point(i).y << ", " << actual.point(i).z
                      << ") vs (" << expected.point(i).x << ", " << expected.point(i).y << ", " << expected.point(i).z << ")");
        REQUIRE(glm::length(glm::dvec3(actual.point(i)) - glm::dvec3(expected.point(i))) <= tolerance);
    }
}

glm::dvec3 median(const ControlNet& net, const std::vector<int>& points) {
    glm::dvec3 sum(0.0);
    for (int p : points) sum += glm::dvec3(net.point(p));
    return sum / double(points.size());
}

}  // namespace

TEST_CASE("replay: select a column and scale it 1.5 about the median, then rotate a row 30 degrees about Z") {
    // j j: point 1 alone; k: its column 1, 5, 9, 13; g held 0.5 s: ln(1.5).
    // j: point 2 alone; l: row 0 (0..3); v: lock Z; h held 0.5 s: 30 degrees.
    KeyTrace trace;
    trace.tap("j").tap("j").tap("k").hold("g", 0.5).tap("j").tap("l").tap("v").hold("h", 0.5);
    const auto [net, picture] = replay("scale_rotate", trace);
    CHECK(pixelsNear(picture, 255, 153, 26) > 10);  // row 0 stays selected, drawn orange

    ControlNet expected = ControlNet::defaultDonut();
    const std::vector<int> column{1, 5, 9, 13}, row{0, 1, 2, 3};
    const glm::dvec3 m = median(expected, column);
    for (int p : column) expected.setPoint(p, glm::vec3(m + 1.5 * (glm::dvec3(expected.point(p)) - m)));
    const glm::dvec3 c = median(expected, row);
    const double a = 30.0 * 3.14159265358979323846 / 180.0;
    const ControlNet scaled = expected;
    for (int p : row) {
        const glm::dvec3 o = glm::dvec3(scaled.point(p)) - c;
        expected.setPoint(p, glm::vec3(c + glm::dvec3(o.x * std::cos(a) - o.y * std::sin(a), o.x * std::sin(a) + o.y * std::cos(a), o.z)));
    }
    requireNetWithinExtent(net, expected);
}

TEST_CASE("replay: a soft move with each falloff moves the neighbours by the documented weights") {
    // x = 1 - d / r, then smooth 3x^2 - 2x^3, sphere sqrt(2x - x^2), root
    // sqrt(x), sharp x^2, linear x, constant 1 (docs/editor.md).
    const auto curve = [](int falloff, double x) {
        switch (falloff) {
            case 0: return 3 * x * x - 2 * x * x * x;
            case 1: return std::sqrt(2 * x - x * x);
            case 2: return std::sqrt(x);
            case 3: return x * x;
            case 4: return x;
            default: return 1.0;
        }
    };
    for (int falloff = 0; falloff < 6; ++falloff) {
        INFO("falloff " << falloff);
        // j j j: point 2 = (6, 6, 2); 9: proportional on; u held 1 s: the
        // radius 2 -> 2 * 1.1^(ln 3 / ln 1.1) = 6; 0 pressed `falloff` times;
        // 6 held 0.5 s: one unit along the camera's right.
        KeyTrace trace;
        trace.tap("j").tap("j").tap("j").tap("9").hold("u", 1.0);
        for (int k = 0; k < falloff; ++k) trace.tap("0");
        trace.hold("6", 0.5);
        const auto [net, picture] = replay(fmt::format("soft_{}", falloff), trace);
        if (falloff == 5) CHECK(pixelsNear(picture, 255, 242, 77) > 10);  // constant: the soft points at full weight
        const ControlNet start = ControlNet::defaultDonut();
        ControlNet expected = start;
        const double radius = 6.0;
        int moved = 0;
        for (int i = 0; i < start.pointCount(); ++i) {
            const double d = glm::length(glm::dvec3(start.point(i)) - glm::dvec3(start.point(2)));
            const double w = d < radius ? curve(falloff, 1.0 - d / radius) : 0.0;
            moved += w > 0.0;
            expected.setPoint(i, glm::vec3(glm::dvec3(start.point(i)) + w * glm::dvec3(cameraRight)));
        }
        REQUIRE(moved == 3);  // point 2 and its tube neighbours 1 (4 away) and 3 (5.66)
        requireNetWithinExtent(net, expected);
    }
}

TEST_CASE("replay: refine rows then columns: 8 x 8 points, the same surface to 1e-5 of the extent") {
    KeyTrace trace;
    trace.tap("f7").tap("f8");
    const auto [net, picture] = replay("refine", trace);
    // Nothing selected, no soft edit: neither colour anywhere (the gold never takes them).
    CHECK(pixelsNear(picture, 255, 153, 26) == 0);
    CHECK(pixelsNear(picture, 255, 242, 77) == 0);
    REQUIRE(net.rows() == 8);
    REQUIRE(net.cols() == 8);
    // Donut-wide parameters (s, t) of the coarse net are (2s, 2t) of the fine one.
    const ControlNet coarse = ControlNet::defaultDonut();
    const auto at = [](const ControlNet& n, double s, double t) {
        const int r = std::min(int(s), n.rows() - 1), c = std::min(int(t), n.cols() - 1);
        return evaluateSurface(n, {r, c}, s - r, t - c).position;
    };
    std::mt19937 random(5);
    std::uniform_real_distribution<double> param(0.0, 4.0);
    for (int k = 0; k < 500; ++k) {
        const double s = param(random), t = param(random);
        REQUIRE(glm::length(at(coarse, s, t) - at(net, 2 * s, 2 * t)) < 1e-5 * coarse.extent());
    }
}
