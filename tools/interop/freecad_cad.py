# FreeCAD (freecadcmd, headless) on donut's STEP and IGES exports, and
# FreeCAD's own shapes for donut to read (issue 38), in one run (its start-up
# is the slow part):
#   freecadcmd tools/interop/freecad_cad.py   with DONUT_FREECAD_SPEC=SPEC.json
# (freecadcmd passes no arguments to a script, so the spec comes by the
# environment). SPEC.json:
#   {"imports": ["a.step", "b.iges", ...],
#    "make": {"torus": "t.step", "cylinder": "c.step", "major": R, "minor": r,
#             "radius": rc, "height": h}}
# For each import one line "FREECAD <path>: <json>" of what FreeCAD found:
# whether it read a shape, isValid(), its faces, shells (and whether each is
# closed), solids, FreeCAD's Shape.Volume, and the volume by the divergence
# theorem over each face's B-spline surface as FreeCAD evaluates it
# (getDN, Gauss-Legendre per knot span: V = 1/3 sum of p . (S_u x S_v)),
# the surface's type, degrees, poles and periodic flags. The test judges
# them. Then it makes Part.makeTorus(R, r) (one face) and the side face of
# Part.makeCylinder(rc, h), exports each with exportStep, and prints
# "FREECAD made <path>" for each. Exits 0 unless the script itself fails.
# DONUT_FREECAD_FAULT=face-only (scripts/mutation-check) damages each import
# before it is described: the shape becomes its first face alone (no shell,
# no solid), so the test must fail.
import json
import os
import sys

import FreeCAD  # noqa: F401  (freecadcmd has it loaded; named for clarity)
import Part
import numpy

NODES, WEIGHTS = numpy.polynomial.legendre.leggauss(8)


def spans(knots):
    return [(a, b) for a, b in zip(knots, knots[1:]) if b > a]


def divergence_volume(face):
    surface = face.Surface
    if not hasattr(surface, "getUKnots"):
        return None
    total = 0.0
    for u0, u1 in spans(surface.getUKnots()):
        for v0, v1 in spans(surface.getVKnots()):
            for xu, wu in zip(NODES, WEIGHTS):
                u = u0 + (u1 - u0) * (xu + 1) / 2
                for xv, wv in zip(NODES, WEIGHTS):
                    v = v0 + (v1 - v0) * (xv + 1) / 2
                    p = surface.value(u, v)
                    n = surface.getDN(u, v, 1, 0).cross(surface.getDN(u, v, 0, 1))
                    total += wu * wv * (u1 - u0) * (v1 - v0) / 4 * p.dot(n)
    sign = -1.0 if face.Orientation == "Reversed" else 1.0
    return sign * total / 3.0


def describe(path):
    try:
        shape = Part.read(path)
    except Exception as e:  # FreeCAD raises its own Base.FreeCADError
        return {"read": False, "error": str(e)}
    if os.environ.get("DONUT_FREECAD_FAULT") == "face-only" and shape.Faces:
        shape = shape.Faces[0]
    report = {
        "read": True,
        "valid": shape.isValid(),
        "faces": len(shape.Faces),
        "shells": [s.isClosed() for s in shape.Shells],
        "solids": len(shape.Solids),
        "volume": shape.Volume if shape.Solids else None,
        "divergence_volume": sum(divergence_volume(f) or 0.0 for f in shape.Faces) if shape.Solids else None,
    }
    if shape.Faces:
        s = shape.Faces[0].Surface
        report["surface"] = type(s).__name__
        if hasattr(s, "UDegree"):
            report.update({"degrees": [s.UDegree, s.VDegree], "poles": [s.NbUPoles, s.NbVPoles],
                           "periodic": [s.isUPeriodic(), s.isVPeriodic()], "rational": [s.isURational(), s.isVRational()]})
    return report


def main():
    spec_path = os.environ.get("DONUT_FREECAD_SPEC", "")
    with open(spec_path) as f:
        spec = json.load(f)
    for path in spec.get("imports", []):
        print(f"FREECAD {path}: {json.dumps(describe(path))}", flush=True)
    make = spec.get("make")
    if make:
        Part.makeTorus(make["major"], make["minor"]).exportStep(make["torus"])
        print(f"FREECAD made {make['torus']}", flush=True)
        Part.makeCylinder(make["radius"], make["height"]).Faces[0].exportStep(make["cylinder"])  # the side alone
        print(f"FREECAD made {make['cylinder']}", flush=True)


try:
    main()
except Exception as e:
    print(f"FREECAD script failed: {e!r}", flush=True)
    sys.exit(1)
