#include "app/cli_common.h"
#include "app/commands.h"
#include "app/mesh_writers.h"
#include "app/progress.h"
#include "engine/base/atomic_file.h"
#include "engine/base/error.h"
#include "engine/io/image.h"
#include "engine/io/normal_map.h"
#include "engine/mesh/adaptive_mesh.h"
#include "engine/mesh/mesh_curvature.h"
#include "engine/mesh/net_mesh.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/scene/bump_gradient.h"
#include "engine/scene/render_config.h"
#include "passes/evaluate_pass.h"

#include <fmt/format.h>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <memory>
#include <optional>

namespace donut::app {

namespace {

struct ExportOptions {
    CommonOptions common;
    std::string out;
    double deflection = 0.0;  // > 0: the adaptive mesh
    bool quiet = false;
    bool noMaterial = false;
    bool noBump = false;
    std::string bumpPath;  // empty: assets/bump.png
    std::string configPath;
    std::optional<double> scale;  // STL: millimetres per net unit
};

// Refuses options that the output format does not use, before any work.
void checkExportOptions(const ExportOptions& o) {
    const MeshFormat& format = meshFormatOf(o.out);
    if (o.scale && !format.scale) {
        std::string scaled;
        for (const MeshFormat& f : meshFormats())
            if (f.scale) scaled += std::string(scaled.empty() ? "" : ", ") + std::string(f.extension);
        throw Error(fmt::format("--scale is for {} (millimetres per unit); '{}' is not one of them", scaled, o.out));
    }
    if (format.exact && o.deflection > 0.0)
        throw Error(fmt::format("--deflection is for meshes; '{}' holds the exact surface, no mesh", o.out));
}

// The camera `donut render` frames the donut with at its default size.
constexpr float cameraAspect = 1280.0f / 720.0f;
GltfCamera gltfCamera(const ControlNet& net, const CameraSettings& settings) {
    const OrbitCamera camera = configuredCamera(net, settings, cameraAspect);
    return {glm::inverse(camera.view()), glm::radians(camera.fovDegrees()), cameraAspect, camera.nearPlane(),
            camera.farPlane()};
}

// What the material and maps are made from, read before any work, so that a
// bad config or bump file stops the export at once.
struct LookSources {
    RenderConfig config;
    HeightField bump;       // empty: bump off
    std::string bumpBytes;  // the bump texture's file, as read (an OBJ's map_Bump)
};

LookSources loadLookSources(const ExportOptions& o, const Logger& log) {
    LookSources sources;
    if (!meshFormatHasLook(o.out, !o.noMaterial)) return sources;
    sources.config = loadRenderConfig(resolveConfigPath(o.configPath, "render.json"), log);
    const BumpSettings& bump = sources.config.bump;
    if (o.noBump || !bump.enabled || bump.strength == 0.0f) return sources;
    sources.bump = loadBumpOrWarn(o.bumpPath, log);
    if (!sources.bump.empty() && meshFormatOf(o.out).bumpFile) sources.bumpBytes = readFile(resolveBumpPath(o.bumpPath));
    return sources;
}

// The material and maps for the formats that carry them: the seed's gold of
// config/render.json and, with the bump on, the normal map baked at its
// strength (normal_map.h).
MeshLook prepareLook(const ExportOptions& o, const LookSources& sources, const ControlNet& net, float orientation,
                     std::vector<glm::vec2> texCoords) {
    MeshLook look;
    look.objMaterial = !o.noMaterial;
    look.stlMillimetresPerUnit = o.scale.value_or(1.0);
    if (!meshFormatHasLook(o.out, look.objMaterial)) return look;
    look.texCoords = std::move(texCoords);
    look.material = sources.config.material;
    look.camera = gltfCamera(net, sources.config.camera);
    look.bumpStrength = sources.config.bump.strength;
    look.wrap = netTextureWrap(net);
    look.closed = closedSurface(net);
    if (sources.bump.empty()) return look;
    const Image normalMap = bakeNormalMap(net, bumpSlopes(sources.bump), look.bumpStrength, orientation);
    look.normalMapPng = encodePng(normalMap, "the normal map");
    look.bumpPng = sources.bumpBytes;
    return look;
}

std::string describeWritten(const WrittenMesh& written) {
    std::string text = written.files.front();
    for (std::size_t i = 1; i < written.files.size(); ++i) text += (i + 1 == written.files.size() ? " and " : ", ") + written.files[i];
    return text;
}

std::string describeSeam(const WrittenMesh& written) {
    if (written.seamRepeats == 0) return {};
    return fmt::format(", {} {}repeated along the texture seam", written.seamRepeats,
                       written.repeatsTexCoordsOnly ? "texture coordinates " : "");
}

// The adaptive mesh is evaluated on the CPU, in double (docs/adaptive.md).
int runAdaptiveExport(const ExportOptions& options, const LookSources& sources, const ControlNet& net,
                      const Logger& log) {
    AdaptiveChoice choice = chooseAdaptive(net, options.deflection);
    if (meshFormatOf(options.out).curvature) addAdaptiveCurvature(choice.tessellation, net);
    const AdaptiveTessellation& t = choice.tessellation;
    const MeshLook look =
        prepareLook(options, sources, net, t.mesh.orientation, adaptiveNetTexCoords(net, t));
    const WrittenMesh written = writeMeshFile(options.out, t.mesh, look);
    log.info(fmt::format("wrote {} ({} vertices{}, {} triangles, levels {} .. {}, sampled deviation {:.3g} <= {:.3g})",
                         describeWritten(written), written.vertices, describeSeam(written), t.triangleCount(),
                         t.levels.minLevel(), t.levels.maxLevel(), choice.deviation.worst, options.deflection));
    log.info(fmt::format("deflection {}", sampledGuarantee(options.deflection)));
    return 0;
}

struct GpuSurface {
    SurfaceSamples samples;
    std::string renderer;
};

// The context goes with its pass, before the mesh is built: llvmpipe's GPU
// memory is the process's, and Mesa returns it only then. The samples go
// before the mesh is written, which streams: at most two copies of the
// surface live at once (docs/architecture.md has the figures).
GpuSurface evaluateOnGpu(const ControlNet& net, const ExportOptions& options, const Logger& log) {
    const auto context = openHeadless(options.common, log);
    EvaluatePass pass({resolveShaderDir(options.common)});
    pass.evaluate(net, options.common.tessellation);
    GpuSurface surface{pass.readBack(), context->info().renderer};
    failOnGlProblems(*context);
    return surface;
}

// STL is for solids (printing): an open surface is written as it is, with a
// warning naming the open direction.
void warnIfNotSolid(const std::string& out, const ControlNet& net, const Logger& log) {
    if (meshFormatOf(out).extension != ".stl" || closedSurface(net)) return;
    log.warning(fmt::format("'{}' is not a closed solid: the surface is open in {}, so the STL has {} boundary "
                            "loop{} (written as it is)",
                            out, openDirections(net), expectedBoundaryLoops(net),
                            expectedBoundaryLoops(net) == 1 ? "" : "s"));
}

int runExport(const ExportOptions& options, const Logger& log) {
    checkExportOptions(options);
    const ControlNet net = loadNetOrDefault(options.common);
    if (meshFormatOf(options.out).exact) {  // STEP, IGES: the net itself, no GPU, no mesh
        log.info(fmt::format("wrote {} ({})", options.out, writeNetFile(options.out, net, options.scale.value_or(1.0))));
        return 0;
    }
    const LookSources sources = loadLookSources(options, log);
    if (options.deflection > 0.0) return runAdaptiveExport(options, sources, net, log);
    Progress progress("export", !options.quiet);
    progress.update(0.0, "evaluating");
    SurfaceMesh mesh;
    SurfaceGrid grid;
    std::string renderer;
    {
        GpuSurface surface = evaluateOnGpu(net, options, log);
        progress.update(0.1, "building the mesh");
        mesh = buildNetMesh(net, surface.samples,
                            meshFormatStoresTangents(options.out) ? MeshTangents::kept : MeshTangents::dropped);
        grid = surface.samples.grid;
        renderer = std::move(surface.renderer);
    }
    if (meshFormatOf(options.out).curvature) {
        progress.update(0.12, "curvature");
        addGridCurvature(mesh, net, grid);
    }
    const bool look = meshFormatHasLook(options.out, !options.noMaterial);
    if (look) progress.update(0.15, "baking the normal map");
    const MeshLook meshLook =
        prepareLook(options, sources, net, mesh.orientation, look ? netTexCoords(net, grid, mesh) : std::vector<glm::vec2>{});
    warnIfNotSolid(options.out, net, log);
    // Writing takes most of the time: 20% .. 100%.
    progress.update(0.2, "writing");
    const WrittenMesh written = writeMeshFile(options.out, mesh, meshLook,
                                              [&progress](double done) { progress.update(0.2 + 0.8 * done, "writing"); });
    log.info(fmt::format("wrote {} ({} vertices{}, {} quads, N = {}, evaluated on {})", describeWritten(written),
                         written.vertices, describeSeam(written), mesh.quads.size(), options.common.tessellation,
                         renderer));
    return 0;
}

}  // namespace

void addExportCommand(CLI::App& cli, CommandAction& chosen) {
    auto options = std::make_shared<ExportOptions>();
    CLI::App* command = cli.add_subcommand("export", "Evaluate the surface on the GPU and write it as a mesh");
    command
        ->add_option("--out", options->out, "Output file: " + meshFormatsHelp())
        ->required();
    addNetOption(*command, options->common);
    addDeflectionOption(*command, addTessellationOption(*command, options->common), options->deflection);
    command->add_flag("--no-material", options->noMaterial, "OBJ: positions, normals and faces only (no .mtl, no vt)");
    addBumpOptions(*command, options->bumpPath, options->noBump, "glTF / OBJ: no normal map or bump map");
    command->add_option("--config", options->configPath, "Render settings JSON: the material and bump strength "
                                                         "(default: config/render.json)");
    command->add_option("--scale", options->scale, "STL, STEP, IGES: millimetres per net unit (default 1)")
        ->check(positiveNumber("number of millimetres per unit"));
    addGlOptions(*command, options->common);
    command->add_flag("--quiet", options->quiet, "No progress line (shown only when stderr is a terminal)");
    command->callback([options, &chosen] { chosen = [options](const Logger& log) { return runExport(*options, log); }; });
}

}  // namespace donut::app
