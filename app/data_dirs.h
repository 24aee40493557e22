#pragma once
// Where donut's run-time data lives: the GLSL shaders, config/ and assets/.
// They are found relative to the running executable, so an installed prefix
// (bin/donut next to share/donut/) can be moved or copied anywhere; the build
// tree mirrors that layout with links to the sources (the top CMakeLists.txt).
#include <filesystem>
#include <string>

namespace donut {

// The running executable's own path (/proc/self/exe), or empty when it cannot be read.
std::filesystem::path executablePath();

// The data directory `name` ("shaders", "config" or "assets"): the environment
// variable `envVar` when it is set and not empty, else the first that exists of
// <executable dir>/../share/donut/<name> (an installed prefix) and
// <executable dir>/share/donut/<name> (the build tree). Throws donut::Error
// naming the places it looked and the variable that overrides them.
std::filesystem::path findDataDir(const std::string& name, const char* envVar);

}  // namespace donut
