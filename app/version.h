#pragma once
// The version of the donut build in use: the package version (PROJECT_VERSION
// of the top CMakeLists.txt) and, when built from a git checkout, `git describe`.
#include <string>

namespace donut {

// "0.2.0": what find_package(donut 0.2) compares against.
std::string packageVersion();
// "0.2.0 (v0.1.0-42-gabc1234)" from a checkout, else the package version alone.
std::string versionString();

}  // namespace donut
