#include "benchmarks/bench_nets.h"
#include "benchmarks/cpu_evaluators.h"
#include "engine/cpu_evaluator.h"
#include "engine/error.h"
#include "engine/parallel_cpu_evaluator.h"

#include <catch2/catch.hpp>

using namespace donut;

TEST_CASE("parallel CPU evaluator: equals the engine's evaluator for any thread count", "[bench]") {
    for (const ControlNet& net : {ControlNet::defaultDonut(), bench::randomNet(7, 5, 42), bench::benchmarkNet(9, 6)})
        for (int level : {2, 3, 8, 17})
            for (int threads : {1, 2, 3, 64}) {
                INFO(net.rows() << " x " << net.cols() << " net, N = " << level << ", " << threads << " threads");
                ParallelCpuEvaluator parallel({threads});
                parallel.evaluate(net, level);
                CpuEvaluator single;
                single.evaluate(net, level);
                CHECK(bench::maxDifference(net, parallel.samples(), single.samples()) < 1e-6);
                CHECK(bench::maxErrorAgainstExact(net, parallel.samples()) < bench::agreementTolerance);
            }
}

TEST_CASE("parallel CPU evaluator: a grid large enough to split across threads", "[bench]") {
    const ControlNet net = bench::benchmarkNet(16, 16);
    CpuEvaluator single;
    single.evaluate(net, 33);  // 262144 vertices: several threads' worth
    for (int threads : {2, 3}) {
        INFO(threads << " threads");
        ParallelCpuEvaluator parallel({threads});
        parallel.evaluate(net, 33);
        CHECK(bench::maxDifference(net, parallel.samples(), single.samples()) < 1e-6);
        CHECK(bench::maxErrorAgainstExact(net, parallel.samples(), 97) < bench::agreementTolerance);
    }
}

TEST_CASE("parallel CPU evaluator: re-evaluates into the same storage at a new level", "[bench]") {
    ParallelCpuEvaluator evaluator({2});
    const ControlNet net = bench::randomNet(5, 4, 3);
    evaluator.evaluate(net, 12);
    evaluator.evaluate(net, 5);
    CHECK(evaluator.samples().grid.level == 5);
    CHECK(evaluator.samples().positions.size() == evaluator.samples().grid.vertexCount());
    CHECK(bench::maxErrorAgainstExact(net, evaluator.samples()) < bench::agreementTolerance);
    CHECK_THROWS_AS(evaluator.evaluate(net, 1), Error);
}

TEST_CASE("naive CPU loop: matches the exact formula", "[bench]") {
    const ControlNet net = bench::randomNet(6, 7, 9);
    SurfaceSamples samples;
    bench::evaluateNaiveCpu(net, 9, samples);
    CHECK(bench::maxErrorAgainstExact(net, samples) < bench::agreementTolerance);
}
