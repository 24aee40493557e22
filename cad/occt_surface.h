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

// The net of an OCCT B-spline surface of degree 3 both ways (raise lower
// degrees first: elevatedToCubic), the inverse of toOcctSurface for the nets
// it makes whose periodic knots do not run across the seam from t_0 (those
// come back with the run at t_n: the same surface, its points renumbered).
// Points and weights are rounded to float, as a net holds them. Throws
// donut::Error "<where>: <why>" for a surface donut cannot hold (a degree
// other than 3, a knot of multiplicity 4, too few or too many poles, a point
// or weight the net rule refuses).
ControlNet fromOcctSurface(const Geom_BSplineSurface& surface, const std::string& where);

// A copy raised to degree 3 in each direction of a lower degree (exact:
// Geom_BSplineSurface::IncreaseDegree); throws donut::Error "<where>: <why>"
// for a degree over 3, which only an approximation could lower.
Handle(Geom_BSplineSurface) elevatedToCubic(const Geom_BSplineSurface& surface, const std::string& where);

}  // namespace donut
