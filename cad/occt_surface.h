#pragma once
// A donut net as OpenCASCADE's exact surface and back (issue 38). U is the
// net's u (rows), V its v (cols); pole (r+1, c+1) is point (r, c). A periodic
// direction of n points is OCCT's periodic B-spline with n poles over one
// period of donut's knots t_0 .. t_n; a clamped one has multiplicity 4 at
// both ends. Repeated knots become multiplicities. The only OCCT header of
// cad/ that others include (donut-bench's rows use toOcctSurface).
#include "engine/surface/control_net.h"

#include <Geom_BSplineSurface.hxx>
#include <Standard_Handle.hxx>

#include <string>

namespace donut {

// The net's exact surface: equal to evaluateNurbs at every parameter (the
// knots are donut's own, so a parameter means the same in both).
Handle(Geom_BSplineSurface) toOcctSurface(const ControlNet& net);

}  // namespace donut
