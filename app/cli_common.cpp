#include "app/cli_common.h"

#include "engine/data_dirs.h"
#include "engine/error.h"
#include "engine/net_file.h"

#include <fmt/format.h>

namespace donut::app {

void addNetOption(CLI::App& command, CommonOptions& options) {
    command.add_option("--net", options.netPath, "Control net JSON file (default: the seed's 4 x 4 donut)");
}

void addTessellationOption(CLI::App& command, CommonOptions& options) {
    command.add_option("--tess", options.tessellation, "Tessellation level N: vertices per patch edge (2 .. GPU maximum)")
        ->capture_default_str();
}

void addGlOptions(CLI::App& command, CommonOptions& options) {
    command.add_flag("--gl-debug", options.glDebug, "Log every KHR_debug message and GL error");
    command.add_option("--shader-dir", options.shaderDir, "Directory of the GLSL shaders");
}

ControlNet loadNetOrDefault(const CommonOptions& options) {
    return options.netPath.empty() ? ControlNet::defaultDonut() : loadNet(options.netPath);
}

std::string resolveShaderDir(const CommonOptions& options) {
    if (!options.shaderDir.empty()) return options.shaderDir;
    return findDataDir("shaders", "DONUT_SHADER_DIR").string();
}

std::string resolveConfigPath(const std::string& explicitPath, const std::string& name) {
    if (!explicitPath.empty()) return explicitPath;
    return (findDataDir("config", "DONUT_CONFIG_DIR") / name).string();
}

HeightField loadBumpOrWarn(const std::string& explicitPath, const Logger& log) {
    try {
        return loadBumpImage(explicitPath.empty() ? (findDataDir("assets", "DONUT_ASSET_DIR") / "bump.png").string()
                                                  : explicitPath);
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

}  // namespace donut::app
