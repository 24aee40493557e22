#include "app/cli_common.h"
#include "app/commands.h"
#include "engine/base/error.h"
#include "engine/io/image.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/scene/bump_image.h"
#include "engine/scene/orbit_camera.h"
#include "engine/scene/render_config.h"
#include "engine/surface/net_revision.h"
#include "passes/device_tuning.h"
#include "passes/offscreen_target.h"
#include "render/analysis_legend.h"
#include "render/scene_renderer.h"

#include <fmt/format.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>

namespace donut::app {

namespace {

struct RenderOptions {
    CommonOptions common;
    std::string out;
    std::string size = "1280x720";
    std::string bumpPath;  // empty: assets/bump.png
    bool noBump = false;
    std::optional<float> yaw, pitch, distance;
    bool wire = false;
    bool wireOnly = false;
    std::string shading = "phong";
    std::optional<int> samples;  // default: DrawTuning::pictureSamples
    bool exact = false;
    std::string configPath;
    std::optional<float> adaptivePixels;  // the adaptive mesh, levels from this screen tolerance
    // The analysis modes' parameters (docs/analysis.md), as typed.
    int zebraStripes = AnalysisStyle{}.zebraStripes;
    std::string zebraDirection = "vertical";
    double zebraWidth = AnalysisStyle{}.zebraWidth;
    int isophoteBands = AnalysisStyle{}.isophoteBands;
    std::string isophoteLight = "0,0,1";
    std::string pull = "0,0,1";
    std::string range;  // empty: automatic
    bool noLegend = false;
};

// "X,Y,Z": three finite numbers, not all zero; as a unit vector.
glm::vec3 parseDirection(const std::string& option, const std::string& text) {
    static const std::regex number(R"(\s*([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)\s*)");
    static const std::regex pattern(R"(^\s*([^,]+),([^,]+),([^,]+)$)");
    std::smatch m;
    glm::dvec3 v(0.0);
    bool ok = std::regex_match(text, m, pattern);
    for (int i = 0; ok && i < 3; ++i) {
        const std::string part = m[i + 1].str();
        ok = std::regex_match(part, number);
        if (ok) v[i] = std::stod(part);
    }
    if (!ok || !std::isfinite(glm::length(v)) || glm::length(v) == 0.0)
        throw Error(fmt::format("{} '{}': expected a direction X,Y,Z of finite numbers, not all 0", option, text));
    return glm::vec3(glm::normalize(v));
}

// "LO,HI": finite, LO < HI.
AnalysisRange parseRange(const std::string& text) {
    static const std::regex pattern(R"(^\s*([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)\s*,\s*([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)\s*$)");
    std::smatch m;
    if (std::regex_match(text, m, pattern)) {
        const double low = std::stod(m[1].str()), high = std::stod(m[4].str());
        if (std::isfinite(low) && std::isfinite(high) && low < high) return {low, high};
    }
    throw Error(fmt::format("--range '{}': expected LOW,HIGH, two finite numbers with LOW < HIGH", text));
}

AnalysisStyle parseAnalysis(const RenderOptions& o) {
    AnalysisStyle a;
    if (o.zebraStripes < 2 || o.zebraStripes > 512 || o.zebraStripes % 2 != 0)
        throw Error(fmt::format("--zebra-stripes {}: expected an even number from 2 to 512 (light and dark alternate around the view)",
                                o.zebraStripes));
    a.zebraStripes = o.zebraStripes;
    if (o.zebraDirection != "vertical" && o.zebraDirection != "horizontal")
        throw Error(fmt::format("--zebra-direction '{}': expected vertical or horizontal", o.zebraDirection));
    a.zebraDirection = o.zebraDirection == "vertical" ? ZebraDirection::vertical : ZebraDirection::horizontal;
    if (!(o.zebraWidth > 0.0 && o.zebraWidth < 1.0))
        throw Error(fmt::format("--zebra-width {}: expected the dark share of a stripe pair, between 0 and 1", o.zebraWidth));
    a.zebraWidth = o.zebraWidth;
    if (o.isophoteBands < 2 || o.isophoteBands > 512)
        throw Error(fmt::format("--isophote-bands {}: expected 2 to 512", o.isophoteBands));
    a.isophoteBands = o.isophoteBands;
    a.isophoteLight = parseDirection("--isophote-light", o.isophoteLight);
    a.pullDirection = parseDirection("--pull", o.pull);
    if (!o.range.empty()) a.range = parseRange(o.range);
    return a;
}

// `--adaptive PX`: the adaptive mesh (docs/adaptive.md) at the levels the
// GPU chooses for PX pixels from this camera, shaded as the grid is.
std::string drawAdaptive(SceneRenderer& scene, const ControlNet& net, const OrbitCamera& camera, int width, int height,
                         const SceneStyle& style, float pixels) {
    scene.drawAdaptive(net, nextNetRevision(), camera, width, height, style, pixels);
    const AdaptiveStats stats = scene.adaptiveStats();
    // Bounded, not sampled: the screen's levels come from the curvature bound alone (docs/adaptive.md).
    return fmt::format("adaptive at {} px, bounded: levels {} .. {}, {} triangles", pixels, stats.lowestLevel,
                       stats.highestLevel, stats.triangles);
}

void parseSize(const std::string& text, int& width, int& height) {
    static const std::regex pattern(R"(^(\d{1,5})x(\d{1,5})$)");
    std::smatch m;
    if (!std::regex_match(text, m, pattern))
        throw Error(fmt::format("--size '{}': expected WIDTHxHEIGHT, e.g. 1280x720", text));
    width = std::stoi(m[1].str());
    height = std::stoi(m[2].str());
}

SurfaceShading parseShading(const std::string& name) {
    if (const auto mode = shadingNamed(name)) return *mode;
    throw Error(fmt::format("--shading '{}': expected {}", name, chosenShadingNames()));
}

int runRender(const RenderOptions& o, const Logger& log) {
    if (std::filesystem::path(o.out).extension() != ".png")
        throw Error(fmt::format("--out '{}': the image must be a .png file", o.out));
    int width = 0, height = 0;
    parseSize(o.size, width, height);
    const SurfaceShading shading = parseShading(o.shading);
    const AnalysisStyle analysis = parseAnalysis(o);
    if (o.adaptivePixels && analysisMode(shading))
        throw Error(fmt::format("--shading {} draws the uniform grid: leave out --adaptive", o.shading));
    const ControlNet net = loadNetOrDefault(o.common);
    const RenderConfig config = loadRenderConfig(resolveConfigPath(o.configPath, "render.json"), log);
    const HeightField bump = o.noBump ? HeightField{} : loadBumpOrWarn(o.bumpPath, log);

    const auto context = openHeadless(o.common, log);
    const DrawTuning device = drawTuning();
    const int samples = o.samples.value_or(device.pictureSamples);
    SceneRenderer scene({resolveShaderDir(o.common), &bump, device.drawEdgePixels});
    OffscreenTarget target({"render", width, height, samples});
    // The adaptive draw evaluates its own.
    if (!o.adaptivePixels) scene.evaluate(net, o.common.tessellation, nextNetRevision());

    const float aspect = float(width) / float(height);
    CameraSettings view = config.camera;
    view.yawDegrees = o.yaw.value_or(view.yawDegrees);
    view.pitchDegrees = o.pitch.value_or(view.pitchDegrees);
    OrbitCamera camera = configuredCamera(net, view, aspect);
    if (o.distance) {
        // The camera keeps between 0.05 and 50 scene radii away: say so rather than draw another distance.
        if (*o.distance < camera.minDistance() || *o.distance > camera.maxDistance())
            throw Error(fmt::format("--distance {}: out of range for this net ({:.3g} .. {:.3g}, 0.05 to 50 times its radius)",
                                    *o.distance, camera.minDistance(), camera.maxDistance()));
        camera.setDistance(*o.distance);
    }

    SceneStyle style;
    style.light = config.light;
    style.material = config.material;
    style.shading = shading;
    style.bump = config.bump.enabled && !bump.empty() && !analysisMode(shading);  // analysis judges the surface itself
    style.bumpStrength = config.bump.strength;
    style.fill = !o.wireOnly;
    style.wireframe = o.wire || o.wireOnly;
    style.exact = o.exact;
    style.analysis = analysis;

    target.bind();
    clearFrame(config.background);
    const std::string drawn = o.adaptivePixels ? drawAdaptive(scene, net, camera, width, height, style, *o.adaptivePixels)
                                               : describeDrawLevel(scene.draw(net, camera, width, height, style));
    Image image = target.read();
    failOnGlProblems(*context);
    if (const auto range = scene.lastAnalysisRange(); range && !o.noLegend) drawAnalysisLegend(image, shading, *range);
    writePng(o.out, image);
    log.info(fmt::format("wrote {} ({} x {}, {}, {}, {} samples per pixel, on {})", o.out, width, height, drawn,
                         style.bump ? "bump on" : "bump off", samples, context->info().renderer));
    return 0;
}

}  // namespace

void addRenderCommand(CLI::App& cli, CommandAction& chosen) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* command = cli.add_subcommand("render", "Render the donut headless (EGL) to a PNG");
    command->add_option("--out", o->out, "Output PNG")->required();
    command->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    addNetOption(*command, o->common);
    CLI::Option* tessellation = addTessellationOption(*command, o->common);
    addBumpOptions(*command, o->bumpPath, o->noBump, "Render without bump mapping");
    command->add_option("--yaw", o->yaw, "Camera yaw in degrees about +z (default from config/render.json)")
        ->check(finiteNumber("degrees"));
    command->add_option("--pitch", o->pitch, "Camera pitch in degrees above the ring's plane")
        ->check(numberWithin("degrees", -OrbitCamera::maxPitchDegrees, OrbitCamera::maxPitchDegrees));
    command->add_option("--distance", o->distance, "Camera distance to the donut's centre (default: frame it)")
        ->check(positiveNumber("distance"));
    command->add_flag("--wire", o->wire, "Draw the tessellation's lines over the surface");
    command->add_flag("--wire-only", o->wireOnly, "Draw only the tessellation's lines");
    command->add_option("--shading", o->shading, chosenShadingNames())->capture_default_str();
    command->add_option("--samples", o->samples, "Multisampling: samples per pixel (1 = off; default 4)");
    command->add_flag("--exact", o->exact,
                      "Draw every evaluated vertex (by default triangles finer than the device's pixel target are merged)");
    command->add_option("--config", o->configPath, "Render settings JSON (default: config/render.json)");
    command
        ->add_option("--adaptive", o->adaptivePixels,
                     "Draw the adaptive mesh, per-patch levels keeping it within PX pixels of the surface (e.g. 0.5)")
        ->check(positiveNumber("number of pixels"))
        ->excludes(tessellation);
    command->add_option("--zebra-stripes", o->zebraStripes, "zebra: stripes around the view, light and dark (even)")
        ->capture_default_str();
    command->add_option("--zebra-direction", o->zebraDirection, "zebra: stripes vertical or horizontal in the view")
        ->capture_default_str();
    command->add_option("--zebra-width", o->zebraWidth, "zebra: the dark share of each stripe pair (0 .. 1)")
        ->capture_default_str();
    command->add_option("--isophote-bands", o->isophoteBands, "isophotes: bands of n.l over -1 .. 1")->capture_default_str();
    command->add_option("--isophote-light", o->isophoteLight, "isophotes: direction toward the light X,Y,Z in the view (x right, y up, z to the eye)")
        ->capture_default_str();
    command->add_option("--pull", o->pull, "draft: the pull direction X,Y,Z in the net's space")->capture_default_str();
    command->add_option("--range", o->range,
                        "gaussian, mean, min_curvature, max_curvature (1/L^2, 1/L) and draft (degrees): the colour map's LOW,HIGH "
                        "(default: from the surface, symmetric about 0; draft -90,90)");
    command->add_flag("--no-legend", o->noLegend, "Leave out the colour legend of the colour-mapped analysis modes");
    addGlOptions(*command, o->common);
    command->callback([o, &chosen] { chosen = [o](const Logger& log) { return runRender(*o, log); }; });
}

}  // namespace donut::app
