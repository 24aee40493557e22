#pragma once
// tuning/gpu_production/group:G/workgroups:W/patches:P/N:L: the production
// kernel with each workgroup size G and workgroup target W (which sets the
// ring rows per workgroup: about span * patch rows / W, 1 .. N - 1), next to
// the choice passes/device_tuning.h makes for this device (that row's label
// says "chosen"). Each combination is checked against the exact surface
// before it is timed. Needs the session's context.
namespace donut::bench {

void registerTuningSweep();

}  // namespace donut::bench
