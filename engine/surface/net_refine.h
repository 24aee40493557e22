#pragma once
// Exact refinement ("refine all"): a knot at the middle of every non-empty
// span of one direction, the surface as it was (up to the float rounding of
// the new points). The seed's kind keeps its own closed form below (its rows
// or columns double); any other net goes through Boehm's insertKnot
// (knot_insertion.h), one span at a time, S spans giving S new rows. No GL
// in here.
//
// Indexing (control_net.h): patch r uses points r .. r+3, so point k weighs
// most at the start of patch k-1 (its Greville abscissa is k-1). With the
// refined points
//   Q[2j]   = (P[j] + P[j+1]) / 2
//   Q[2j+1] = (P[j] + 6 P[j+1] + P[j+2]) / 8      (indices mod R)
// old patch r at u is new patch 2r at 2u (u < 1/2) or 2r+1 at 2u-1: the
// parameter doubles, every patch splits in two, and seams stay where they were.
#include "engine/surface/control_net.h"

#include <utility>
#include <vector>

namespace donut {

enum class RefineDirection { rows, cols };
const char* toString(RefineDirection direction);

// The net with every span of `direction` halved (twice the rows or columns
// for the seed's kind). Throws donut::Error (nothing changes) when the new
// count would pass ControlNet::maxSize.
ControlNet refineNet(const ControlNet& net, RefineDirection direction);

// A refined net and where the old points along the direction went:
// newIndex[k] is the new row (rows) or column (cols) of old row / column k,
// the copy of it when the refinement kept one, else the new point that
// replaced it nearest (for the seed's kind 2k - 1, the point that weighs
// most where old point k did). What the editor's selection follows.
struct TrackedNet {
    ControlNet net;
    std::vector<int> newIndex;
};
TrackedNet refineNetTracked(const ControlNet& net, RefineDirection direction);
// One knot at a global parameter (insertKnot, knot_insertion.h), tracked the same way.
TrackedNet insertKnotTracked(const ControlNet& net, RefineDirection direction, double parameter);

// The global (knot) parameter of patch row (rows) or column (cols) `patch`
// at local parameter `local` in [0, 1].
double globalParameter(const ControlNet& net, RefineDirection direction, int patch, double local);
// The patch row / column holding global parameter `t` (wrapped into the
// domain when periodic, clamped to it when not) and the local parameter there.
std::pair<int, double> patchAtParameter(const ControlNet& net, RefineDirection direction, double t);

// Whether `net` can be refined that way ("" when it can, else why not).
std::string refinementRefusal(const ControlNet& net, RefineDirection direction);

// The largest distance, over a grid of `samplesPerPatch` x `samplesPerPatch`
// parameters in every patch of `coarse`, between `coarse`'s surface and
// `fine`'s at the same point (fine = refineNet(coarse, direction), or any
// knot insertion into it for nets other than the seed's kind: the same
// global parameters).
double refinementDifference(const ControlNet& coarse, const ControlNet& fine, RefineDirection direction,
                            int samplesPerPatch = 5);

}  // namespace donut
