#include "app/cli_common.h"

#include "app/data_dirs.h"
#include "engine/base/error.h"
#include "engine/io/bump_file.h"
#include "engine/io/net_file.h"
#include "engine/surface/net_presets.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>

namespace donut::app {

void addNetOption(CLI::App& command, CommonOptions& options) {
    command.add_option("--net", options.netPath,
                       fmt::format("Control net: a JSON, STEP or IGES file, or a preset: {} (default: donut, the seed's 4 x 4 net; a "
                                   "file named like a preset is given as ./NAME)",
                                   presetNames()));
}

CLI::Option* addTessellationOption(CLI::App& command, CommonOptions& options) {
    return command.add_option("--tess", options.tessellation, "Tessellation level N: vertices per patch edge (2 .. GPU maximum)")
        ->capture_default_str();
}

namespace {

// A finite number that `accepts` takes; else "must be <mustBe>, not <text>".
CLI::Validator finiteNumberWhere(std::function<bool(double)> accepts, const std::string& mustBe, const std::string& name) {
    return CLI::Validator(
        [accepts = std::move(accepts), mustBe](const std::string& text) -> std::string {
            double value = 0.0;
            const bool parsed = CLI::detail::lexical_cast(text, value);
            return parsed && std::isfinite(value) && accepts(value) ? "" : "must be " + mustBe + ", not " + text;
        },
        name);
}

}  // namespace

CLI::Validator positiveNumber(const std::string& what) {
    return finiteNumberWhere([](double v) { return v > 0.0; }, "a positive " + what, "> 0");
}

CLI::Validator numberWithin(const std::string& what, double low, double high) {
    return finiteNumberWhere([low, high](double v) { return v >= low && v <= high; },
                             fmt::format("{} from {} to {}", what, low, high), fmt::format("{} .. {}", low, high));
}

CLI::Validator finiteNumber(const std::string& what) {
    return finiteNumberWhere([](double) { return true; }, "a finite number of " + what, "finite");
}

void addDeflectionOption(CLI::App& command, CLI::Option* tessellation, double& deflection) {
    command
        .add_option("--deflection", deflection,
                    "Adaptive tessellation: per-patch levels keeping every point of the mesh within this distance of "
                    "the surface (object-space units)")
        ->check(positiveNumber("distance"))
        ->excludes(tessellation);
}

void addGlOptions(CLI::App& command, CommonOptions& options) {
    // DONUT_GL_DEBUG=1 turns it on as well: every test that starts donut sets it (tests/CMakeLists.txt).
    command.add_flag("--gl-debug", options.glDebug, "Log every KHR_debug message and GL error, and fail on any error or warning")
        ->envname("DONUT_GL_DEBUG");
    command.add_option("--shader-dir", options.shaderDir, "Directory of the GLSL shaders");
}

ControlNet loadNetOrDefault(const CommonOptions& options) {
    if (options.netPath.empty()) return ControlNet::defaultDonut();
    std::optional<ControlNet> preset = presetNet(options.netPath);
    std::error_code error;
    if (!preset && !std::filesystem::exists(options.netPath, error))
        throw Error(fmt::format("--net '{}': no such file, and no preset of that name ({})", options.netPath,
                                presetNames()));
    return preset ? std::move(*preset) : loadNet(options.netPath);
}

std::string resolveShaderDir(const CommonOptions& options) {
    if (!options.shaderDir.empty()) return options.shaderDir;
    return findDataDir("shaders", "DONUT_SHADER_DIR").string();
}

std::string resolveConfigPath(const std::string& explicitPath, const std::string& name) {
    if (!explicitPath.empty()) return explicitPath;
    return (findDataDir("config", "DONUT_CONFIG_DIR") / name).string();
}

void addBumpOptions(CLI::App& command, std::string& bumpPath, bool& noBump, const std::string& what) {
    command.add_option("--bump", bumpPath, "Bump texture PNG, 1024 x 512 (default: assets/bump.png)");
    command.add_flag("--no-bump", noBump, what);
}

std::string resolveBumpPath(const std::string& explicitPath) {
    return explicitPath.empty() ? (findDataDir("assets", "DONUT_ASSET_DIR") / "bump.png").string() : explicitPath;
}

HeightField loadBumpOrWarn(const std::string& explicitPath, const Logger& log) {
    try {
        return loadBumpImage(resolveBumpPath(explicitPath));
    } catch (const Error& e) {
        log.warning(fmt::format("{}; drawing without bump mapping", e.what()));
        return {};
    }
}

std::unique_ptr<GlContext> openHeadless(const CommonOptions& options, const Logger& log) {
    ContextDesc desc;
    desc.debug = options.glDebug;
    return createHeadlessContext(desc, log);
}

void failOnGlProblems(const GlContext& context) {
    if (const std::string problems = describeDebugProblems(context); !problems.empty()) throw Error(problems);
}

}  // namespace donut::app
