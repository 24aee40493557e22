// `donut check --curvature` with the real analysis pass (passes/analysis_pass.h)
// on llvmpipe: its K and H against the independent reference's at every grid
// vertex of the donut, the presets and random nets of several kinds; a
// read-back with one sign flipped fails; the command as a user runs it; and
// K and H in the .ply and .vtp exports, judged by the analytic torus and the
// reference.
#include "engine/base/worst_error.h"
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

namespace {

// The vertex records of a binary PLY after its header, as floats, and the header's vertex properties.
struct PlyVertices {
    std::vector<std::string> properties;
    std::vector<float> values;  // properties.size() per vertex
    std::size_t count = 0;
};
PlyVertices readPlyVertices(const std::string& bytes) {
    PlyVertices ply;
    const std::size_t end = bytes.find("end_header\n");
    REQUIRE(end != std::string::npos);
    std::istringstream header(bytes.substr(0, end));
    for (std::string line; std::getline(header, line);) {
        if (line.rfind("element vertex ", 0) == 0) ply.count = std::stoul(line.substr(15));
        if (line.rfind("property float ", 0) == 0) ply.properties.push_back(line.substr(15));
    }
    ply.values.resize(ply.count * ply.properties.size());
    std::memcpy(ply.values.data(), bytes.data() + end + 11, ply.values.size() * sizeof(float));
    return ply;
}

std::string readAll(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("export: .ply carries K and H per vertex, the exact torus's analytic ones, uniform and adaptive",
          "[curvature]") {
    const auto dir = test::scratchDir("curvature_export_ply");
    const double R = 4.0, r = 2.0;  // the torus preset
    for (const char* mesh : {"--tess 9", "--deflection 0.05"}) {
        INFO(mesh);
        const std::string path = (dir / "t.ply").string();
        const test::RunResult run = test::runDonut(fmt::format("export --quiet --net torus {} --out {}", mesh, path));
        REQUIRE(run.exitCode == 0);
        const PlyVertices ply = readPlyVertices(readAll(path));
        const std::vector<std::string> expected = {"x",   "y",   "z",   "nx",  "ny",  "nz",  "tux", "tuy",
                                                   "tuz", "tvx", "tvy", "tvz", "gaussian_curvature", "mean_curvature"};
        REQUIRE(ply.properties == expected);
        REQUIRE(ply.count > 500);
        double worstK = 0.0, worstH = 0.0;
        for (std::size_t i = 0; i < ply.count; ++i) {
            const float* p = &ply.values[i * expected.size()];
            const double rho = std::hypot(double(p[0]), double(p[1])), cosV = (rho - R) / r;
            // Both principal curvatures negative on the outside about the outward normal (curvature.h).
            const double k = cosV / (r * rho), h = -(R + 2.0 * r * cosV) / (2.0 * r * rho);
            worstK = worseError(worstK, std::abs(p[12] - k) * r * (R + r));
            worstH = worseError(worstH, std::abs(p[13] - h) * r);
        }
        CHECK(worstK <= 1e-5);
        CHECK(worstH <= 1e-5);
    }
}

TEST_CASE("export: .vtp carries K and H as point data, the reference's at every vertex", "[curvature]") {
    const auto dir = test::scratchDir("curvature_export_vtp");
    const ControlNet net = ControlNet::defaultDonut();
    const int level = 9;
    const test::RunResult run = test::runDonut(fmt::format("export --quiet --tess {} --out {}", level, (dir / "d.vtp").string()));
    REQUIRE(run.exitCode == 0);
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName((dir / "d.vtp").string().c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    vtkDataArray* k = poly->GetPointData()->GetArray("gaussian_curvature");
    vtkDataArray* h = poly->GetPointData()->GetArray("mean_curvature");
    REQUIRE(k != nullptr);
    REQUIRE(h != nullptr);
    // The seed's mesh has one vertex per grid vertex, in grid order (surface_grid.h).
    const SurfaceGrid g = netGrid(net, level);
    REQUIRE(poly->GetNumberOfPoints() == vtkIdType(g.vertexCount()));
    const reference::NurbsNet ref = reference::toNurbsNet(net);
    double largestK = 0.0, largestH = 0.0, worstK = 0.0, worstH = 0.0;
    for (int a = 0; a < g.ringCount(); ++a)
        for (int b = 0; b < g.tubeCount(); ++b) {
            const int i = int(g.globalIndex(a, b));
            // The uniform donut's spans are its patches; the point's (u, v) is the grid line's.
            const reference::ReferenceCurvature c = reference::referenceCurvature(
                reference::evaluateNurbs(ref, double(a) / g.span(), double(b) / g.span()));
            largestK = worseError(largestK, std::abs(c.gaussian));
            largestH = worseError(largestH, std::abs(c.mean));
            worstK = worseError(worstK, std::abs(k->GetTuple1(i) - c.gaussian));
            worstH = worseError(worstH, std::abs(h->GetTuple1(i) - c.mean));  // t_u x t_v is outward on the donut
        }
    CHECK(worstK <= 1e-6 * largestK);
    CHECK(worstH <= 1e-6 * largestH);
}
