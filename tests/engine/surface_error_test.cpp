// The error measures behind every agreement check: a NaN is the worst error,
// never 0, and a wrong grid is infinitely wrong.
#include "engine/cpu_evaluator.h"
#include "engine/sample_nets.h"
#include "engine/surface_error.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace donut;

namespace {

SurfaceSamples exactSamples(const ControlNet& net, int level) {
    CpuEvaluator cpu;
    cpu.evaluate(net, level);
    return cpu.samples();
}

constexpr float floatNaN = std::numeric_limits<float>::quiet_NaN();

}  // namespace

TEST_CASE("surface error: a NaN is the worst error, never 0", "[error]") {
    CHECK(std::isnan(worseError(0.0, std::nan(""))));
    CHECK(std::isnan(worseError(std::nan(""), 1.0)));
    CHECK(worseError(0.25, 0.5) == 0.5);
    CHECK(std::isinf(worseError(std::numeric_limits<double>::infinity(), 0.5)));

    const ControlNet net = randomNet(7, 5, 3);
    const SurfaceSamples good = exactSamples(net, 9);
    REQUIRE(maxErrorAgainstExact(net, good) < 1e-6);
    REQUIRE(maxSampleDifference(net, good, good) == 0.0);

    SECTION("one NaN position among thousands") {
        SurfaceSamples bad = good;
        bad.positions[1234].y = floatNaN;
        CHECK(std::isnan(maxErrorAgainstExact(net, bad)));
        CHECK_FALSE(maxErrorAgainstExact(net, bad) < 1e-6);  // how every agreement check reads it
        CHECK(std::isnan(maxSampleDifference(net, good, bad)));
        CHECK(std::isnan(maxSampleDifference(net, bad, good)));
    }
    SECTION("a NaN tangent") {
        SurfaceSamples bad = good;
        bad.tangentsV.back().x = floatNaN;
        CHECK(std::isnan(maxErrorAgainstExact(net, bad)));
        CHECK(std::isnan(maxSampleDifference(net, good, bad)));
    }
    SECTION("an all-NaN read-back") {
        SurfaceSamples bad = good;
        for (auto* array : {&bad.positions, &bad.tangentsU, &bad.tangentsV})
            for (auto& v : *array) v = glm::vec4(floatNaN);
        CHECK_FALSE(maxErrorAgainstExact(net, bad) < 1e-6);
        CHECK_FALSE(maxSampleDifference(net, good, bad) < 1e-6);
    }
    SECTION("a read-back of another grid") {
        const SurfaceSamples other = exactSamples(net, 5);
        CHECK(std::isinf(maxSampleDifference(net, good, other)));
        CHECK(std::isinf(maxErrorAgainstExact(randomNet(5, 7, 3), good)));
    }
}
