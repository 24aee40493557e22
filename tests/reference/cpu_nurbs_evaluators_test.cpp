// The CPU evaluators (exact double CpuEvaluator, float ParallelCpuEvaluator)
// on nets of every kind (issue 36): the grid layout of netGrid() and every
// vertex against the independent reference.
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/parallel_cpu_evaluator.h"
#include "engine/surface/surface_error.h"
#include "tests/reference/nurbs_grid_check.h"

#include <catch2/catch.hpp>

using namespace donut;

TEST_CASE("cpu evaluators: every preset and random nets of every kind match the reference") {
    CpuEvaluator exact;
    ParallelCpuEvaluator parallel({2});
    for (const ControlNet& net : test::netsOfEveryKind())
        for (int level : {2, 5, 17}) {
            INFO(test::describe(net) << ", N = " << level);
            exact.evaluate(net, level);
            parallel.evaluate(net, level);
            for (const SurfaceSamples* s : {&exact.samples(), &parallel.samples()}) {
                test::checkLayout(net, level, *s);
                const test::Agreement worst = test::againstReference(net, *s);
                CHECK(worst.position <= 1e-5);
                CHECK(worst.normalDegrees <= 0.5);
                CHECK(worst.tangent <= 1e-4);
            }
        }
}

TEST_CASE("cpu evaluators: the float evaluator splits big NURBS grids over threads without changing a vertex") {
    // At N = 129 over 65 536 vertices: enough for 2 threads (32 768 each at least).
    const ControlNet net = randomNurbsNet({Closure::clamped, Closure::periodic, false, true}, 4);
    ParallelCpuEvaluator one({1}), two({2});
    one.evaluate(net, 129);
    two.evaluate(net, 129);
    REQUIRE(two.samples().grid.vertexCount() >= 65536);
    CHECK(bitwiseDifferentVertices(one.samples(), two.samples()) == 0);
    const test::Agreement worst = test::againstReference(net, two.samples());
    CHECK(worst.position <= 1e-5);
    CHECK(worst.normalDegrees <= 0.5);
}

TEST_CASE("cpu evaluators: heavy weights on far points evaluate as the same surface (the weights' power-of-two scale)") {
    // Each weight and coordinate is a float, but w P (1e34 x 6e6) is not:
    // the evaluators scale the weights by a power of two first
    // (ControlNet::homogeneousPoint).
    const ControlNet heavy = test::scaledNet(*presetNet("torus"), 1e6f, 1e34f);
    const ControlNet light = test::scaledNet(*presetNet("torus"), 1e6f, 1.0f);
    CHECK(heavy.weightScale() * heavy.weight(0) >= 1.0f);
    CHECK(heavy.weightScale() * heavy.weight(0) < 2.0f);
    CHECK(heavy.homogeneousPoint(0).w / light.homogeneousPoint(0).w == heavy.weightScale() * 1e34f);
    ParallelCpuEvaluator parallel({2});
    parallel.evaluate(heavy, 9);
    const test::Agreement worst = test::againstReference(heavy, parallel.samples());
    CHECK(worst.position <= 1e-5);
    CHECK(worst.normalDegrees <= 0.5);
    CHECK(worst.tangent <= 1e-4);
}
