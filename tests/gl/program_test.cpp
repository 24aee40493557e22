#include "engine/error.h"
#include "gl_fixture.h"
#include "passes/gl/program.h"
#include "passes/gl/shader_source.h"
#include "support/scratch_dir.h"

#include <filesystem>
#include <fstream>
#include <set>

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

TEST_CASE("shaders: every shader in shaders/ compiles and links, in each way a pass builds it", "[shaders]") {
    test::GlErrorGuard guard;
    test::headlessContext();
    const std::string group = "#define ADAPTIVE_GROUP_SIZE 8";
    // Each program as its pass or benchmark builds it (the defines they pass).
    const std::vector<gl::ProgramDesc> programs = {
        {"evaluate", "", {{GL_COMPUTE_SHADER, "evaluate.comp", "#define EVALUATE_ROW_GROUP_SIZE 8\n#define CONTROL_POINT_CAPACITY 4096\n#define EVALUATE_RUN_CAPACITY 2048"}}},
        {"adaptive curvature", "", {{GL_COMPUTE_SHADER, "adaptive_curvature.comp", group}}},
        {"adaptive levels", "", {{GL_COMPUTE_SHADER, "adaptive_levels.comp", group}}},
        {"adaptive edges", "", {{GL_COMPUTE_SHADER, "adaptive_edges.comp", group}}},
        {"adaptive scan", "", {{GL_COMPUTE_SHADER, "adaptive_scan.comp", group}}},
        {"adaptive scan, llvmpipe's", "", {{GL_COMPUTE_SHADER, "adaptive_scan.comp", "#define ADAPTIVE_SCAN_GROUP_SIZE 128\n" + group}}},
        {"adaptive evaluate", "", {{GL_COMPUTE_SHADER, "adaptive_evaluate.comp", group}}},
        {"adaptive index", "", {{GL_COMPUTE_SHADER, "adaptive_index.comp", group}}},
        // SurfacePass's programs: each mode (SURFACE_MODE 0 .. 3), on the grid and on the adaptive mesh.
        {"surface", "", {{GL_VERTEX_SHADER, "surface.vert", ""}, {GL_FRAGMENT_SHADER, "surface.frag", "#define SURFACE_MODE 0"}}},
        {"surface normals", "", {{GL_VERTEX_SHADER, "surface.vert", ""}, {GL_FRAGMENT_SHADER, "surface.frag", "#define SURFACE_MODE 1"}}},
        {"surface patch id", "", {{GL_VERTEX_SHADER, "surface.vert", ""}, {GL_FRAGMENT_SHADER, "surface.frag", "#define SURFACE_MODE 2"}}},
        {"surface wire", "", {{GL_VERTEX_SHADER, "surface.vert", ""}, {GL_FRAGMENT_SHADER, "surface.frag", "#define SURFACE_MODE 3"}}},
        {"adaptive surface", "",
         {{GL_VERTEX_SHADER, "adaptive_surface.vert", ""}, {GL_FRAGMENT_SHADER, "surface.frag", "#define SURFACE_MODE 0\n#define ADAPTIVE_MESH"}}},
        {"adaptive surface patch id", "",
         {{GL_VERTEX_SHADER, "adaptive_surface.vert", ""}, {GL_FRAGMENT_SHADER, "surface.frag", "#define SURFACE_MODE 2\n#define ADAPTIVE_MESH"}}},
        {"adaptive surface wire", "",
         {{GL_VERTEX_SHADER, "adaptive_surface.vert", ""}, {GL_FRAGMENT_SHADER, "surface.frag", "#define SURFACE_MODE 3\n#define ADAPTIVE_MESH"}}},
        {"overlay lines", "", {{GL_VERTEX_SHADER, "overlay.vert", ""}, {GL_FRAGMENT_SHADER, "overlay.frag", ""}}},
        {"overlay points", "",
         {{GL_VERTEX_SHADER, "overlay.vert", "#define OVERLAY_POINTS"}, {GL_FRAGMENT_SHADER, "overlay.frag", "#define OVERLAY_POINTS"}}},
        {"layer", "", {{GL_VERTEX_SHADER, "layer_composite.vert", ""}, {GL_FRAGMENT_SHADER, "layer_composite.frag", ""}}},
        {"naive kernel", "", {{GL_COMPUTE_SHADER, "evaluate_naive.comp", ""}}},
        {"rows ssbo kernel", "", {{GL_COMPUTE_SHADER, "evaluate_rows_ssbo.comp", ""}}},
        {"store roof", "", {{GL_COMPUTE_SHADER, "evaluate_store_roof.comp", ""}}},
        {"store roof, rows", "",
         {{GL_COMPUTE_SHADER, "evaluate_store_roof.comp", "#define ROOF_ROWS_PER_WORKGROUP 1\n#define ROOF_GROUP_SIZE 8"}}},
        {"seed vertex shader", "", {{GL_VERTEX_SHADER, "evaluate_seed.vert", "#define CONTROL_POINT_CAPACITY 1024"}}},
    };
    std::set<std::string> covered;
    for (gl::ProgramDesc desc : programs) {
        INFO(desc.label);
        desc.shaderDir = test::shaderDir();
        CHECK_NOTHROW(gl::Program(desc));
        for (const auto& stage : desc.stages) covered.insert(stage.file);
    }
    // A new shader file must be added above, so that no build ships one that does not compile.
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::shaderDir())) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".comp" && ext != ".vert" && ext != ".frag") continue;
        ++files;
        INFO(entry.path().filename().string() << " is compiled by no program of this test");
        CHECK(covered.count(entry.path().filename().string()) == 1);
    }
    CHECK(files == int(covered.size()));
}
