#pragma once
// The fast CPU evaluation: the same basis tables and row contraction + sweep
// as CpuEvaluator, with the ring rows split across threads and each patch
// row of vertices written as one contiguous run (no periodic index per
// vertex). Same call shape and outputs as CpuEvaluator and the GPU pass.
// Nets of any other kind than the seed's: the same in float with each patch's
// span basis, homogeneous points and the quotient rule, in netGrid()'s layout.
#include "engine/surface/control_net.h"
#include "engine/surface/surface_samples.h"

namespace donut {

struct ParallelCpuEvaluatorDesc {
    int threads = 0;  // 0: std::thread::hardware_concurrency()
};

class ParallelCpuEvaluator {
public:
    explicit ParallelCpuEvaluator(const ParallelCpuEvaluatorDesc& desc = {});

    // Evaluates every vertex of the net's grid at `level` (see SurfaceGrid);
    // throws donut::Error for a level below 2.
    void evaluate(const ControlNet& net, int level);
    const SurfaceSamples& samples() const { return samples_; }
    int threads() const { return threads_; }

private:
    int threads_;
    SurfaceSamples samples_;
};

}  // namespace donut
