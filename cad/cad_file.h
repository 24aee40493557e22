#pragma once
// STEP and IGES files of a net's exact surface, through OpenCASCADE (issue
// 38; docs/formats.md, "Exact CAD exchange"). No OCCT header here: the app
// includes this one.
#include "engine/surface/control_net.h"

#include <string>

namespace donut {

struct CadWriteOptions {
    double millimetresPerUnit = 1.0;  // the file is in millimetres; a net unit is this many
    std::string originatingSystem;    // the header's originating system, e.g. "donut 0.3.0"
};

// What was written: one B-spline face, in a closed shell and a solid where
// the net is periodic both ways (its volume, in cubic millimetres, by
// OpenCASCADE's BRepGProp to 1e-9), else in an open shell.
struct CadWritten {
    bool solid = false;
    double volume = 0.0;
    int uPoles = 0;
    int vPoles = 0;
};

// .step / .stp (AP214, STEPControl_Writer) or .iges / .igs (IGESControl_Writer,
// BRep mode: entity 128 in a 514 shell, 186 for a solid), chosen by the
// extension (case-insensitive). Atomic. Throws donut::Error for another
// extension, a shape OpenCASCADE finds invalid, or a failed write.
CadWritten writeCadFile(const std::string& path, const ControlNet& net, const CadWriteOptions& options = {});

// The net of a STEP or IGES file that holds one untrimmed face: a B-spline
// surface of degree 3, or of a lower degree (raised exactly), or an analytic
// surface (a cylinder, a torus: OpenCASCADE's BRepBuilderAPI_NurbsConvert).
// Coordinates are read in millimetres, one per net unit. Throws donut::Error
// "'<path>': <why>" for anything else (not such a file, no face, several,
// a trimmed face, a degree over 3, a net the rule refuses).
ControlNet readCadFile(const std::string& path);

}  // namespace donut
