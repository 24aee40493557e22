#pragma once
// The engine's nets as the independent reference's (reference/nurbs_reference.h).
#include "engine/surface/control_net.h"
#include "reference/nurbs_checks.h"
#include "reference/nurbs_reference.h"

namespace donut::test {

// The engine's net as the reference reads it (plain data: the reference's own conversion).
inline reference::NurbsNet asReference(const ControlNet& net) { return reference::toNurbsNet(net); }

// The length of span `span` of a direction (its breakpoints' difference):
// the factor between the engine's local derivatives and the reference's global ones.
inline double spanLength(const SplineDirection& d, int points, int span) {
    const auto t = breakpoints(d, points);
    return t[std::size_t(span + 1)] - t[std::size_t(span)];
}

}  // namespace donut::test
