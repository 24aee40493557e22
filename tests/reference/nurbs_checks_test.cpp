// `donut check`'s report for nets of every kind (reference/nurbs_checks.h),
// on the CPU exact path's samples (the layout the GPU pass writes), and each
// check broken on purpose to show that it can fail.
#include "engine/mesh/net_mesh.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "reference/check_report.h"
#include "reference/nurbs_checks.h"
#include "reference/poly_data.h"
#include "testing/sample_nets.h"
#include "tests/reference/nurbs_test_support.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>

using namespace donut;
using namespace donut::reference;

namespace {

const CheckResult& named(const Report& report, const std::string& name) {
    for (const auto& c : report.checks)
        if (c.name == name) return c;
    FAIL("no check " << name);
    return report.checks.front();
}

std::vector<std::string> names(const Report& report) {
    std::vector<std::string> out;
    for (const auto& c : report.checks) out.push_back(c.name);
    return out;
}

}  // namespace

TEST_CASE("nurbs checks: every preset's report passes, with the checks its kind has", "[checks][nurbs]") {
    for (const char* name : {"torus", "tube", "sheet", "crease"}) {
        const ControlNet net = *presetNet(name);
        const Report report = buildReport(net, 5, test::exactGridSource);
        INFO(name << "\n" << formatTable(report));
        CHECK(report.passed());
        const std::vector<std::string> expected =
            std::string(name) == "torus"
                ? std::vector<std::string>{"pointwise.position", "pointwise.tangent", "pointwise.normal", "mesh.closed",
                                           "mesh.orientation", "mesh.normals", "mesh.hausdorff", "torus.distance", "convergence"}
                : std::vector<std::string>{"pointwise.position", "pointwise.tangent", "pointwise.normal",
                                           "mesh.boundary", "mesh.orientation", "mesh.normals", "mesh.hausdorff",
                                           "convergence"};
        CHECK(names(report) == expected);
        if (std::string(name) != "torus") {
            // Loops counted from the directions: a tube 2, a sheet (and the creased sheet) 1.
            CHECK(named(report, "mesh.boundary").figure("boundary_loops") == (std::string(name) == "tube" ? 2 : 1));
        }
        CHECK(nlohmann::json::parse(formatJson(report))["passed"] == true);
    }
}

TEST_CASE("nurbs checks: random nets of every kind pass", "[checks][nurbs]") {
    unsigned seed = 4200;
    for (const NurbsKind& kind : allNurbsKinds()) {
        const ControlNet net = randomNurbsNet(kind, seed++);
        if (net.uniformPeriodic()) continue;  // the seed's report, checked elsewhere
        const Report report = buildReport(net, 5, test::exactGridSource);
        INFO(fmt::format("seed {}\n{}", seed - 1, formatTable(report)));
        // Random nets may touch themselves or fold (the seed's report has the
        // same caveat); their pointwise figures and topology counts still hold.
        for (const char* check : {"pointwise.position", "pointwise.tangent", "pointwise.normal"})
            CHECK(named(report, check).passed);
        if (closedSurface(net)) CHECK(named(report, "mesh.closed").figure("boundary_edges") == 0);
        else CHECK(named(report, "mesh.boundary").figure("boundary_loops") == expectedBoundaryLoops(net));
    }
}

TEST_CASE("nurbs checks: a vertex off the surface fails pointwise.position, a torus vertex off the torus fails torus.distance",
          "[checks][nurbs][broken]") {
    const ControlNet torus = *presetNet("torus");
    const SampleSource moved = [](const ControlNet& net, int level) {
        SurfaceSamples s = evaluateNetGrid(net, level);
        // Along the normal by 3e-5: 1.7e-6 of the extent 17.4.
        const glm::vec3 n = glm::normalize(glm::cross(glm::vec3(s.tangentsU[7]), glm::vec3(s.tangentsV[7])));
        s.positions[7] += glm::vec4(3e-5f * n, 0.0f);
        return s;
    };
    const Report report = buildReport(torus, 5, moved);
    CHECK_FALSE(named(report, "torus.distance").passed);
    CHECK(named(report, "pointwise.position").passed);  // 1.7e-6 is within the pointwise bound 1e-5
    const SampleSource far = [](const ControlNet& net, int level) {
        SurfaceSamples s = evaluateNetGrid(net, level);
        s.positions[3].z += 0.1f;
        return s;
    };
    const Report sheet = buildReport(*presetNet("sheet"), 5, far);
    CHECK_FALSE(named(sheet, "pointwise.position").passed);
    CHECK_FALSE(named(sheet, "mesh.hausdorff").passed);
}

TEST_CASE("nurbs checks: a turned tangent fails pointwise.tangent and pointwise.normal", "[checks][nurbs][broken]") {
    const SampleSource turned = [](const ControlNet& net, int level) {
        SurfaceSamples s = evaluateNetGrid(net, level);
        // Out of the tangent plane, by 3 degrees (adding t_v would leave t_u x t_v's direction as it was).
        const glm::vec3 tu(s.tangentsU[11]), n = glm::normalize(glm::cross(tu, glm::vec3(s.tangentsV[11])));
        s.tangentsU[11] += glm::vec4(0.05f * glm::length(tu) * n, 0.0f);
        return s;
    };
    const Report report = buildReport(*presetNet("tube"), 5, turned);
    CHECK_FALSE(named(report, "pointwise.tangent").passed);
    CHECK_FALSE(named(report, "pointwise.normal").passed);
}

TEST_CASE("nurbs checks: a missing face fails mesh.boundary, a flipped one mesh.orientation", "[checks][nurbs][broken]") {
    const ControlNet sheet = *presetNet("sheet");
    const SurfaceMesh mesh = buildNetMesh(sheet, evaluateNetGrid(sheet, 5));
    CHECK(checkBoundaryLoops(mergedPoints(toPolyData(mesh)), 1, 1).passed);
    SurfaceMesh holed = mesh;
    const int side = 3 * 4;  // 3 x 3 patches of 4 x 4 cells
    holed.quads.erase(holed.quads.begin() + std::ptrdiff_t(side * side / 2 + side / 2));  // an interior face
    const CheckResult loops = checkBoundaryLoops(mergedPoints(toPolyData(holed)), 1, 1);
    CHECK_FALSE(loops.passed);
    CHECK(loops.figure("boundary_loops") == 2);
    SurfaceMesh flipped = mesh;
    std::swap(flipped.quads[5][1], flipped.quads[5][3]);
    CHECK(checkOrientation(mergedPoints(toPolyData(mesh)), false).passed);
    CHECK_FALSE(checkOrientation(mergedPoints(toPolyData(flipped)), false).passed);
    // Every normal turned over: faces consistent, but they no longer agree with the normals.
    SurfaceMesh inward = mesh;
    for (auto& n : inward.normals) n = -n;
    CHECK_FALSE(checkOrientation(mergedPoints(toPolyData(inward)), false).passed);
    // A tube counted as a sheet fails too: the expected count comes from the directions.
    const ControlNet tube = *presetNet("tube");
    CHECK_FALSE(checkBoundaryLoops(mergedPoints(toPolyData(buildNetMesh(tube, evaluateNetGrid(tube, 5)))), 1, 1).passed);
}

TEST_CASE("nurbs checks: the crease meshed without its split fails mesh.normals on the ridge", "[checks][nurbs][broken]") {
    const ControlNet crease = *presetNet("crease");
    const SurfaceSamples samples = evaluateNetGrid(crease, 5);
    const SurfaceMesh split = buildNetMesh(crease, samples);
    CHECK(checkMeshNormals(crease, split, 5, {}).passed);  // even to the seed's 0.05 deg
    Tolerances half;
    half.normalDegrees = nurbsNormalDegrees;
    CHECK(checkMeshNormals(crease, split, 5, half).passed);
    // The seed's mesh builder knows no creases: one normal for both sides of the ridge.
    SurfaceMesh shared = buildSurfaceMesh(samples);
    const CheckResult broken = checkMeshNormals(crease, shared, 5, half);
    CHECK_FALSE(broken.passed);
    CHECK(broken.figure("max_angle_degrees") > 30.0);
    CHECK(broken.vertices.size() == std::size_t(netGrid(crease, 5).tubeCount()));  // the ridge's vertex row
}
