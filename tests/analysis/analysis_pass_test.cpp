// The analysis kernel (shaders/analysis_evaluate.comp) against the CPU: each
// grid vertex's (patch, u, v) evaluated by evaluateNurbs (double) and judged
// by engine/surface/curvature.h, and the exact torus against its analytic
// curvatures; K and H unchanged by a rigid motion, K / s^2 and H / s under a
// scaling by s.
#include "engine/base/worst_error.h"
#include "engine/surface/curvature.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/net_refine.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/nurbs_grid.h"
#include "passes/analysis_pass.h"
#include "passes/evaluate_pass.h"
#include "testing/sample_nets.h"
#include "tests/gl/gl_fixture.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace donut;

namespace {

// Patch and local vertex of a grid row (column): the last patch of an open
// direction owns the closing row (engine/surface/surface_grid.h).
std::pair<int, int> patchAndLocal(int global, int patches, int span) {
    const int p = std::min(global / span, patches - 1);
    return {p, global - p * span};
}

// The CPU's curvature at every vertex of the grid, in the GPU's layout.
std::vector<SurfaceCurvature> cpuCurvature(const ControlNet& net, int level) {
    const SurfaceGrid grid = netGrid(net, level);
    const NetBases bases(net);
    std::vector<SurfaceCurvature> out;
    for (int a = 0; a < grid.ringCount(); ++a)
        for (int b = 0; b < grid.tubeCount(); ++b) {
            const auto [r, i] = patchAndLocal(a, grid.rows, grid.span());
            const auto [c, j] = patchAndLocal(b, grid.cols, grid.span());
            out.push_back(surfaceCurvature(
                evaluateNurbs(net, bases, {r, c}, double(i) / grid.span(), double(j) / grid.span())));
        }
    return out;
}

struct Worst {
    // Relative to the surface's largest |K|, |H| and |k1|, |k2|; a surface
    // whose K is 0 (a cylinder) takes the largest k^2 as K's scale (both 1/L^2).
    double gaussian = 0.0, mean = 0.0, k1 = 0.0;
    int singularMismatches = 0;
};

// The GPU's values against the CPU's; vertices the GPU calls singular must be
// nearly so on the CPU too (float's threshold is 1e-5 of the sine, curvature.glsl).
Worst compare(const std::vector<glm::vec4>& gpu, const std::vector<SurfaceCurvature>& cpu) {
    REQUIRE(gpu.size() == cpu.size());
    double largestK = 0.0, largestH = 0.0, largestK1 = 0.0;
    for (const SurfaceCurvature& c : cpu) {
        largestK = worseError(largestK, std::abs(c.gaussian));
        largestH = worseError(largestH, std::abs(c.mean));
        largestK1 = worseErrors({largestK1, std::abs(c.k1), std::abs(c.k2)});
    }
    largestK = worseError(largestK, largestK1 * largestK1);
    Worst w;
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const bool gpuSingular = gpu[i].w != 0.0f;
        if (cpu[i].singular != gpuSingular) ++w.singularMismatches;
        if (cpu[i].singular || gpuSingular) continue;
        w.gaussian = std::max(w.gaussian, std::abs(double(gpu[i].x) - cpu[i].gaussian) / largestK);
        w.mean = std::max(w.mean, std::abs(double(gpu[i].y) - cpu[i].mean) / largestH);
        w.k1 = std::max(w.k1, std::abs(double(gpu[i].z) - cpu[i].k1) / largestK1);
    }
    return w;
}

ControlNet transformed(const ControlNet& net, const glm::mat4& m) {
    ControlNet out = net;
    for (int i = 0; i < net.pointCount(); ++i) out.setPoint(i, glm::vec3(m * glm::vec4(net.point(i), 1.0f)));
    return out;
}

std::vector<ControlNet> netsToCompare() {
    std::vector<ControlNet> nets{ControlNet::defaultDonut(), exactTorus(3.0, 1.0)};
    for (const char* name : {"tube", "sheet", "crease"}) nets.push_back(*presetNet(name));
    unsigned seed = 3700;
    // A few kinds: clamped and periodic, uneven knots, weights.
    for (const NurbsKind kind : allNurbsKinds())
        if ((seed++ % 3) == 0) nets.push_back(randomNurbsNet(kind, seed));
    return nets;
}

}  // namespace

TEST_CASE("analysis pass: K, H and k1 of every vertex match curvature.h on the CPU, any kind of net",
          "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisPass pass(test::shaderDir());
    for (const ControlNet& net : netsToCompare()) {
        const int level = 9;
        INFO(net.rows() << " x " << net.cols() << " net, rational " << net.rational() << ", uniform periodic "
                        << net.uniformPeriodic());
        REQUIRE(pass.evaluate(net, level));
        CHECK_FALSE(pass.evaluate(net, level));  // the same net and level: nothing to do
        CHECK(pass.grid().vertexCount() == netGrid(net, level).vertexCount());
        const Worst w = compare(pass.readBack(), cpuCurvature(net, level));
        // Float against double: second derivatives keep about 1e-6 of their
        // size; 1e-4 of the largest |K| and |H| is issue 37's bound.
        CHECK(w.gaussian <= 1e-4);
        CHECK(w.mean <= 1e-4);
        CHECK(w.k1 <= 1e-4);
        CHECK(w.singularMismatches == 0);
    }
}

TEST_CASE("analysis pass: the exact torus has K = cos v / (r (R + r cos v)) and its mean curvature", "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    const double R = 3.0, r = 1.0;
    const ControlNet torus = exactTorus(R, r);
    EvaluatePass evaluate({test::shaderDir()});
    AnalysisPass pass(test::shaderDir());
    const int level = 17;
    evaluate.evaluate(torus, level);
    pass.evaluate(torus, level);
    const SurfaceSamples samples = evaluate.readBack();
    const std::vector<glm::vec4> gpu = pass.readBack();
    REQUIRE(gpu.size() == samples.positions.size());
    const double largestK = 1.0 / (r * (R + r));  // at the outer equator
    const double largestH = (R + 2 * r) / (2 * r * (R - r));  // |H| at the inner equator
    double worstK = 0.0, worstH = 0.0;
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        // The tube angle from the point: its distance from the axis is R + r cos v.
        const glm::dvec3 p(samples.positions[i]);
        const double rho = std::hypot(p.x, p.y), cosV = (rho - R) / r;
        const double k = cosV / (r * rho);
        // Both principal curvatures negative on the outside (convex, outward normal: curvature.h).
        const double h = -(R + 2 * r * cosV) / (2 * r * rho);
        CHECK(gpu[i].w == 0.0f);
        worstK = worseError(worstK, std::abs(double(gpu[i].x) - k) / largestK);
        worstH = worseError(worstH, std::abs(double(gpu[i].y) - h) / largestH);
    }
    CHECK(worstK <= 1e-4);
    CHECK(worstH <= 1e-4);
}

TEST_CASE("analysis pass: K and H are unchanged by a rigid motion, and scaling by s gives K / s^2 and H / s",
          "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisPass pass(test::shaderDir());
    const glm::mat4 rigid = glm::rotate(glm::translate(glm::mat4(1.0f), {4.0f, -2.0f, 7.0f}), 1.1f,
                                        glm::normalize(glm::vec3(1.0f, 2.0f, -0.5f)));
    const float s = 2.5f;
    for (const ControlNet& net : {ControlNet::defaultDonut(), exactTorus(3.0, 1.0), *presetNet("sheet")}) {
        const int level = 9;
        pass.evaluate(net, level);
        const std::vector<glm::vec4> base = pass.readBack();
        pass.evaluate(transformed(net, rigid), level);
        const std::vector<glm::vec4> moved = pass.readBack();
        pass.evaluate(transformed(net, glm::scale(glm::mat4(1.0f), glm::vec3(s))), level);
        const std::vector<glm::vec4> scaled = pass.readBack();
        double largestK = 0.0, largestH = 0.0;
        for (const glm::vec4& c : base) {
            largestK = worseError(largestK, double(std::abs(c.x)));
            largestH = worseError(largestH, double(std::abs(c.y)));
        }
        double rigidK = 0.0, rigidH = 0.0, scaleK = 0.0, scaleH = 0.0;
        for (std::size_t i = 0; i < base.size(); ++i) {
            rigidK = worseError(rigidK, double(std::abs(moved[i].x - base[i].x)) / largestK);
            rigidH = worseError(rigidH, double(std::abs(moved[i].y - base[i].y)) / largestH);
            scaleK = worseError(scaleK, double(std::abs(scaled[i].x * s * s - base[i].x)) / largestK);
            scaleH = worseError(scaleH, double(std::abs(scaled[i].y * s - base[i].y)) / largestH);
        }
        CHECK(rigidK <= 1e-4);
        CHECK(rigidH <= 1e-4);
        CHECK(scaleK <= 1e-4);
        CHECK(scaleH <= 1e-4);
    }
}

TEST_CASE("analysis pass: refining every span (knot insertion) leaves every vertex's K and H as they were",
          "[analysis]") {
    test::headlessContext();
    test::GlErrorGuard guard;
    AnalysisPass pass(test::shaderDir());
    std::vector<ControlNet> nets{ControlNet::defaultDonut(), exactTorus(3.0, 1.0), *presetNet("sheet"),
                                 *presetNet("crease"), randomNurbsNet({Closure::clamped, Closure::periodic, false, true}, 3790)};
    for (const ControlNet& net : nets) {
        // Every span halved both ways: the old grid at N = 17 and the new at
        // N = 9 are the same surface points, vertex for vertex (old patch r's
        // vertex i is new patch 2r's i, or 2r + 1's i - 8).
        const ControlNet fine = refineNet(refineNet(net, RefineDirection::rows), RefineDirection::cols);
        REQUIRE(fine.patchCount() == 4 * net.patchCount());
        pass.evaluate(net, 17);
        const std::vector<glm::vec4> before = pass.readBack();
        pass.evaluate(fine, 9);
        const std::vector<glm::vec4> after = pass.readBack();
        REQUIRE(after.size() == before.size());
        double largestK = 0.0, largestH = 0.0, largestK1 = 0.0;
        for (const glm::vec4& c : before) {
            largestK = worseError(largestK, double(std::abs(c.x)));
            largestH = worseError(largestH, double(std::abs(c.y)));
            largestK1 = worseErrors({largestK1, double(std::abs(c.z)), double(std::abs(2.0f * c.y - c.z))});
        }
        largestK = worseError(largestK, largestK1 * largestK1);  // K = 0 surfaces (the crease's sides): k^2's scale
        double worstK = 0.0, worstH = 0.0;
        int singularChanged = 0;
        for (std::size_t i = 0; i < before.size(); ++i) {
            singularChanged += before[i].w != after[i].w ? 1 : 0;
            if (before[i].w != 0.0f || after[i].w != 0.0f) continue;
            worstK = worseError(worstK, double(std::abs(after[i].x - before[i].x)) / largestK);
            worstH = worseError(worstH, double(std::abs(after[i].y - before[i].y)) / largestH);
        }
        INFO(net.rows() << " x " << net.cols() << " net: K " << worstK << ", H " << worstH);
        CHECK(singularChanged == 0);
        // The new points are rounded to float: the same 1e-4 as against the CPU.
        CHECK(worstK <= 1e-4);
        CHECK(worstH <= 1e-4);
    }
}
