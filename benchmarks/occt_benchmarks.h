#pragma once
// donut-bench's OpenCASCADE rows (occt_benchmarks.cpp says which), only
// where DONUT_HAVE_OCCT.
namespace donut::bench {

void registerOcctBenchmarks();

}  // namespace donut::bench
