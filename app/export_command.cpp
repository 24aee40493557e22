#include "app/cli_common.h"
#include "app/commands.h"
#include "app/mesh_writers.h"
#include "engine/adaptive_mesh.h"
#include "engine/progress.h"
#include "engine/surface_mesh.h"
#include "passes/evaluate_pass.h"

#include <fmt/format.h>

#include <memory>

namespace donut::app {

namespace {

struct ExportOptions {
    CommonOptions common;
    std::string out;
    double deflection = 0.0;  // > 0: the adaptive mesh
    bool quiet = false;
};

// The adaptive mesh is evaluated on the CPU, in double (docs/adaptive.md).
int runAdaptiveExport(const ExportOptions& options, const ControlNet& net, const Logger& log) {
    const AdaptiveChoice choice = chooseAdaptive(net, options.deflection);
    const AdaptiveTessellation& t = choice.tessellation;
    writeMeshFile(options.out, t.mesh);
    log.info(fmt::format("wrote {} ({} vertices, {} triangles, levels {} .. {}, sampled deviation {:.3g} <= {:.3g})",
                         options.out, t.mesh.positions.size(), t.triangleCount(), t.levels.minLevel(),
                         t.levels.maxLevel(), choice.deviation.worst, options.deflection));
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

int runExport(const ExportOptions& options, const Logger& log) {
    checkMeshFormat(options.out);
    const ControlNet net = loadNetOrDefault(options.common);
    if (options.deflection > 0.0) return runAdaptiveExport(options, net, log);
    Progress progress("export", !options.quiet);
    progress.update(0.0, "evaluating");
    SurfaceMesh mesh;
    std::string renderer;
    {
        GpuSurface surface = evaluateOnGpu(net, options, log);
        progress.update(0.1, "building the mesh");
        mesh = buildSurfaceMesh(surface.samples,
                                meshFormatStoresTangents(options.out) ? MeshTangents::kept : MeshTangents::dropped);
        renderer = std::move(surface.renderer);
    }
    // Writing takes most of the time: 20% .. 100%.
    progress.update(0.2, "writing");
    writeMeshFile(options.out, mesh, [&progress](double written) { progress.update(0.2 + 0.8 * written, "writing"); });
    log.info(fmt::format("wrote {} ({} vertices, {} quads, N = {}, evaluated on {})", options.out,
                         mesh.positions.size(), mesh.quads.size(), options.common.tessellation, renderer));
    return 0;
}

}  // namespace

void addExportCommand(CLI::App& cli, CommandAction& chosen) {
    auto options = std::make_shared<ExportOptions>();
    CLI::App* command = cli.add_subcommand("export", "Evaluate the surface on the GPU and write it as a mesh");
    command->add_option("--out", options->out, "Output file: .obj or .ply (binary; plus .vtp with VTK)")->required();
    addNetOption(*command, options->common);
    addDeflectionOption(*command, addTessellationOption(*command, options->common), options->deflection);
    addGlOptions(*command, options->common);
    command->add_flag("--quiet", options->quiet, "No progress line (shown only when stderr is a terminal)");
    command->callback([options, &chosen] { chosen = [options](const Logger& log) { return runExport(*options, log); }; });
}

}  // namespace donut::app
