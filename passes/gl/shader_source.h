#pragma once
// Reads a shader file from the shader directory, inlining `#include "x"`
// lines (from the same directory) and keeping line numbers true: each part
// gets its own GLSL source-string number, so a driver message "2:14" can be
// mapped back to "bindings.h:14". No GL here.
#include <string>
#include <vector>

namespace donut::gl {

struct ShaderSource {
    std::string text;                    // what the driver compiles
    std::vector<std::string> fileNames;  // index = GLSL source-string number
    // Rewrites a driver info log, replacing "N:L(C)" / "N(L)" prefixes with
    // "file:L"; lines it cannot map are kept as they are.
    std::string describeLog(const std::string& driverLog) const;
};

// Throws donut::Error naming the file (and the including file and line).
ShaderSource loadShaderSource(const std::string& shaderDir, const std::string& fileName);

}  // namespace donut::gl
