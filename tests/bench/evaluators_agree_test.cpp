#include "benchmarks/agreement.h"
#include "benchmarks/bench_nets.h"
#include "benchmarks/gpu_evaluators.h"
#include "benchmarks/surface_evaluator.h"
#include "gl/gl_fixture.h"

#include <algorithm>

using namespace donut;

TEST_CASE("benchmark evaluators: all agree with the exact formula and with the production pass", "[bench]") {
    test::GlErrorGuard guard;
    test::headlessContext();
    const bench::AgreementReport report = bench::checkAgreement(test::shaderDir());
    INFO(report.summary << "\n" << report.failures);
    CHECK(report.ok);
    CHECK(report.evaluators >= 7);
    CHECK(report.worstAgainstExact < bench::agreementTolerance);
}

TEST_CASE("benchmark evaluators: a 64 x 64 net (4096 patches, several uniform bands) at N = 5", "[bench]") {
    test::GlErrorGuard guard;
    test::headlessContext();
    const ControlNet net = bench::benchmarkNet(64, 64);
    for (const auto& entry : bench::evaluatorRegistry()) {
        if (entry.name == "cpu_reference" || !entry.unavailable.empty()) continue;  // slow; or not in this build
        INFO(entry.name);
        auto evaluator = entry.create(test::shaderDir());
        evaluator->prepare(net, 5);
        CHECK(maxErrorAgainstExact(net, evaluator->result(), 7) < bench::agreementTolerance);
    }
}

TEST_CASE("benchmark evaluators: OpenSubdiv's rows are registered, runnable when built with OpenSubdiv", "[bench]") {
    const auto& registry = bench::evaluatorRegistry();
    for (const char* name : {"osd_cpu", "osd_omp", "osd_glcompute"}) {
        INFO(name);
        const auto entry = std::find_if(registry.begin(), registry.end(), [&](const auto& e) { return e.name == name; });
        REQUIRE(entry != registry.end());
        CHECK((entry->create == nullptr) == !entry->unavailable.empty());
#ifdef DONUT_BENCH_WITH_OPENSUBDIV
        if (std::string(name) == "osd_cpu") CHECK(entry->unavailable.empty());
#else
        CHECK(!entry->unavailable.empty());
#endif
    }
}

TEST_CASE("benchmark evaluators: the production kernel agrees at every workgroup size and target the sweep times",
          "[bench]") {
    test::GlErrorGuard guard;
    test::headlessContext();
    for (int group : {4, 8, 16, 32, 64, 128})
        for (int workgroups : {1, 16, 64, 4096}) {
            INFO("group " << group << ", target " << workgroups << " workgroups");
            bench::ComputePassEvaluator evaluator(
                EvaluatePassDesc{.shaderDir = test::shaderDir(), .rowGroupSize = group, .targetWorkgroups = workgroups});
            for (const ControlNet& net : {bench::benchmarkNet(4, 4), bench::benchmarkNet(64, 64)}) {
                evaluator.prepare(net, 9);
                CHECK(maxErrorAgainstExact(net, evaluator.result(), 3) < bench::agreementTolerance);
            }
        }
}
