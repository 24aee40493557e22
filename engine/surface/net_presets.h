#pragma once
// Named example nets, one of each kind the net model allows (issue 36): the
// seed's donut, an exact rational torus, an open tube, a curved sheet with
// non-uniform knots and a sheet folded along a crease (a triple knot). One
// registry, netPresets(); presetNet() looks a name up in it.
//
// Every preset follows the donut's orientation: t_u x t_v points out of a
// closed surface (the torus, the tube's outside) and up (+z) for the sheets.
// Each is small (at most 12 x 12 points) and accepted by the ControlNet
// constructor.
#include "engine/surface/control_net.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace donut {

struct NetPreset {
    std::string_view name;     // e.g. "torus": lower case, no spaces
    std::string_view summary;  // one line for a listing
    ControlNet (*build)();
};

// The presets, the default ("donut", ControlNet::defaultDonut()) first.
const std::vector<NetPreset>& netPresets();
// The preset of that name (null: none), without building its net.
const NetPreset* findPreset(std::string_view name);
// The preset's net, or nothing for a name no preset has.
std::optional<ControlNet> presetNet(std::string_view name);
// "donut, torus, tube, sheet, crease": for a message refusing an unknown name.
std::string presetNames();

// The torus about +z centred at the origin with major radius R (the centre
// circle of the tube) and minor radius r (the tube's), 0 < r < R, exactly:
// 12 x 12 points, periodic both ways, both directions the rational circle of
// 4 quarter arcs (each a degree-elevated rational quadratic, so every
// breakpoint has multiplicity 3): breakpoints 0,1,1,1,2,2,2,3,3,3,4,4,4, the
// non-empty spans 0, 3, 6, 9, each a quarter turn (arc k is points 3k..3k+3).
// u (rows) goes counter-clockwise about +z from azimuth 0 (+x); v (cols) goes
// around the tube from the outer equator, rising first (then the top, the
// inner equator, the bottom), so t_u x t_v points out of the tube. Weights are
// the products of the two circles' weights, 1 and (1 + sqrt 2) / 3. Throws
// donut::Error for radii that make no ring torus.
ControlNet exactTorus(double majorRadius, double minorRadius);

}  // namespace donut
