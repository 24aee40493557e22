// `donut check --curvature` with the real analysis pass (passes/analysis_pass.h)
// on llvmpipe: its K and H against the independent reference's at every grid
// vertex of the donut, the presets and random nets of several kinds; a
// read-back with one sign flipped fails; and the command as a user runs it.
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "passes/analysis_pass.h"
#include "reference/curvature_checks.h"
#include "reference/nurbs_checks.h"
#include "testing/sample_nets.h"
#include "tests/app/run_donut.h"
#include "tests/gl/gl_fixture.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using namespace donut;

namespace {

std::vector<ControlNet> netsToCheck() {
    std::vector<ControlNet> nets{ControlNet::defaultDonut()};
    for (const char* name : {"torus", "tube", "sheet", "crease"}) nets.push_back(*presetNet(name));
    unsigned seed = 3720;
    for (const NurbsKind kind : allNurbsKinds())
        if (seed++ % 3 == 1) nets.push_back(randomNurbsNet(kind, seed));
    return nets;
}

}  // namespace

TEST_CASE("check --curvature: the analysis pass's K and H agree with the reference on every kind of net",
          "[curvature]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisPass pass(test::shaderDir());
    for (const ControlNet& net : netsToCheck()) {
        const int level = 9;
        INFO(net.rows() << " x " << net.cols() << ", rational " << net.rational());
        pass.evaluate(net, level);
        for (const reference::CheckResult& c : reference::checkCurvaturePointwise(net, level, pass.readBack())) {
            INFO(c.name << ": " << c.summary);
            CHECK(c.passed);
            CHECK(c.figure("max_relative_error") <= reference::curvatureRelativeLimit);
        }
    }
}

TEST_CASE("check --curvature: a read-back with one sign flipped fails", "[curvature]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisPass pass(test::shaderDir());
    for (const ControlNet& net : {ControlNet::defaultDonut(), *presetNet("torus")}) {
        const reference::CurvatureSource flipped = [&pass](const ControlNet& n, int level) {
            pass.evaluate(n, level);
            std::vector<glm::vec4> values = pass.readBack();
            std::size_t at = 0;  // the largest |K|: its sign is far beyond any rounding
            for (std::size_t i = 0; i < values.size(); ++i)
                if (std::abs(values[i].x) > std::abs(values[at].x)) at = i;
            values[at].x = -values[at].x;
            return values;
        };
        std::ostringstream out;
        CHECK(reference::runCurvatureCheck(net, 9, flipped, false, out) == 1);
        CHECK(out.str().find("FAILED: curvature.gaussian\n") != std::string::npos);
    }
}

TEST_CASE("check --curvature: the command passes on the default donut and the torus, and says where", "[curvature]") {
    const test::RunResult donut = test::runDonutStdout("check --curvature --json");
    INFO(donut.output << donut.errors);
    REQUIRE(donut.exitCode == 0);
    const auto doc = nlohmann::json::parse(donut.output);
    CHECK(doc["level"] == 33);
    REQUIRE(doc["checks"].size() == 3);
    for (const auto& check : doc["checks"]) CHECK(check["passed"] == true);
    CHECK(doc["checks"][0]["name"] == "curvature.gaussian");
    CHECK(doc["checks"][0]["figures"]["max_relative_error"].get<double>() <= 1e-4);
    CHECK(doc["checks"][2]["figures"]["error"].get<double>() <= doc["checks"][2]["figures"]["tolerance"].get<double>());

    const test::RunResult torus = test::runDonut("check --curvature --net torus --tess 9");
    INFO(torus.output);
    CHECK(torus.exitCode == 0);
    CHECK_THAT(torus.output, Catch::Contains("2 pi chi = 0 (chi 0)") && Catch::Contains("all checks passed"));
    const test::RunResult sheet = test::runDonut("check --curvature --net sheet --tess 9");
    CHECK(sheet.exitCode == 0);
    CHECK_THAT(sheet.output, Catch::Contains("open surface, not judged"));

    const test::RunResult both = test::runDonut("check --curvature --deflection 0.01");
    CHECK(both.exitCode == 2);
    CHECK_THAT(both.output, Catch::Contains("--deflection excludes --curvature"));
}
