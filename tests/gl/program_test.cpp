#include "engine/base/error.h"
#include "passes/adaptive_pass.h"
#include "passes/analysis_pass.h"
#include "passes/cached_layer.h"
#include "passes/device_tuning.h"
#include "passes/evaluate_pass.h"
#include "passes/gl/program.h"
#include "passes/gl/shader_source.h"
#include "passes/overlay_pass.h"
#include "passes/surface_pass.h"
#include "tests/gl/gl_fixture.h"
#include "tests/support/scratch_dir.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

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
    const std::string dir = test::shaderDir();
    // Each program as its pass builds it, from the pass's own list (a new mode in
    // shaders/shading_modes.h or a new kernel is compiled here with no edit): the
    // surface's every mode on both meshes, linked on first use in the pass, so a
    // mode no test draws is still compiled; the adaptive kernels with llvmpipe's
    // tuning and a GPU's (their scan sizes differ), and the device's.
    std::vector<gl::ProgramDesc> programs = SurfacePass::programDescs(dir);
    programs.push_back(EvaluatePass::programDesc({dir}));
    programs.push_back(EvaluatePass::nurbsProgramDesc({dir}));
    programs.push_back(AnalysisPass::programDesc(dir));
    for (const AdaptiveTuning& tuning :
         {adaptiveTuning(), adaptiveTuningFor("Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)"),
          adaptiveTuningFor("NVIDIA Corporation", "NVIDIA H100")})
        for (const gl::ProgramDesc& p : AdaptivePass::programDescs({dir}, tuning)) programs.push_back(p);
    for (const gl::ProgramDesc& p : OverlayPass::programDescs({dir})) programs.push_back(p);
    programs.push_back(CachedLayer::programDesc({"layer", dir}));
    // The benchmarks' kernels (benchmarks/: built and checked for agreement by
    // donut-bench's tests too), as they build them.
    for (gl::ProgramDesc p : std::vector<gl::ProgramDesc>{
             {"naive kernel", "", {{GL_COMPUTE_SHADER, "evaluate_naive.comp", ""}}},
             {"rows ssbo kernel", "", {{GL_COMPUTE_SHADER, "evaluate_rows_ssbo.comp", ""}}},
             {"store roof", "", {{GL_COMPUTE_SHADER, "evaluate_store_roof.comp", ""}}},
             {"store roof, rows", "",
              {{GL_COMPUTE_SHADER, "evaluate_store_roof.comp", "#define ROOF_ROWS_PER_WORKGROUP 1\n#define ROOF_GROUP_SIZE 8"}}},
             {"seed vertex shader", "", {{GL_VERTEX_SHADER, "evaluate_seed.vert", "#define CONTROL_POINT_CAPACITY 1024"}}},
         }) {
        p.shaderDir = dir;
        programs.push_back(p);
    }
    CHECK(programs.size() >= 2 * SURFACE_MODE_COUNT + 1 + 3 * 6 + 2 + 1 + 5);
    std::set<std::string> covered;
    for (const gl::ProgramDesc& desc : programs) {
        INFO(desc.label);
        CHECK_NOTHROW(gl::Program(desc));
        for (const auto& stage : desc.stages) covered.insert(stage.file);
    }
    // A new shader file must be built by a pass above (or listed with the benchmarks'), so that no
    // build ships one that does not compile.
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
