#pragma once
// The control net file (docs/nets.md):
//
//   {"rows": R, "cols": C, "points": [[x,y,z], ...],
//    "u": {"closure": "periodic" | "clamped", "knots": [t_0, ..., t_S]},
//    "v": {...}, "weights": [w_0, ...]}
//
// points and weights row-major (index r*C + c); u runs along the rows, v along
// the cols. "u", "v" and "weights" are optional, and so are "closure"
// (periodic) and "knots" (uniform) inside u and v: a file without them is the
// seed's kind of net, as before. Other keys are allowed and ignored.
#include "engine/base/atomic_file.h"
#include "engine/surface/control_net.h"

#include <string>
#include <string_view>

namespace donut {

// Throws donut::Error "<source>: <where>: <why>" (where: "u.knots[3]",
// "weights[5] (row 1, col 1)", ...); nothing is returned on a bad file, so a
// caller's current net is never touched. Nets of every kind are read.
ControlNet parseNet(std::string_view json, const std::string& sourceName);
// By extension: .step, .stp, .iges and .igs go to the CAD reader installed
// below, any other name is a JSON net file.
ControlNet loadNet(const std::string& path);

// The reader of STEP and IGES nets (cad/readCadFile, through OpenCASCADE,
// issue 38), which the engine does not link: a program built with it
// installs it once at start-up. With none installed, loadNet refuses those
// extensions in one line naming what to install.
using CadNetReader = ControlNet (*)(const std::string& path);
void installCadNetReader(CadNetReader reader);
// Whether loadNet hands `path` to the CAD reader (its extension, any case).
bool isCadNetPath(const std::string& path);
// What a build without OpenCASCADE says for `what` ("reading 'x.step'").
std::string cadMissingMessage(const std::string& what);

// Writes "u", "v" and "weights" only where they are not the default, so a
// net of the seed's kind is written exactly as before they existed. Numbers
// are the shortest text that reads back as the same float (points, weights)
// or double (knots).
std::string formatNet(const ControlNet& net);
// Atomic: a failed save leaves any existing file as it was. A STEP or IGES
// name (isCadNetPath) is refused: `donut export` writes those.
void saveNet(const std::string& path, const ControlNet& net, const AtomicWriteHooks& hooks = {});

}  // namespace donut
