// toOcctSurface against the independent NURBS reference (The NURBS Book's
// Cox-de Boor, reference/nurbs_reference.h): OpenCASCADE's own evaluator
// (Geom_BSplineSurface::D0) at global parameters across each direction's
// domain, knots included, equals the reference within 1e-9 of the extent.
#include "cad/occt_surface.h"

#include "cad/cad_file.h"
#include "tests/support/scratch_dir.h"

#include "engine/surface/net_presets.h"
#include "reference/nurbs_checks.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace donut {
namespace {

// Parameters spread over the domain: the breakpoints and points between them.
std::vector<double> sampleParameters(const SplineDirection& direction, int points) {
    const auto t = breakpoints(direction, points);
    std::vector<double> s;
    for (std::size_t k = 0; k + 1 < t.size(); ++k)
        for (double f : {0.0, 0.17, 0.5, 0.83}) s.push_back(t[k] + f * (t[k + 1] - t[k]));
    s.push_back(t.back());
    return s;
}

// The largest distance of OCCT's surface from the reference's, over the extent.
double occtDeviation(const ControlNet& net) {
    const Handle(Geom_BSplineSurface) surface = toOcctSurface(net);
    const reference::NurbsNet judge = reference::toNurbsNet(net);
    double worst = 0.0;
    for (double u : sampleParameters(net.uDirection(), net.rows()))
        for (double v : sampleParameters(net.vDirection(), net.cols())) {
            const gp_Pnt p = surface->Value(u, v);
            const glm::dvec3 expected = reference::evaluateNurbs(judge, u, v).position;
            const double e = glm::length(glm::dvec3(p.X(), p.Y(), p.Z()) - expected);
            if (!(e <= worst)) worst = e;  // a NaN is the worst
        }
    return worst / net.extent();
}

TEST_CASE("occt surface: every preset is OCCT's B-spline surface, the same points at the same parameters") {
    for (const NetPreset& preset : netPresets()) {
        const ControlNet net = preset.build();
        const Handle(Geom_BSplineSurface) surface = toOcctSurface(net);
        INFO(std::string(preset.name));
        CHECK(surface->UDegree() == 3);
        CHECK(surface->VDegree() == 3);
        CHECK(surface->IsUPeriodic() == (net.uDirection().closure == Closure::periodic));
        CHECK(surface->IsVPeriodic() == (net.vDirection().closure == Closure::periodic));
        CHECK(surface->NbUPoles() == net.rows());
        CHECK(surface->NbVPoles() == net.cols());
        CHECK((surface->IsURational() || surface->IsVRational()) == net.rational());
        CHECK(occtDeviation(net) <= 1e-9);
    }
}

TEST_CASE("occt surface: random nets of every kind, runs of knots across the seam included") {
    for (const NurbsKind kind : allNurbsKinds())
        for (unsigned seed = 1; seed <= 6; ++seed) {
            const ControlNet net = randomNurbsNet(kind, seed);
            INFO("seed " << seed << " u periodic " << (kind.u == Closure::periodic) << " v periodic "
                         << (kind.v == Closure::periodic) << " uniform " << kind.uniform << " rational "
                         << kind.rational);
            CHECK(occtDeviation(net) <= 1e-9);
        }
}

// A periodic net whose knots run across the seam: f equal knots at t_0 and b
// at t_n (one knot of multiplicity f + b - 1).
ControlNet seamRunNet(int f, int b) {
    const int n = 7;
    std::vector<double> t;
    for (int k = 0; k < f; ++k) t.push_back(0.0);
    while (int(t.size()) < n + 1 - b) t.push_back(t.back() + 1.0 + 0.25 * double(t.size() % 3));
    const double end = t.back() + 1.5;
    for (int k = 0; k < b; ++k) t.push_back(end);
    const ControlNet random = randomNurbsNet({Closure::periodic, Closure::clamped, true, true}, 3);
    std::vector<glm::vec3> points;
    std::vector<float> weights;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < random.cols(); ++c) {
            points.push_back(random.at(r % random.rows(), c) + glm::vec3(float(r), 0.0f, 0.0f));
            weights.push_back(random.weight(random.index(r % random.rows(), c)));
        }
    return ControlNet(n, random.cols(), points, {Closure::periodic, t}, random.vDirection(), weights);
}

TEST_CASE("occt surface: a run of knots across a periodic seam, at its start, its end or both") {
    for (const auto& [f, b] : {std::pair{1, 1}, {2, 1}, {3, 1}, {1, 2}, {1, 3}, {2, 2}}) {
        const ControlNet net = seamRunNet(f, b);
        INFO("f " << f << " b " << b);
        CHECK(occtDeviation(net) <= 1e-9);
    }
}

TEST_CASE("occt surface: a run of knots at a periodic seam's start comes back through STEP as the same surface") {
    const auto dir = test::scratchDir("occt_seam_runs");
    for (const auto& [f, b] : {std::pair{1, 1}, {2, 1}, {3, 1}, {1, 2}, {2, 2}}) {
        const ControlNet net = seamRunNet(f, b);
        const std::string path = (dir / fmt::format("seam{}{}.step", f, b)).string();
        writeCadFile(path, net);
        const ControlNet back = readCadFile(path);
        INFO("f " << f << " b " << b);
        if (f == 1) CHECK(back == net);  // the run at t_n already: OCCT's own numbering
        // Otherwise the whole run is at t_n now, the points renumbered: the same surface.
        const auto t = breakpoints(back.uDirection(), back.rows());
        CHECK(t.front() == breakpoints(net.uDirection(), net.rows()).front());
        CHECK(std::count(t.begin(), t.end(), t.back()) == f + b - 1);
        const reference::NurbsNet a = reference::toNurbsNet(net), c = reference::toNurbsNet(back);
        double worst = 0.0;
        for (double u : sampleParameters(net.uDirection(), net.rows()))
            for (double v : sampleParameters(net.vDirection(), net.cols()))
                worst = std::max(worst, glm::length(reference::evaluateNurbs(a, u, v).position -
                                                    reference::evaluateNurbs(c, u, v).position));
        CHECK(worst <= 1e-9 * net.extent());
    }
}

}  // namespace
}  // namespace donut
