// The GPU adaptive pass (passes/adaptive_pass.h) on nets of every kind
// (issue 36 item 5): at the engine's levels its vertex and triangle counts,
// level range, triangles and texture coordinates are the engine's plan
// (engine/adaptive/adaptive_topology.h, engine/mesh/adaptive_mesh.h), its
// positions within float rounding of the engine's double tessellation and of
// the independent reference (reference/nurbs_reference.h); the mesh's edges,
// counted here from its triangles, close up except on the boundary the
// closures give (no crack, no face joining an open direction's ends); and
// the levels it chooses for the screen keep the exact surface within the
// pixel tolerance; drawn, it is shaded as the grid is, bump included where the patches take uneven shares
// of the knot domain.
#include "engine/base/worst_error.h"
#include "engine/adaptive/adaptive_screen.h"
#include "engine/io/bump_file.h"
#include "engine/mesh/adaptive_mesh.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/scene/orbit_camera.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/net_revision.h"
#include "passes/adaptive_pass.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/gl/gl_fixture.h"
#include "tests/gl/image_compare.h"
#include "tests/gl/render_scene.h"
#include "tests/reference/nurbs_grid_check.h"
#include "tests/reference/nurbs_test_support.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/screen_deviation.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>

using namespace donut;

namespace {

// A random net of this kind welded in u, with at least two patch rows (with one, the engine's plan
// joins the patch's u = 0 and u = 1 sides, the same vertices: not judged here).
ControlNet weldedNet(NurbsKind kind, unsigned seed) {
    while (randomNurbsNet(kind, seed).patchRows() < 2) ++seed;
    return test::weldRows(randomNurbsNet(kind, seed));
}

// The presets, two random nets of each of the 16 kinds, and welded ones (a closed and a tube).
std::vector<ControlNet> nets() {
    std::vector<ControlNet> all = test::netsOfEveryKind();
    all.push_back(weldedNet({Closure::clamped, Closure::periodic, false, true}, 71));
    all.push_back(weldedNet({Closure::clamped, Closure::clamped, true, false}, 72));
    return all;
}

// For the screen (its judge samples every face on the CPU): the presets, one random net of each kind
// and the welded ones.
std::vector<ControlNet> screenNets() {
    std::vector<ControlNet> all;
    for (const NetPreset& preset : netPresets()) all.push_back(preset.build());
    unsigned seed = 3650;
    for (const NurbsKind kind : allNurbsKinds()) all.push_back(randomNurbsNet(kind, seed++));
    all.push_back(weldedNet({Closure::clamped, Closure::periodic, false, true}, 71));
    all.push_back(weldedNet({Closure::clamped, Closure::clamped, true, false}, 72));
    return all;
}

// Random requests, each direction its own: 2 .. 3 gives many bands one cell deep.
AdaptiveLevels randomLevels(const ControlNet& net, unsigned seed, int low, int high) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> level(low, high);
    std::vector<LevelRequest> requested;
    for (int p = 0; p < net.patchCount(); ++p) {
        const int u = level(rng);
        requested.push_back({u, level(rng)});
    }
    return adaptiveNetLevels(net, requested);
}

// The engine's triangles as the pass writes them: quads split (a, b, c), (a, c, d), wound by `flip`.
std::vector<std::uint32_t> engineIndices(const AdaptiveTessellation& cpu) {
    std::vector<std::uint32_t> expected;
    const bool flip = cpu.mesh.orientation < 0;
    for (int p = 0; p < cpu.levels.patchCount(); ++p)
        forEachPatchFace(cpu.levels, cpu.offsets, p, [&](const AdaptiveFace& f) {
            const auto& i = f.index;
            const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                expected.insert(expected.end(), {a, flip ? c : b, flip ? b : c});
            };
            if (f.corners == 4) add(i[0], i[1], i[2]), add(i[0], i[2], i[3]);
            else add(i[0], i[1], i[2]);
        });
    return expected;
}

// The boundary's edges, counted by hand from the levels: a closed direction has none; an open u
// has its first row's sides u = 0 (edgeU of row 0) and the closing sides (closingU), each m - 1
// segments; likewise v.
std::size_t expectedBoundaryEdges(const AdaptiveLevels& levels) {
    std::size_t edges = 0;
    if (levels.openU)
        for (int c = 0; c < levels.cols; ++c)
            edges += std::size_t(levels.edgeU[std::size_t(c)] - 1 + levels.closingU[std::size_t(c)] - 1);
    if (levels.openV)
        for (int r = 0; r < levels.rows; ++r)
            edges += std::size_t(levels.edgeV[std::size_t(r * levels.cols)] - 1 + levels.closingV[std::size_t(r)] - 1);
    return edges;
}

struct EdgeUse {
    std::size_t boundary = 0, overused = 0, sameWay = 0, outOfRange = 0, degenerate = 0;
};

// From the GPU's triangles alone: each undirected edge's uses each way.
EdgeUse edgeUse(const std::vector<std::uint32_t>& indices, std::size_t vertices) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<int, int>> uses;
    EdgeUse out;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        out.outOfRange += a >= vertices || b >= vertices || c >= vertices;
        out.degenerate += a == b || b == c || a == c;
        for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
            auto& use = uses[{std::min(x, y), std::max(x, y)}];
            ++(x < y ? use.first : use.second);
        }
    }
    for (const auto& [edge, use] : uses) {
        const int total = use.first + use.second;
        out.boundary += total == 1;
        out.overused += total > 2;
        out.sameWay += use.first > 1 || use.second > 1;
    }
    return out;
}

// The largest share of the knot domain one patch of `direction` covers.
double widestShare(const SplineDirection& direction, int points) {
    const std::vector<double> f = patchDomainFractions(direction, points);
    double widest = 0.0;
    for (std::size_t k = 1; k < f.size(); ++k) widest = std::max(widest, f[k] - f[k - 1]);
    return widest;
}

// A random net of this kind with uneven knots whose closed directions' patches each cover less than half of
// the domain (a wider one ties the shifted texture coordinate with the plain one: docs/adaptive.md, "Not built
// yet"), and at least two patches each way.
ControlNet unevenNet(Closure u, Closure v, bool rational, unsigned seed) {
    const auto fits = [](const ControlNet& net) {
        const auto narrow = [](const SplineDirection& d, int points) {
            return d.closure == Closure::clamped || widestShare(d, points) < 0.5;
        };
        return net.patchRows() >= 2 && net.patchCols() >= 2 && narrow(net.uDirection(), net.rows()) &&
               narrow(net.vDirection(), net.cols()) && !uniformlySpaced(net.uDirection(), net.rows()) &&
               !uniformlySpaced(net.vDirection(), net.cols());
    };
    while (!fits(randomNurbsNet({u, v, false, rational}, seed))) ++seed;
    return randomNurbsNet({u, v, false, rational}, seed);
}

// Two pictures compared only at the pixels judged (mean channel difference and share of pixels with a channel
// off by more than `loose`, both over those pixels).
struct MaskedComparison {
    double meanDifference = 0, fractionOver = 0;
    std::size_t judged = 0, surface = 0;  // surface pixels judged; surface pixels (not background in either)
    Image diff;  // as test::compare's, blue where not judged
};

// `actual` against `expected` on the surface where the smooth pictures of the same meshes agree: no channel off
// by more than `loose` within 2 pixels. Where they do not, the two meshes' triangles differ (the adaptive strips
// along a patch's sides are split otherwise than the grid's cells: on a random net's folds, silhouettes and
// self-intersections that moves pixels), whatever the bump.
MaskedComparison compareWhereSmoothAgrees(const Image& expected, const Image& actual, const Image& smoothExpected,
                                          const Image& smoothActual, int loose) {
    const auto differs = [&](const Image& a, const Image& b, int x, int y) {
        for (int k = 0; k < 3; ++k)
            if (std::abs(int(a.pixel(x, y)[k]) - int(b.pixel(x, y)[k])) > loose) return true;
        return false;
    };
    MaskedComparison c;
    c.diff = Image{actual.width, actual.height, std::vector<std::uint8_t>(actual.rgba.size(), 255)};
    long long sum = 0, over = 0;
    for (int y = 0; y < expected.height; ++y)
        for (int x = 0; x < expected.width; ++x) {
            auto* out = c.diff.pixel(x, y);
            if (test::isBlack(expected, x, y) && test::isBlack(actual, x, y)) {
                out[0] = out[1] = out[2] = 0;
                continue;
            }
            ++c.surface;
            bool agreed = true;
            for (int dy = -2; dy <= 2 && agreed; ++dy)
                for (int dx = -2; dx <= 2 && agreed; ++dx) {
                    const int px = std::clamp(x + dx, 0, expected.width - 1);
                    const int py = std::clamp(y + dy, 0, expected.height - 1);
                    agreed = !differs(smoothExpected, smoothActual, px, py);
                }
            if (!agreed) {
                out[0] = out[1] = 0;
                continue;
            }
            ++c.judged;
            int worst = 0;
            for (int k = 0; k < 3; ++k) {
                const int d = std::abs(int(expected.pixel(x, y)[k]) - int(actual.pixel(x, y)[k]));
                worst = worseError(worst, d);
                sum += d;
            }
            over += worst > loose;
            out[0] = std::uint8_t(std::min(255, worst * 8));
            out[1] = out[2] = std::uint8_t(worst > loose ? 0 : std::min(255, worst * 8));
        }
    c.meanDifference = c.judged > 0 ? double(sum) / (double(c.judged) * 3) : 0.0;
    c.fractionOver = c.judged > 0 ? double(over) / double(c.judged) : 0.0;
    return c;
}

double worstPositionDifference(const std::vector<glm::vec4>& gpu, const std::vector<glm::vec3>& cpu) {
    double worst = gpu.size() < cpu.size() ? INFINITY : 0.0;
    for (std::size_t k = 0; k < cpu.size() && k < gpu.size(); ++k) {
        const double d = glm::length(glm::dvec3(glm::vec3(gpu[k])) - glm::dvec3(cpu[k]));
        worst = std::isnan(d) ? INFINITY : std::max(worst, d);
    }
    return worst;
}

}  // namespace

TEST_CASE("adaptive pass: nets of every kind at the engine's levels are its tessellation", "[adaptive][nurbs]") {
    test::GlErrorGuard guard;
    // The device's workgroups, and several patches to a workgroup of 16 at 2 invocations each.
    const auto [groupSize, lanes] = GENERATE(std::pair{0, 0}, std::pair{16, 2});
    AdaptivePass pass({test::shaderDir(), AdaptivePassDesc{}.memoryBudgetBytes, groupSize, lanes});
    unsigned seed = 0;
    for (const ControlNet& net : nets())
        for (const auto& [low, high] : {std::pair{2, 3}, std::pair{2, 12}}) {
            INFO(test::describe(net) << ", levels " << low << " .. " << high);
            const AdaptiveLevels levels = randomLevels(net, ++seed, low, high);
            const AdaptiveTessellation cpu = tessellateAdaptive(net, levels);
            pass.evaluate(net, levels, cpu.mesh.orientation);
            const AdaptiveStats stats = pass.stats();
            REQUIRE(stats.vertices == cpu.mesh.positions.size());
            REQUIRE(stats.triangles == cpu.triangleCount());
            CHECK(stats.lowestLevel == levels.minLevel());
            CHECK(stats.highestLevel == levels.maxLevel());
            CHECK(pass.readCommand()[0] == 3 * cpu.triangleCount());

            const std::vector<std::uint32_t> expected = engineIndices(cpu);
            std::vector<std::uint32_t> indices = pass.readIndices();
            REQUIRE(indices.size() >= expected.size());
            indices.resize(expected.size());
            std::size_t different = 0;
            for (std::size_t k = 0; k < expected.size(); ++k) different += indices[k] != expected[k];
            CHECK(different == 0);

            // Crack-free and open where clamped, from the GPU's triangles: every interior edge used once
            // each way, the boundary exactly the open sides (none when closed or welded).
            const EdgeUse use = edgeUse(indices, stats.vertices);
            CHECK(use.outOfRange == 0);
            CHECK(use.degenerate == 0);
            CHECK(use.overused == 0);
            CHECK(use.sameWay == 0);
            CHECK(use.boundary == expectedBoundaryEdges(levels));

            // Positions: the engine's (double, rounded) and the reference's at each vertex's (patch, u, v).
            const std::vector<glm::vec4> positions = pass.readPositions();
            CHECK(worstPositionDifference(positions, cpu.mesh.positions) / net.extent() < 1e-5);
            const reference::NurbsNet ref = test::asReference(net);
            double worstReference = 0.0, worstNormal = 0.0, worstTexture = 0.0;
            const std::vector<glm::vec4> tu = pass.readTangentsU(), tv = pass.readTangentsV();
            const std::vector<glm::vec2> st = adaptiveNetTexCoords(net, cpu);
            for (std::size_t k = 0; k < cpu.vertices.size(); ++k) {
                const AdaptiveVertex& v = cpu.vertices[k];
                const PatchId patch = net.patch(v.patch);
                const reference::NurbsPoint exact =
                    reference::evaluateNurbsSpan(ref, net.patchRowSpan(patch.row), net.patchColSpan(patch.col), v.u, v.v);
                worstReference = worseError(worstReference, glm::length(glm::dvec3(glm::vec3(positions[k])) - exact.position));
                // The normal t_u x t_v (the tangents are local, the reference's global: the same direction).
                const glm::dvec3 gpuNormal = glm::cross(glm::dvec3(glm::vec3(tu[k])), glm::dvec3(glm::vec3(tv[k])));
                const glm::dvec3 exactNormal = glm::cross(exact.du, exact.dv);
                const double cosine = glm::dot(gpuNormal, exactNormal) / (glm::length(gpuNormal) * glm::length(exactNormal));
                worstNormal = worseError(worstNormal, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI);
                worstTexture = worseErrors({worstTexture, std::abs(double(tu[k].w) - st[k].x),
                                         std::abs(double(tv[k].w) - st[k].y)});
            }
            CHECK(worstReference / net.extent() < 1e-5);
            CHECK(worstNormal < 0.5);
            CHECK(worstTexture < 1e-6);
        }
}

TEST_CASE("adaptive pass: nets of every kind at chooseAdaptive's levels for 1e-3 of the extent", "[adaptive][nurbs]") {
    test::GlErrorGuard guard;
    AdaptivePass pass({test::shaderDir()});
    for (const NetPreset& preset : netPresets()) {
        const ControlNet net = preset.build();
        INFO(preset.name);
        // The packed plan of the levels it chose (its export's crease copies come after it: not the pass's).
        const AdaptiveTessellation cpu = tessellateAdaptive(net, chooseAdaptive(net, 1e-3 * net.extent()).tessellation.levels);
        pass.evaluate(net, cpu.levels, cpu.mesh.orientation);
        REQUIRE(pass.stats().vertices == cpu.mesh.positions.size());
        REQUIRE(pass.stats().triangles == cpu.triangleCount());
        std::vector<std::uint32_t> indices = pass.readIndices();
        const std::vector<std::uint32_t> expected = engineIndices(cpu);
        REQUIRE(indices.size() >= expected.size());
        indices.resize(expected.size());
        CHECK(indices == expected);
        CHECK(worstPositionDifference(pass.readPositions(), cpu.mesh.positions) / net.extent() < 1e-5);
    }
}

TEST_CASE("adaptive pass: the levels chosen for the screen on nets of every kind keep the surface within the pixels",
          "[adaptive][nurbs]") {
    test::GlErrorGuard guard;
    AdaptivePass pass({test::shaderDir()});
    const int width = 200, height = 150;
    for (const ControlNet& net : screenNets()) {
        const OrbitCamera camera = OrbitCamera::framing(surfaceBounds(net), 30.0f, 35.0f, 40.0f, float(width) / height);
        std::size_t coarser = 0;  // the triangles at 4 px
        int coarserLevel = 0;
        for (const float pixels : {4.0f, 2.0f}) {
            INFO(test::describe(net) << ", " << pixels << " px");
            const ScreenView screen{camera.view(), camera.projection(float(width) / height), height, pixels,
                                    camera.nearPlane()};
            const std::uint64_t revision = nextNetRevision();
            REQUIRE(pass.evaluate(net, revision, screen, netOrientation(net)));
            CHECK(pass.upToDate(net, revision, screen));
            CHECK_FALSE(pass.evaluate(net, revision, screen, netOrientation(net)));
            // The levels the pass used, read back: patches, then the closing blocks (adaptive_layout.glsl).
            const auto gpu = pass.readLevels();
            AdaptiveLevels chosen = adaptiveNetLevels(net, std::vector<LevelRequest>(std::size_t(net.patchCount())));
            for (int p = 0; p < net.patchCount(); ++p) {
                const glm::ivec4 l = gpu[std::size_t(p)];
                chosen.interiorU[std::size_t(p)] = l.x, chosen.edgeU[std::size_t(p)] = l.y;
                chosen.edgeV[std::size_t(p)] = l.z, chosen.interiorV[std::size_t(p)] = l.w;
            }
            std::size_t at = std::size_t(net.patchCount());
            if (chosen.openU)
                for (int& m : chosen.closingU) m = gpu[at++].y;
            if (chosen.openV)
                for (int& m : chosen.closingV) m = gpu[at++].z;
            CHECK(pass.stats().vertices == adaptiveVertexOffsets(chosen).back());
            CHECK(pass.stats().triangles == adaptiveTriangleCount(chosen));
            CHECK(chosen.maxLevel() <= pass.levelCap(net.patchCount()));
            // Judged by the exact surface on screen, not by the bound that chose them.
            const test::ScreenDeviation onScreen = test::screenDeviation(net, chosen, screen, float(width) / height, 4);
            CHECK(onScreen.worst <= double(pixels));
            // A finer tolerance asks for more triangles (as many where 4 px took one quad a patch).
            if (pixels == 4.0f) {
                coarser = pass.stats().triangles;
                coarserLevel = chosen.maxLevel();
            } else if (coarserLevel > 2) {
                CHECK(pass.stats().triangles > coarser);
            } else {
                CHECK(pass.stats().triangles >= coarser);
            }
        }
    }
}

TEST_CASE("adaptive pass: the presets and random nets of uneven knots at one level everywhere are shaded as their grid is",
          "[adaptive][nurbs]") {
    test::GlErrorGuard guard;
    test::RenderScene scene;
    scene.width = 400;
    scene.height = 300;
    scene.target = OffscreenTarget({"adaptive shading of any net", 400, 300, 1});
    const HeightField bump = loadBumpImage(test::sourcePath("assets/bump.png").string());
    scene.surface.setBumpMap(&bump);
    AdaptivePass pass({test::shaderDir()});
    scene.level = 17;  // the grid's vertices; only the strips along each patch's sides are triangulated otherwise
    // The presets (the sheet's knots 0, 1, 3, 4 and 0, 2, 3, 5: patches of uneven shares; the crease's triple
    // knot) and random nets of uneven knots each way, of each closure, rational or not.
    std::vector<std::pair<std::string, ControlNet>> nets;
    for (const char* name : {"tube", "torus", "sheet", "crease"}) nets.emplace_back(name, *presetNet(name));
    unsigned seed = 3700;
    for (const Closure u : {Closure::periodic, Closure::clamped})
        for (const Closure v : {Closure::periodic, Closure::clamped}) {
            const auto closure = [](Closure c) { return c == Closure::clamped ? "clamped" : "periodic"; };
            nets.emplace_back(fmt::format("random_{}_{}{}", closure(u), closure(v), u == v ? "_rational" : ""),
                              unevenNet(u, v, u == v, seed += 100));
        }
    for (const auto& [name, net] : nets) {
        INFO(name << ": " << test::describe(net));
        scene.net = net;
        scene.camera = OrbitCamera::framing(surfaceBounds(scene.net), 30.0f, 35.0f, 40.0f, 400.0f / 300.0f);
        scene.surface.setDomain(scene.net);
        // The tube is straight along v: one cell that way draws the grid's surface, in bands across half
        // the domain each (where a wrapped shifted texture coordinate would tie with the plain one).
        const int alongV = name == "tube" ? 2 : scene.level;
        const std::vector<LevelRequest> everywhere(std::size_t(scene.net.patchCount()), {scene.level, alongV});
        pass.evaluate(scene.net, adaptiveNetLevels(scene.net, everywhere), netOrientation(scene.net));
        const bool open =
            scene.net.uDirection().closure == Closure::clamped || scene.net.vDirection().closure == Closure::clamped;
        const bool random = name.starts_with("random");
        std::array<Image, 2> grids, adaptives;  // smooth, bumped
        for (const bool bumped : {false, true}) {
            const SurfaceDrawParams params = scene.params(bumped, 0.15f);
            const Image grid = scene.render(params);
            scene.target.bind();
            glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            scene.surface.drawAdaptive(pass, params, open);
            const Image adaptive = scene.target.read();
            grids[bumped] = grid;
            adaptives[bumped] = adaptive;
            const test::Comparison c = test::compare(grid, adaptive, 24);
            const auto dir = test::scratchDir(fmt::format("adaptive_shading_{}_{}", name, bumped ? "bumped" : "smooth"));
            writePng((dir / "grid.png").string(), grid);
            writePng((dir / "adaptive.png").string(), adaptive);
            writePng((dir / "diff.png").string(), c.diff);
            INFO(name << (bumped ? ", bumped" : ", smooth") << ": max " << c.maxDifference << "/255, mean "
                      << c.meanDifference << ", " << c.fractionOver * 100.0 << "% of pixels over 24");
            if (random) continue;  // judged below, where the meshes' triangles agree
            // Measured mean <= 0.008 and at most 1 pixel over 24 (a silhouette pixel of the smooth tube:
            // its long thin triangles rasterise otherwise); the tube's bump sampled mirrored pixel by pixel
            // (the shifted coordinate wrapped along its open direction) gave mean 0.42, 0.8% over 24; the
            // sheet's bump with every patch an even share (1 / rows, 1 / cols) mean 0.28, 0.31% over 24.
            CHECK(c.meanDifference < 0.1);
            CHECK(c.fractionOver < 1e-4);
        }
        if (!random) continue;
        const MaskedComparison m = compareWhereSmoothAgrees(grids[1], adaptives[1], grids[0], adaptives[0], 24);
        writePng((test::scratchDir(fmt::format("adaptive_shading_{}_judged", name)) / "diff.png").string(), m.diff);
        INFO(name << ", bumped where the smooth pictures agree: " << m.judged << " pixels judged of " << m.surface
                  << " of surface, mean " << m.meanDifference << ", " << m.fractionOver * 100.0 << "% over 24");
        // Measured: 98 .. 99.4% of the surface judged, mean 0.07 .. 0.21, 0.05 .. 0.14% over 24 (single pixels
        // where the bump is minified most, along the strips). With every patch an even share (1 / rows,
        // 1 / cols: the draw before each patch's density) mean 0.71 .. 1.89, 0.24 .. 2.5% over 24.
        // The grid draws a triple knot's crease sharp (its crease sides), the adaptive mesh does not
        // yet: those lines are not judged either (random_periodic_clamped: 89.9% judged, 98% before).
        CHECK(double(m.judged) >= 0.85 * double(m.surface));
        CHECK(m.meanDifference < 0.4);
        CHECK(m.fractionOver < 5e-3);
    }
}
