#include "engine/error.h"
#include "gl_fixture.h"
#include "passes/gl/program.h"
#include "passes/gl/shader_source.h"
#include "support/scratch_dir.h"

#include <fstream>

using namespace donut;

namespace {

void writeText(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST_CASE("shaders: includes are inlined with true line numbers", "[shaders]") {
    auto dir = test::scratchDir("shader_include");
    writeText(dir / "common.glsl", "float one() { return 1.0; }\nfloat two() { return 2.0; }\n");
    writeText(dir / "main.comp", "#version 430 core\n#include \"common.glsl\"\nvoid main() {}\n");
    const auto source = gl::loadShaderSource(dir.string(), "main.comp");
    CHECK(source.fileNames == std::vector<std::string>{"main.comp", "common.glsl"});
    CHECK(source.describeLog("1:2(7): error: bad thing") == "common.glsl:2: error: bad thing");
    CHECK(source.describeLog("0(3) : error C0000: nvidia style") == "main.comp:3: error C0000: nvidia style");
    CHECK_THROWS_WITH(gl::loadShaderSource(dir.string(), "missing.comp"), Catch::Contains("cannot read") && Catch::Contains("missing.comp"));
}

TEST_CASE("shaders: a compile error names the file, the line and the driver's message", "[shaders]") {
    test::headlessContext();
    auto dir = test::scratchDir("shader_error");
    writeText(dir / "lib.glsl", "float ok() { return 1.0; }\nfloat broken() { return undefinedThing; }\n");
    writeText(dir / "bad.comp",
              "#version 430 core\nlayout(local_size_x = 1) in;\n#include \"lib.glsl\"\nvoid main() {\n  ok();\n}\n");
    try {
        gl::Program program({"broken", dir.string(), {{GL_COMPUTE_SHADER, "bad.comp", ""}}});
        FAIL("a broken shader must not give a program");
    } catch (const Error& e) {
        const std::string message = e.what();
        INFO(message);
        CHECK_THAT(message, Catch::Contains("bad.comp failed to compile"));
        CHECK_THAT(message, Catch::Contains("lib.glsl:2:") && Catch::Contains("undefinedThing"));
    }
    // Errors in the main file map to its own lines too.
    writeText(dir / "bad2.comp", "#version 430 core\nlayout(local_size_x = 1) in;\nvoid main() {\n  int x = ;\n}\n");
    CHECK_THROWS_WITH(gl::Program({"broken2", dir.string(), {{GL_COMPUTE_SHADER, "bad2.comp", ""}}}),
                      Catch::Contains("bad2.comp:4:"));
    glGetError();
}

TEST_CASE("shaders: every project shader compiles", "[shaders]") {
    test::GlErrorGuard guard;
    CHECK_NOTHROW(gl::Program({"evaluate", test::shaderDir(), {{GL_COMPUTE_SHADER, "evaluate.comp", ""}}}));
}
