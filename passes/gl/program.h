#pragma once
// A linked GL program built from shader files. Construction either succeeds
// with a working program or throws naming the file, line and driver message;
// there is no silent empty program. Uniform locations are looked up once,
// at link time.
#include "passes/gl/object.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace donut::gl {

struct ShaderStageDesc {
    GLenum stage = GL_NONE;  // GL_COMPUTE_SHADER, GL_VERTEX_SHADER, ...
    std::string file;        // relative to the shader directory
    std::string defines;     // extra "#define" lines inserted after #version
};

struct ProgramDesc {
    std::string label;
    std::string shaderDir;
    std::vector<ShaderStageDesc> stages;
};

class Program {
public:
    Program() = default;
    explicit Program(const ProgramDesc& desc);

    GLuint id() const { return name_.id(); }
    void use() const { glUseProgram(id()); }
    const std::string& label() const { return label_; }

    // -1 for a uniform the program does not use (the driver optimised it out).
    GLint uniform(const std::string& name) const;

private:
    ProgramName name_;
    std::string label_;
    std::unordered_map<std::string, GLint> uniforms_;
};

}  // namespace donut::gl
