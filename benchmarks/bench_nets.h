#pragma once
// The nets the benchmark evaluates and the agreement checks between
// evaluators. No GL.
#include "engine/control_net.h"
#include "engine/surface_samples.h"

#include <cstddef>

namespace donut::bench {

// 4 x 4: the seed's donut; larger: a wobbly torus with rows x cols points.
ControlNet benchmarkNet(int rows, int cols);
ControlNet randomNet(int rows, int cols, unsigned seed);

// Largest distance, relative to the net's extent, between `samples` and the
// exact (double) formula, over every `stride`-th vertex (and the last one).
double maxErrorAgainstExact(const ControlNet& net, const SurfaceSamples& samples, std::size_t stride = 1);
// Largest distance, relative to the net's extent, between two evaluations
// of the same grid; infinity when the grids differ.
double maxDifference(const ControlNet& net, const SurfaceSamples& a, const SurfaceSamples& b);

inline constexpr double agreementTolerance = 1e-5;

}  // namespace donut::bench
