#pragma once
// Nets for tests and benchmarks, other than the seed's default donut.
#include "control_net.h"

namespace donut {

// rows x cols points uniform in [-halfRange, halfRange]^3: a tangled but valid net.
ControlNet randomNet(int rows, int cols, unsigned seed, float halfRange = 6.0f);

// A torus of rows x cols points with a wobble in both directions: a smooth
// surface of any size (the benchmarks' large nets).
ControlNet wobblyTorus(int rows, int cols);

}  // namespace donut
