#pragma once
// Options and set-up shared by the command-line commands.
#include "engine/base/log.h"
#include "engine/scene/bump_image.h"
#include "engine/scene/camera_framing.h"
#include "engine/scene/orbit_camera.h"
#include "engine/scene/render_config.h"
#include "engine/surface/control_net.h"
#include "engine/surface/tessellation_limits.h"
#include "passes/context/gl_context.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace donut::app {

struct CommonOptions {
    std::string netPath;  // empty: the seed's default donut
    int tessellation = defaultTessellationLevel;
    bool glDebug = false;
    std::string shaderDir;  // empty: $DONUT_SHADER_DIR, else the installed shaders (app/data_dirs.h)
};

void addNetOption(CLI::App& command, CommonOptions& options);
CLI::Option* addTessellationOption(CLI::App& command, CommonOptions& options);
// Refuses what is not a finite number above 0: "must be a positive <what>, not -1".
CLI::Validator positiveNumber(const std::string& what);
// Refuses what is not a finite number within [low, high]: "must be <what> from -89 to 89, not 95";
// without bounds, what is not a finite number: "must be a finite number of <what>, not nan".
CLI::Validator numberWithin(const std::string& what, double low, double high);
CLI::Validator finiteNumber(const std::string& what);
// --deflection D (object-space units), the adaptive mesh instead of a uniform --tess.
void addDeflectionOption(CLI::App& command, CLI::Option* tessellation, double& deflection);
void addGlOptions(CLI::App& command, CommonOptions& options);

// The --net preset or file, else the seed's donut; any kind of net (each
// consumer refuses a kind it cannot evaluate yet, naming itself).
ControlNet loadNetOrDefault(const CommonOptions& options);
std::string resolveShaderDir(const CommonOptions& options);
// An explicit path, else $DONUT_CONFIG_DIR/name, else the installed config/name.
std::string resolveConfigPath(const std::string& explicitPath, const std::string& name);
// The bump texture (default: the installed assets/bump.png, $DONUT_ASSET_DIR overrides); a file that cannot be used is
// reported as a warning and gives an empty field: the donut is drawn without bump.
HeightField loadBumpOrWarn(const std::string& explicitPath, const Logger& log);
// --bump PATH (the texture loadBumpOrWarn reads) and --no-bump (`what` says
// what it leaves out).
void addBumpOptions(CLI::App& command, std::string& bumpPath, bool& noBump, const std::string& what);
// The file loadBumpOrWarn reads.
std::string resolveBumpPath(const std::string& explicitPath);
std::unique_ptr<GlContext> openHeadless(const CommonOptions& options, const Logger& log);
// With --gl-debug: throws donut::Error when the driver reported any GL error
// or KHR_debug error or warning (called before a command writes its output,
// so such a run fails and writes nothing).
void failOnGlProblems(const GlContext& context);

}  // namespace donut::app
