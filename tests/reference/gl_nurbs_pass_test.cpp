// The compute pass on nets of every kind (issue 36): its read-back against
// the independent reference evaluator (reference/nurbs_reference.h, global
// parameters from the breakpoints), the grid layout of open directions, and
// partial re-evaluation after moving a point or changing a weight, bit for
// bit what a full pass writes.
#include "engine/base/worst_error.h"
#include "engine/surface/edit_region.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "engine/surface/surface_error.h"
#include "passes/evaluate_pass.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/gl/gl_fixture.h"
#include "tests/reference/nurbs_grid_check.h"

#include <glm/geometric.hpp>

#include <random>

using namespace donut;

namespace {

// A net big enough that one point's patches are a few of many: 14 x 12
// points, random positions, a triple knot in each direction where asked.
ControlNet bigNet(NurbsKind kind, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> coordinate(-5.0f, 5.0f), weight(0.3f, 3.0f);
    const int rows = 14, cols = 12;
    std::vector<glm::vec3> points(std::size_t(rows * cols));
    for (auto& p : points) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
    std::vector<float> weights;
    if (kind.rational)
        for (int i = 0; i < rows * cols; ++i) weights.push_back(weight(rng));
    const auto knots = [&](Closure closure, int n) {
        std::vector<double> t;
        if (kind.uniform) return t;
        for (int s = 0; s <= spanCount(closure, n); ++s) t.push_back(s < 4 ? s : s > 6 ? s - 2 : 4.0);  // 4, 4, 4
        return t;
    };
    return ControlNet(rows, cols, std::move(points), {kind.u, knots(kind.u, rows)}, {kind.v, knots(kind.v, cols)},
                      std::move(weights));
}

EvaluatePass fullOnlyPass() {
    EvaluatePassDesc desc{test::shaderDir()};
    desc.partialUpdates = false;
    return EvaluatePass(desc);
}

}  // namespace

TEST_CASE("evaluate pass: every preset and random nets of every kind match the reference", "[evaluate][nurbs]") {
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()});
    for (const ControlNet& net : test::netsOfEveryKind())
        for (int level : {2, 5, 17}) {
            INFO(test::describe(net) << ", N = " << level);
            REQUIRE(pass.evaluate(net, level));
            const SurfaceSamples gpu = pass.readBack();
            test::checkLayout(net, level, gpu);
            CHECK(pass.grid().openRing == gpu.grid.openRing);
            const test::Agreement worst = test::againstReference(net, gpu);
            CHECK(worst.position <= 1e-5);
            CHECK(worst.normalDegrees <= 0.5);
            CHECK(worst.tangent <= 1e-4);
        }
}

TEST_CASE("evaluate pass: the general kernel's rows per step and workgroup shape change no bit of its read-back",
          "[evaluate][nurbs]") {
    // Each vertex is the same arithmetic whichever invocation computes it, so
    // the driver's choice (the test above judges it against the reference)
    // and the others, a GPU's one row a step among them, write the same bits:
    // rows per group not a multiple of the step, and the open closing row, included.
    test::GlErrorGuard guard;
    EvaluatePass chosen({test::shaderDir()});
    struct Shape {
        int rowsPerStep, groupSize, targetWorkgroups;
    };
    for (const Shape shape : {Shape{1, 8, 64}, Shape{2, 8, 64}, Shape{8, 8, 7}, Shape{4, 32, 4096}, Shape{3, 8, 64}}) {
        EvaluatePass other({.shaderDir = test::shaderDir(), .rowGroupSize = shape.groupSize,
                            .targetWorkgroups = shape.targetWorkgroups, .nurbsRowsPerStep = shape.rowsPerStep});
        for (const ControlNet& net : test::netsOfEveryKind())
            for (int level : {2, 5, 17}) {
                if (net.uniformPeriodic()) continue;  // the seed's kernel
                INFO(test::describe(net) << ", N = " << level << ", " << shape.rowsPerStep << " rows a step, groups of "
                                         << shape.groupSize << ", " << shape.targetWorkgroups << " workgroups");
                chosen.evaluate(net, level);
                other.evaluate(net, level);
                CHECK(bitwiseDifferentVertices(other.readBack(), chosen.readBack()) == 0);
            }
    }
}

TEST_CASE("evaluate pass: a NURBS net's read-back is the exact CPU grid to float rounding", "[evaluate][nurbs]") {
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()});
    for (const ControlNet& net : test::netsOfEveryKind()) {
        INFO(test::describe(net));
        pass.evaluate(net, 9);
        const SurfaceSamples gpu = pass.readBack(), cpu = evaluateNetGrid(net, 9);
        REQUIRE(gpu.positions.size() == cpu.positions.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < gpu.positions.size(); ++i)
            worst = worseError(worst, double(glm::length(glm::vec3(gpu.positions[i]) - glm::vec3(cpu.positions[i]))));
        CHECK(worst <= 1e-5 * net.extent());
    }
}

TEST_CASE("evaluate pass: an open direction ends on its boundary curve, and patch edges are stored once",
          "[evaluate][nurbs]") {
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()});
    const ControlNet sheet = *presetNet("sheet");
    pass.evaluate(sheet, 9);
    // Clamped both ways: the corners are the corner points.
    test::checkCornersInterpolated(sheet, pass.readBack());
    // The tube is open along, closed around: ringCount has the closing row,
    // tubeCount none (its seam column is column 0, shared).
    const ControlNet tube = *presetNet("tube");
    pass.evaluate(tube, 5);
    const SurfaceGrid& t = pass.grid();
    CHECK(t.openRing != t.openTube);
    CHECK(pass.readBack().positions.size() == t.vertexCount());
}

TEST_CASE("evaluate pass: the seed's read-back is unchanged by the general kernel's presence", "[evaluate][nurbs]") {
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()}), fresh({test::shaderDir()});
    const ControlNet donut = ControlNet::defaultDonut();
    fresh.evaluate(donut, 17);
    // A pass that evaluated other kinds first gives the seed the seed's kernel, bit for bit.
    pass.evaluate(*presetNet("torus"), 17);
    pass.evaluate(*presetNet("sheet"), 17);
    pass.evaluate(donut, 17);
    CHECK_FALSE(pass.grid().openRing);
    CHECK(bitwiseDifferentVertices(pass.readBack(), fresh.readBack()) == 0);
    CHECK(maxErrorAgainstExact(donut, pass.readBack()) < 1e-5);
}

TEST_CASE("evaluate pass: a moved point or a new weight of a NURBS net re-evaluates its patches bit for bit as a full pass",
          "[evaluate][nurbs][partial]") {
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()});
    EvaluatePass full = fullOnlyPass();
    std::mt19937 rng(36);
    unsigned seed = 70;
    for (const NurbsKind kind : allNurbsKinds()) {
        if (kind.u == Closure::periodic && kind.v == Closure::periodic && kind.uniform && !kind.rational)
            continue;  // the seed's kind: tests/gl/evaluate_partial_test.cpp
        ControlNet net = bigNet(kind, seed++);
        for (int level : {2, 9}) {
            pass.evaluate(net, level);
            for (int edit = 0; edit < 12; ++edit) {
                const int i = int(rng() % unsigned(net.pointCount()));
                const bool weight = edit % 2 == 1;
                INFO(test::describe(net) << ", N = " << level << ", " << (weight ? "weight" : "position") << " of point "
                                   << i);
                if (weight) net.setWeight(i, net.weight(i) * (edit % 4 == 1 ? 1.7f : 0.6f));
                else net.setPoint(i, net.point(i) + glm::vec3(0.3f, -0.2f, 0.5f));
                REQUIRE(pass.evaluate(net, level));
                // Only the patches that use the point: counted from the spans by hand
                // for the corner (0, 0) below; here no more than 4 x 4 of them.
                CHECK(pass.lastDispatchedPatches() <= 16);
                CHECK(pass.lastDispatchedPatches() == patchCount(patchRunsToEvaluate(net, {i})));
                full.evaluate(net, level);
                REQUIRE(full.lastDispatchedPatches() == net.patchCount());
                CHECK(bitwiseDifferentVertices(pass.readBack(), full.readBack()) == 0);
            }
        }
    }
}

TEST_CASE("evaluate pass: a NURBS point's patches wrap only in periodic directions", "[evaluate][nurbs][partial]") {
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()});
    // Point (0, 0) of a uniform net: periodic both ways it is used by 4 x 4
    // patches (across both seams); clamped both ways only by patch (0, 0);
    // clamped in u only, by 1 x 4.
    const std::vector<std::pair<NurbsKind, int>> cases = {
        {{Closure::periodic, Closure::periodic, true, true}, 16},
        {{Closure::clamped, Closure::clamped, true, true}, 1},
        {{Closure::clamped, Closure::periodic, true, false}, 4},
        {{Closure::periodic, Closure::clamped, true, true}, 4}};
    for (const auto& [kind, patches] : cases) {
        ControlNet net = bigNet(kind, 5);
        pass.evaluate(net, 5);
        net.setPoint(0, net.point(0) + glm::vec3(1.0f));
        INFO(test::describe(net));
        pass.evaluate(net, 5);
        CHECK(pass.lastDispatchedPatches() == patches);
    }
}

TEST_CASE("evaluate pass: new knots, a new closure or the seed's first weight are full passes", "[evaluate][nurbs][partial]") {
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()});
    EvaluatePass full = fullOnlyPass();
    ControlNet seed = wobblyTorus(12, 12);
    pass.evaluate(seed, 9);
    seed.setWeight(20, 2.0f);  // now rational: the general kernel
    pass.evaluate(seed, 9);
    CHECK(pass.lastDispatchedPatches() == seed.patchCount());
    full.evaluate(seed, 9);
    CHECK(bitwiseDifferentVertices(pass.readBack(), full.readBack()) == 0);
    const ControlNet base = bigNet({Closure::clamped, Closure::periodic, false, true}, 9);
    pass.evaluate(base, 9);
    const ControlNet reknotted(base.rows(), base.cols(), base.points(), {Closure::clamped, {}}, base.vDirection(),
                               base.weights());
    pass.evaluate(reknotted, 9);
    CHECK(pass.lastDispatchedPatches() == reknotted.patchCount());
    CHECK(test::againstReference(reknotted, pass.readBack()).position <= 1e-5);
    const ControlNet closed(base.rows(), base.cols(), base.points(), {Closure::periodic, {}}, base.vDirection(),
                            base.weights());
    pass.evaluate(closed, 9);
    CHECK(pass.lastDispatchedPatches() == closed.patchCount());
    CHECK_FALSE(pass.grid().openRing);
    CHECK(test::againstReference(closed, pass.readBack()).position <= 1e-5);
}

TEST_CASE("evaluate pass: weights spread to the limit keep normals within half a degree", "[evaluate][nurbs]") {
    // docs/nets.md derives the spread of 1e4 from float evaluation: check the
    // kernel's own arithmetic (power basis, Horner, quotient rule) meets it.
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()});
    std::mt19937 rng(1e4);
    std::uniform_real_distribution<float> exponent(-3.99f, 0.0f);
    for (const ControlNet& base : {*presetNet("torus"), *presetNet("sheet"), *presetNet("tube")}) {
        std::vector<float> weights;
        for (int i = 0; i < base.pointCount(); ++i) weights.push_back(std::pow(10.0f, exponent(rng)));
        const ControlNet net(base.rows(), base.cols(), base.points(), base.uDirection(), base.vDirection(), weights);
        INFO(test::describe(net));
        pass.evaluate(net, 17);
        const test::Agreement worst = test::againstReference(net, pass.readBack());
        CHECK(worst.position <= 1e-5);
        CHECK(worst.normalDegrees <= 0.5);
    }
}

TEST_CASE("evaluate pass: heavy weights on far points evaluate as the same surface, and an edit that rescales them is "
          "a full pass", "[evaluate][nurbs][partial]") {
    // Each weight and coordinate is a float, but w P (1e34 x 6e6) is not:
    // the pass sums (s w P, s w) with s a power of two (ControlNet::homogeneousPoint).
    test::GlErrorGuard guard;
    EvaluatePass pass({test::shaderDir()});
    EvaluatePass full = fullOnlyPass();
    ControlNet heavy = test::scaledNet(*presetNet("torus"), 1e6f, 1e34f);
    REQUIRE(pass.evaluate(heavy, 9));
    const test::Agreement worst = test::againstReference(heavy, pass.readBack());
    CHECK(worst.position <= 1e-5);
    CHECK(worst.normalDegrees <= 0.5);
    CHECK(worst.tangent <= 1e-4);
    // Heavier still, past the next power of two: every homogeneous point changes, not one.
    const float before = heavy.weightScale();
    heavy.setWeight(0, heavy.weight(0) * 4.0f);
    REQUIRE(heavy.weightScale() != before);
    REQUIRE(pass.evaluate(heavy, 9));
    CHECK(pass.lastDispatchedPatches() == heavy.patchCount());
    full.evaluate(heavy, 9);
    CHECK(bitwiseDifferentVertices(pass.readBack(), full.readBack()) == 0);
    CHECK(test::againstReference(heavy, pass.readBack()).position <= 1e-5);
}
