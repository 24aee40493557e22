#include "passes/device_tuning.h"

#include <catch2/catch.hpp>

using namespace donut;

TEST_CASE("device tuning: llvmpipe gets one AVX2 step per workgroup and few workgroups", "[tuning]") {
    const EvaluateTuning t = evaluateTuningFor("Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)");
    CHECK(t.device == "llvmpipe");
    CHECK(t.rowGroupSize == 8);
    CHECK(t.targetWorkgroups == 64);
    CHECK(t.nurbsRowsPerStep == 4);  // two invocations along each of 4 rows
    CHECK(!t.reason.empty());
}

TEST_CASE("device tuning: NVIDIA gets a warp per workgroup, AMD a wavefront, others a warp", "[tuning]") {
    const EvaluateTuning nvidia = evaluateTuningFor("NVIDIA Corporation", "NVIDIA H100 80GB HBM3/PCIe/SSE2");
    CHECK(nvidia.device == "NVIDIA");
    CHECK(nvidia.rowGroupSize == 32);
    CHECK(nvidia.targetWorkgroups == 4096);
    CHECK(nvidia.nurbsRowsPerStep == 1);  // a warp along one row: coalesced stores
    const EvaluateTuning amd = evaluateTuningFor("AMD", "AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7)");
    CHECK(amd.device == "AMD");
    CHECK(amd.rowGroupSize == 64);
    const EvaluateTuning other = evaluateTuningFor("Intel", "Mesa Intel(R) UHD Graphics 620 (KBL GT2)");
    CHECK(other.device == "other GPU");
    CHECK(other.rowGroupSize == 32);
}

TEST_CASE("device tuning: rows per workgroup aim at the workgroup target within 1 .. N - 1", "[tuning]") {
    CHECK(rowsPerWorkgroup(4096, 64, 32) == 32);   // 128 wanted, capped at the patch's rows
    CHECK(rowsPerWorkgroup(1024, 64, 32) == 16);
    CHECK(rowsPerWorkgroup(100, 4096, 16) == 1);   // fewer rows than the target: one each
    CHECK(rowsPerWorkgroup(100, 0, 16) == 16);     // a zero target does not divide by zero
}

TEST_CASE("device tuning: a software rasteriser keeps edits within a triangle budget, a GPU has none", "[tuning]") {
    CHECK(drawTuningFor("Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)").editTriangleBudget == 8192);
    CHECK(drawTuningFor("NVIDIA Corporation", "NVIDIA GeForce RTX 3070/PCIe/SSE2").editTriangleBudget == 0);
    // Grouped instances on the software rasteriser only; a GPU draws one per patch.
    CHECK(drawTuningFor("Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)").maxPatchesPerInstance == 64);
    CHECK(drawTuningFor("NVIDIA Corporation", "NVIDIA GeForce RTX 3070/PCIe/SSE2").maxPatchesPerInstance == 1);
}

TEST_CASE("device tuning: adaptive patches share workgroups only while a dispatch keeps the target", "[tuning]") {
    const AdaptiveTuning llvmpipe = adaptiveTuningFor("Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)");
    CHECK(llvmpipe.groupSize == 8);
    CHECK(llvmpipe.targetWorkgroups == 64);
    CHECK(llvmpipe.scanGroupSize == 128);
    CHECK(!llvmpipe.reason.empty());
    const AdaptiveTuning nvidia = adaptiveTuningFor("NVIDIA Corporation", "NVIDIA H100 80GB HBM3/PCIe/SSE2");
    CHECK(nvidia.groupSize == 32);
    CHECK(nvidia.scanGroupSize == 1024);
    // 16 patches: too few to share (16 workgroups < 64), one workgroup per patch as before.
    CHECK(adaptivePatchLanes(16, 8, 64) == 8);
    // 256 patches at 2 lanes: 64 workgroups of 4 patches; 1 lane would leave 32.
    CHECK(adaptivePatchLanes(256, 8, 64) == 2);
    // 64 x 64: one invocation per patch, 512 workgroups.
    CHECK(adaptivePatchLanes(4096, 8, 64) == 1);
    // A GPU's target: 4096 patches at 32 lanes make exactly 4096 workgroups; halving would leave 2048.
    CHECK(adaptivePatchLanes(4096, 32, 4096) == 32);
    CHECK(adaptivePatchLanes(65536, 32, 4096) == 2);
}
