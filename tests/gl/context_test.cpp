#include "engine/error.h"
#include "gl_fixture.h"
#include "passes/gl/buffer.h"

#include <EGL/egl.h>

#include <cstdlib>
#include <string>

using namespace donut;

TEST_CASE("context: headless EGL gives OpenGL 4.3 core or newer", "[context]") {
    const GlInfo& info = test::headlessContext().info();
    INFO(info.version << " on " << info.renderer << " via " << info.platform);
    CHECK((info.major > 4 || (info.major == 4 && info.minor >= 3)));
    CHECK(info.platform.rfind("EGL", 0) == 0);
    CHECK(!info.renderer.empty());
}

TEST_CASE("context: a context below 4.3 is refused naming version and renderer", "[context]") {
    const std::string problem = checkGlRequirements(3, 3, "3.3 (Core Profile) Mesa 22.3.6", "llvmpipe (LLVM 15.0.6, 256 bits)");
    CHECK_THAT(problem, Catch::Contains("OpenGL 4.3") && Catch::Contains("OpenGL 3.3") &&
                            Catch::Contains("llvmpipe (LLVM 15.0.6, 256 bits)"));
    CHECK(checkGlRequirements(4, 3, "4.3", "x").empty());
    CHECK(checkGlRequirements(4, 6, "4.6", "x").empty());
}

TEST_CASE("context: GL errors reach the log through KHR_debug", "[context]") {
    test::headlessContext();
    const int before = test::headlessContext().debugErrorCount();
    const auto lines = test::glLog().lines.size();
    glBindBuffer(GL_ARRAY_BUFFER, 987654);  // not a buffer name: GL_INVALID_OPERATION
    CHECK(test::headlessContext().debugErrorCount() == before + 1);
    REQUIRE(test::glLog().lines.size() == lines + 1);
    CHECK_THAT(test::glLog().lines.back(), Catch::StartsWith("error: GL error (api"));
    glGetError();
    // What --gl-debug turns into a failing exit, and what GlErrorGuard counts.
    CHECK_THAT(describeDebugProblems(test::headlessContext()),
               Catch::Contains("--gl-debug: the driver reported") && Catch::Contains("GL error"));
}

TEST_CASE("context: a KHR_debug warning is counted apart from errors, notifications are not", "[context]") {
    test::headlessContext();
    const int errors = test::headlessContext().debugErrorCount();
    const int warnings = test::headlessContext().debugWarningCount();
    const auto insert = [](GLenum type, GLenum severity) {
        const char text[] = "donut test message";
        glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, type, 2, severity, GLsizei(sizeof(text) - 1), text);
    };
    insert(GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR, GL_DEBUG_SEVERITY_MEDIUM);
    insert(GL_DEBUG_TYPE_PERFORMANCE, GL_DEBUG_SEVERITY_LOW);
    insert(GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_NOTIFICATION);
    insert(GL_DEBUG_TYPE_MARKER, GL_DEBUG_SEVERITY_LOW);
    CHECK(test::headlessContext().debugWarningCount() == warnings + 2);
    CHECK(test::headlessContext().debugErrorCount() == errors);
}

TEST_CASE("context: the tests' context has robust buffer access where the driver offers it", "[context]") {
    const GlInfo& info = test::headlessContext().info();
    INFO(info.renderer);
    const char* extensions = eglQueryString(eglGetCurrentDisplay(), EGL_EXTENSIONS);
    const bool offered = extensions && std::string(extensions).find("EGL_EXT_create_context_robustness") != std::string::npos;
    CHECK(info.robustAccess == offered);
    // Both drivers that scripts/test runs on offer it (Mesa llvmpipe and zink).
    if (info.renderer.find("llvmpipe") != std::string::npos) CHECK(info.robustAccess);
}

TEST_CASE("buffers: move-only ownership, contents round trip", "[context]") {
    test::GlErrorGuard guard;
    const std::vector<float> data = {1.0f, 2.0f, 3.0f, 4.0f};
    gl::Buffer a({"test buffer", data.size() * sizeof(float), data.data(), GL_STATIC_DRAW});
    const GLuint id = a.id();
    gl::Buffer b = std::move(a);
    CHECK(b.id() == id);
    CHECK(a.id() == 0);  // NOLINT: moved-from is empty by contract
    CHECK(b.read<float>() == data);
    const float replacement[2] = {9.0f, 8.0f};
    b.update(sizeof(float), sizeof(replacement), replacement);
    CHECK(b.read<float>() == std::vector<float>{1.0f, 9.0f, 8.0f, 4.0f});
    CHECK_THROWS_WITH(b.update(12, 8, replacement), Catch::Contains("overruns"));
    b = gl::Buffer();
    CHECK(glIsBuffer(id) == GL_FALSE);
}

TEST_CASE("context: an unknown DONUT_EGL_PLATFORM is refused naming the value and the choices", "[context]") {
    ::setenv("DONUT_EGL_PLATFORM", "wayland", 1);
    const Logger log;
    std::string message;
    try {
        createHeadlessContext(ContextDesc{}, log);
    } catch (const Error& e) {
        message = e.what();
    }
    ::unsetenv("DONUT_EGL_PLATFORM");
    CHECK(message.find("DONUT_EGL_PLATFORM is 'wayland'") != std::string::npos);
    CHECK(message.find("surfaceless or device") != std::string::npos);
}
