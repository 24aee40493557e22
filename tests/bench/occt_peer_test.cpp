// donut-bench's OpenCASCADE rows (benchmarks/occt_peer.h) before anything is
// timed: OCCT's D1 equals donut's exact evaluation (evaluateNurbs, in double)
// on every net preset, so occt_d1 computes the same surface donut's
// evaluators do; and the brepmesh row's deviation is `donut check
// --deflection`'s sampler (reference::checkDeviation) to the last sample.
#include "benchmarks/occt_peer.h"

#include "engine/base/worst_error.h"
#include "engine/mesh/adaptive_mesh.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/nurbs_grid.h"
#include "testing/sample_nets.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <string>
#include <vector>

using namespace donut;
using namespace donut::bench;

namespace {

struct NamedNet {
    std::string name;
    ControlNet net;
};
// Every preset (uniform, exact rational, open, non-uniform, creased) and a random uniform net.
std::vector<NamedNet> nets() {
    std::vector<NamedNet> out;
    for (const NetPreset& preset : netPresets()) out.push_back({std::string(preset.name), preset.build()});
    out.push_back({"random 7x5", randomNet(7, 5, 42)});
    return out;
}

// OCCT's point and local derivatives against evaluateNurbs, over the net's extent.
double occtErrorAgainstExact(const ControlNet& net, const OcctSurface& occt, PatchId patch, double u, double v) {
    const OcctPoint o = occt.at(patch, u, v);
    const NurbsSample e = evaluateNurbs(net, patch, u, v);
    return std::max({glm::length(o.position - e.position), glm::length(o.du - e.du), glm::length(o.dv - e.dv)}) /
           net.extent();
}

// donut's adaptive mesh as the brepmesh row sees OCCT's: nodes with knot-domain parameters, triangles
// (each quad on both diagonals, as checkDeviation samples it).
ParameterMesh asParameterMesh(const ControlNet& net, const AdaptiveTessellation& t) {
    ParameterMesh mesh;
    for (int p = 0; p < t.levels.patchCount(); ++p)
        forEachPatchFace(t.levels, t.offsets, p, [&](const AdaptiveFace& f) {
            static constexpr std::array<std::array<int, 3>, 4> split{{{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}}};
            for (std::size_t k = 0; k < (f.corners == 3 ? 1u : 4u); ++k) {
                std::array<std::uint32_t, 3> triangle{};
                for (std::size_t c = 0; c < 3; ++c) {
                    const std::size_t corner = std::size_t(split[k][c]);
                    triangle[c] = std::uint32_t(mesh.positions.size());
                    mesh.positions.push_back(glm::dvec3(t.mesh.positions[f.index[corner]]));
                    const glm::dvec2 uv = f.uv[corner];
                    mesh.parameters.push_back(knotParameter(net, {p / t.levels.cols, p % t.levels.cols}, uv.x, uv.y).at);
                }
                mesh.triangles.push_back(triangle);
            }
        });
    return mesh;
}

}  // namespace

TEST_CASE("occt_d1: OpenCASCADE's D1 is donut's exact surface and local tangents on every preset", "[bench][occt]") {
    constexpr double tolerance = 1e-11;  // of the extent: both in double
    for (const auto& [name, net] : nets()) {
        INFO(name);
        const OcctSurface occt(net);
        double worst = 0.0;
        for (int r = 0; r < net.patchRows(); ++r)
            for (int c = 0; c < net.patchCols(); ++c)
                for (double u : {0.0, 0.125, 0.5, 0.875, 1.0})
                    for (double v : {0.0, 0.3, 0.7, 1.0}) worst = worseError(worst, occtErrorAgainstExact(net, occt, {r, c}, u, v));
        CHECK(worst < tolerance);
    }
}

TEST_CASE("occt_d1: the evaluators' grids equal donut's exact grid on every preset", "[bench][occt]") {
    constexpr double tolerance = 1e-6;  // of the extent: float outputs
    for (const auto& [name, net] : nets())
        for (int threads : {1, 0})
            for (int level : {2, 9}) {
                INFO(name << ", " << threads << " threads (0: all), N = " << level);
                auto evaluator = createOcctD1Evaluator(threads);
                evaluator->prepare(net, level);
                const SurfaceSamples occt = evaluator->result();
                const SurfaceSamples exact = evaluateNetGrid(net, level);
                REQUIRE(occt.positions.size() == exact.positions.size());
                double worst = 0.0;
                for (std::size_t i = 0; i < exact.positions.size(); ++i)
                    worst = worseErrors({worst, glm::length(occt.positions[i] - exact.positions[i]),
                                         glm::length(occt.tangentsU[i] - exact.tangentsU[i]),
                                         glm::length(occt.tangentsV[i] - exact.tangentsV[i])});
                CHECK(worst / net.extent() < tolerance);
            }
}

TEST_CASE("occt_d1: a knot-domain parameter is located in the patch it came from", "[bench][occt]") {
    for (const auto& [name, net] : nets())
        for (int r = 0; r < net.patchRows(); ++r)
            for (int c = 0; c < net.patchCols(); ++c) {
                INFO(name << " patch (" << r << ", " << c << ")");
                const auto [patch, local] = locateInPatch(net, knotParameter(net, {r, c}, 0.25, 0.75).at);
                CHECK(patch.row == r);
                CHECK(patch.col == c);
                CHECK(local.x == Approx(0.25).margin(1e-12));
                CHECK(local.y == Approx(0.75).margin(1e-12));
            }
}

TEST_CASE("brepmesh row: its deviation is donut check --deflection's sampler", "[bench][occt]") {
    for (const char* name : {"donut", "torus", "tube", "crease"}) {
        INFO(name);
        const ControlNet net = *presetNet(name);
        const AdaptiveChoice choice = chooseAdaptive(net, 0.05);
        const Deviation check = adaptiveDeviation(net, choice.tessellation);
        const MeshDeviation row = meshDeviation(net, asParameterMesh(net, choice.tessellation), 0.05);
        CHECK(row.deviation.samples == check.samples);
        CHECK(row.deviation.worst == Approx(check.worst).epsilon(1e-9));
        CHECK(row.trianglesOver == 0);
        CHECK(check.worst <= 0.05);
    }
}

TEST_CASE("brepmesh row: OpenCASCADE's nodes lie on the surface at their parameters", "[bench][occt]") {
    for (const char* name : {"donut", "torus", "sheet"}) {
        INFO(name);
        const ControlNet net = *presetNet(name);
        const ParameterMesh mesh = occtBRepMesh(net, 0.05);
        REQUIRE(mesh.triangles.size() > 100);
        double worst = 0.0;
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const auto [patch, local] = locateInPatch(net, mesh.parameters[i]);
            worst = worseError(worst, glm::length(mesh.positions[i] - evaluateNurbs(net, patch, local.x, local.y).position));
        }
        CHECK(worst / net.extent() < 1e-9);
        const MeshDeviation d = meshDeviation(net, mesh, 0.05);
        CHECK(d.deviation.samples == 102 * mesh.triangles.size());  // (i, j, k) / 13 without the corners
        CHECK(d.worstClosest <= 0.05);  // OCCT meets its own D by the distance to the surface
    }
}
