// Surface analysis (engine/surface/curvature.h), judged by independent means:
// the analytic torus, sphere and cylinder (angles and curvatures worked out
// from the evaluated position alone), invariance under rigid motions,
// scaling and reparametrisation (the independent reference evaluator's
// global-parameter derivatives, and a general change of parameters worked
// out here), Euler's theorem for the principal directions, collapsed rows,
// and the CAD tools' draft convention on hand-made normals.
#include "engine/base/worst_error.h"
#include "engine/surface/control_net.h"
#include "engine/surface/curvature.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_evaluator.h"
#include "reference/nurbs_reference.h"
#include "tests/reference/nurbs_test_support.h"
#include "testing/sample_nets.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

using namespace donut;

namespace {

using std::numbers::pi;

double degrees(double radians) { return radians * 180.0 / pi; }

// Calls f(patch, u, v, sample) at a (steps + 1)^2 grid of local parameters of
// every patch, ends included.
template <class F>
void forEachSample(const ControlNet& net, int steps, F f) {
    const NetBases bases(net);
    for (int p = 0; p < net.patchCount(); ++p) {
        const PatchId patch = net.patch(p);
        for (int i = 0; i <= steps; ++i)
            for (int j = 0; j <= steps; ++j) {
                const double u = double(i) / steps, v = double(j) / steps;
                f(patch, u, v, evaluateNurbs(net, bases, patch, u, v));
            }
    }
}

NurbsSample asSample(const reference::NurbsPoint& p) { return {p.position, p.du, p.dv, p.duu, p.duv, p.dvv}; }

bool finite(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every field of a result is a number (the radii may be infinite, never NaN).
bool noNaN(const SurfaceCurvature& c) {
    return finite(c.normal) && finite(c.direction1) && finite(c.direction2) && std::isfinite(c.E) &&
           std::isfinite(c.F) && std::isfinite(c.G) && std::isfinite(c.L) && std::isfinite(c.M) &&
           std::isfinite(c.N) && std::isfinite(c.gaussian) && std::isfinite(c.mean) && std::isfinite(c.k1) &&
           std::isfinite(c.k2) && !std::isnan(c.radius1) && !std::isnan(c.radius2);
}

// The net with every point mapped by f (in double, rounded to float), its
// directions and weights kept.
template <class F>
ControlNet mappedNet(const ControlNet& net, F f) {
    std::vector<glm::vec3> points;
    for (const auto& p : net.points()) points.emplace_back(f(glm::dvec3(p)));
    return ControlNet(net.rows(), net.cols(), std::move(points), net.uDirection(), net.vDirection(),
                      net.weights());
}

// Rodrigues' rotation about the unit axis k by angle a.
glm::dvec3 rotate(glm::dvec3 p, glm::dvec3 k, double a) {
    return p * std::cos(a) + glm::cross(k, p) * std::sin(a) + k * glm::dot(k, p) * (1.0 - std::cos(a));
}

// The sine of the angle between the tangents: the samples of a random
// (tangled) net near a fold are left out of comparisons whose rounding
// that would magnify.
double tangentSine(const NurbsSample& s) {
    return glm::length(glm::cross(s.du, s.dv)) / (glm::length(s.du) * glm::length(s.dv));
}

// The relative difference of two curvatures against a floor (the net's own
// curvature scale): |a - b| / max(|b|, floor).
double relative(double a, double b, double floor) {
    return std::abs(a - b) / std::max({std::abs(b), floor, std::numeric_limits<double>::min()});
}

// The normal curvature along the unit tangent t (in space) by the sample's
// own fundamental forms, written out here: t = a S_u + b S_v solved from
// the first form, then II(a, b) / I(a, b).
double normalCurvature(const NurbsSample& s, glm::dvec3 t) {
    const glm::dvec3 n = glm::normalize(glm::cross(s.du, s.dv));
    const double E = glm::dot(s.du, s.du), F = glm::dot(s.du, s.dv), G = glm::dot(s.dv, s.dv);
    const double pu = glm::dot(t, s.du), pv = glm::dot(t, s.dv), det = E * G - F * F;
    const double a = (G * pu - F * pv) / det, b = (E * pv - F * pu) / det;
    const double second = glm::dot(s.duu, n) * a * a + 2.0 * glm::dot(s.duv, n) * a * b + glm::dot(s.dvv, n) * b * b;
    return second / (E * a * a + 2.0 * F * a * b + G * b * b);
}

// An exact rational sphere of radius a about the origin: u (rows) the circle
// of net_presets.h's torus counter-clockwise about +z (12 points, periodic,
// 4 quarter arcs), v (cols) the half circle from the south pole to the north
// (7 points, clamped, breakpoints 0, 1, 1, 1, 2: spans 0 and 3 the two
// quarter arcs). Columns 0 and 6 are the poles: collapsed, all points equal.
// t_u x t_v points out.
ControlNet exactSphere(double a) {
    const double w = std::sqrt(2.0) / 2.0, mid = (1.0 + 2.0 * w) / 3.0;
    struct Arc {
        glm::dvec2 p;
        double w;
    };
    // The quarter arc from `start` to `end` (corner start + end), degree-raised.
    const auto quarter = [&](glm::dvec2 start, glm::dvec2 end, std::vector<Arc>& out) {
        const glm::dvec2 corner = start + end;
        out.push_back({start, 1.0});
        out.push_back({(start + 2.0 * w * corner) / (1.0 + 2.0 * w), mid});
        out.push_back({(2.0 * w * corner + end) / (1.0 + 2.0 * w), mid});
    };
    std::vector<Arc> around, half;
    const glm::dvec2 axis[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (int k = 0; k < 4; ++k) quarter(axis[k], axis[(k + 1) % 4], around);
    quarter({0, -1}, {1, 0}, half);  // (distance from the axis, z)
    quarter({1, 0}, {0, 1}, half);
    half.push_back({{0, 1}, 1.0});
    std::vector<glm::vec3> points;
    std::vector<float> weights;
    for (const Arc& r : around)
        for (const Arc& c : half) {
            points.emplace_back(a * c.p.x * r.p.x, a * c.p.x * r.p.y, a * c.p.y);
            weights.push_back(float(r.w * c.w));
        }
    return ControlNet(12, 7, std::move(points), {Closure::periodic, {0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4}},
                      {Closure::clamped, {0, 1, 1, 1, 2}}, std::move(weights));
}

// A general change of parameters (u, v) = phi(s, t) at a point: the
// Jacobian J = [[us, ut], [vs, vt]] and the second derivatives of u and v;
// the sample in (s, t) by the chain rule.
struct Reparam {
    double us, ut, vs, vt;
    double uss, ust, utt, vss, vst, vtt;
};
NurbsSample reparametrised(const NurbsSample& x, const Reparam& r) {
    NurbsSample y;
    y.position = x.position;
    y.du = r.us * x.du + r.vs * x.dv;
    y.dv = r.ut * x.du + r.vt * x.dv;
    y.duu = r.us * r.us * x.duu + 2.0 * r.us * r.vs * x.duv + r.vs * r.vs * x.dvv + r.uss * x.du + r.vss * x.dv;
    y.duv = r.us * r.ut * x.duu + (r.us * r.vt + r.ut * r.vs) * x.duv + r.vs * r.vt * x.dvv + r.ust * x.du +
            r.vst * x.dv;
    y.dvv = r.ut * r.ut * x.duu + 2.0 * r.ut * r.vt * x.duv + r.vt * r.vt * x.dvv + r.utt * x.du + r.vtt * x.dv;
    return y;
}

}  // namespace

TEST_CASE("curvature: the exact torus has the analytic curvatures, directions and normal") {
    struct Radii {
        double R, r;
    };
    for (const Radii radii : {Radii{4.0, 2.0}, Radii{3.0, 1.0}, Radii{10.0, 0.5}, Radii{1.5, 1.25}}) {
        const double R = radii.R, r = radii.r;
        const ControlNet net = exactTorus(R, r);
        double worstK = 0.0, worstH = 0.0, worstK1 = 0.0, worstK2 = 0.0, worstDirection = 0.0, worstNormal = 0.0,
               worstDraft = 0.0;
        int samples = 0;
        std::mt19937 random(37);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const NetBases bases(net);
        const auto check = [&](PatchId patch, double u, double v) {
            const NurbsSample s = evaluateNurbs(net, bases, patch, u, v);
            const SurfaceCurvature c = surfaceCurvature(s);
            const glm::dvec3 p = s.position;
            const double rho = std::hypot(p.x, p.y);
            // The tube angle from the outer equator, from the position alone.
            const double theta = std::atan2(p.z, rho - R), cosT = std::cos(theta);
            const double K = cosT / (r * (R + r * cosT));
            const double H = -(R + 2.0 * r * cosT) / (2.0 * r * (R + r * cosT));
            // With n outward both curvatures are negative on the outer
            // equator: -cos(theta) / (R + r cos(theta)) along the parallel
            // (the larger, always), -1 / r along the tube.
            const double k1 = -cosT / (R + r * cosT), k2 = -1.0 / r;
            INFO(fmt::format("R {} r {} patch ({}, {}) at ({}, {}), theta {} degrees", R, r, patch.row, patch.col, u,
                             v, degrees(theta)));
            REQUIRE_FALSE(c.singular);
            CHECK_FALSE(c.umbilic);
            // The floors: the largest |K| and |k| on this torus, times 1e-2,
            // where the analytic value crosses zero (theta = +-90 degrees).
            const double floorK = 1e-2 / (r * (R + r)), floork = 1e-2 / r;
            const double eK = relative(c.gaussian, K, floorK), eH = relative(c.mean, H, floork);
            const double e1 = relative(c.k1, k1, floork), e2 = relative(c.k2, k2, floork);
            CHECK(eK <= 1e-4);
            CHECK(eH <= 1e-4);
            CHECK(e1 <= 1e-4);
            CHECK(e2 <= 1e-4);
            CHECK(std::abs(c.radius2 - -r) <= 1e-4 * r);
            // The parallel's direction (azimuthal) is that of k1; the normal
            // is the outward one of the tube.
            const glm::dvec3 azimuthal(-p.y / rho, p.x / rho, 0.0);
            const glm::dvec3 outward(cosT * p.x / rho, cosT * p.y / rho, std::sin(theta));
            const double eD = 1.0 - std::abs(glm::dot(c.direction1, azimuthal));
            const double eN = glm::length(c.normal - outward);
            CHECK(eD <= 1e-6);
            CHECK(eN <= 1e-6);
            CHECK(std::abs(glm::length(c.direction2) - 1.0) <= 1e-12);
            CHECK(std::abs(glm::dot(c.direction2, c.normal)) <= 1e-12);
            // Pulled along +z, the outward normal at tube angle theta has
            // draft theta on the outer half, 180 - theta on the inner.
            const double thetaDeg = degrees(theta);
            const double draft = std::abs(thetaDeg) <= 90.0 ? thetaDeg : (thetaDeg > 0 ? 180.0 : -180.0) - thetaDeg;
            const double eDraft = std::abs(draftAngleDegrees(c.normal, {0, 0, 1}) - draft);
            CHECK(eDraft <= 1e-4);
            worstK = worseError(worstK, eK);
            worstH = worseError(worstH, eH);
            worstK1 = worseError(worstK1, e1);
            worstK2 = worseError(worstK2, e2);
            worstDirection = worseError(worstDirection, eD);
            worstNormal = worseError(worstNormal, eN);
            worstDraft = worseError(worstDraft, eDraft);
            ++samples;
        };
        for (int p = 0; p < net.patchCount(); ++p) {
            for (int i = 0; i <= 8; ++i)
                for (int j = 0; j <= 8; ++j) check(net.patch(p), i / 8.0, j / 8.0);
            for (int k = 0; k < 50; ++k) check(net.patch(p), unit(random), unit(random));
        }
        std::printf("curvature: torus R %g r %g, %d samples: worst relative K %.2e H %.2e k1 %.2e k2 %.2e, "
                    "1 - |d1 . azimuthal| %.2e, |n - outward| %.2e, draft %.2e degrees\n",
                    R, r, samples, worstK, worstH, worstK1, worstK2, worstDirection, worstNormal, worstDraft);
    }
}

TEST_CASE("curvature: the exact sphere is umbilic with H = -1/a, its poles singular") {
    for (const double a : {1.0, 3.0, 0.25}) {
        const ControlNet net = exactSphere(a);
        double worstK = 0.0, worstH = 0.0, worstGap = 0.0;
        int singular = 0, poles = 0;
        forEachSample(net, 8, [&](PatchId patch, double u, double v, const NurbsSample& s) {
            const SurfaceCurvature c = surfaceCurvature(s);
            INFO(fmt::format("a {} patch ({}, {}) at ({}, {}): position ({}, {}, {})", a, patch.row, patch.col, u, v,
                             s.position.x, s.position.y, s.position.z));
            CHECK(noNaN(c));
            const bool pole = (patch.col == 0 && v == 0.0) || (patch.col == net.patchCols() - 1 && v == 1.0);
            poles += pole;
            singular += c.singular;
            CHECK(c.singular == pole);
            if (c.singular) {
                CHECK(c.gaussian == 0.0);
                CHECK(c.mean == 0.0);
                CHECK(c.normal == glm::dvec3(0.0));
                CHECK(std::isinf(c.radius1));
                return;
            }
            CHECK(c.umbilic);
            const double eK = relative(c.gaussian, 1.0 / (a * a), 0.0), eH = relative(c.mean, -1.0 / a, 0.0);
            CHECK(eK <= 1e-4);
            CHECK(eH <= 1e-4);
            // At an umbilic the directions are S_u normalised and n x that.
            CHECK(glm::length(c.direction1 - glm::normalize(s.du)) <= 1e-12);
            CHECK(glm::length(c.direction2 - glm::cross(c.normal, c.direction1)) <= 1e-12);
            CHECK(glm::length(c.normal - s.position / glm::length(s.position)) <= 1e-6);
            worstK = worseError(worstK, eK);
            worstH = worseError(worstH, eH);
            worstGap = worseError(worstGap, (c.k1 - c.k2) / (std::abs(c.k1) + std::abs(c.k2)));
        });
        CHECK(poles == 2 * net.patchRows() * 9);
        std::printf("curvature: sphere a %g: %d singular (the poles), worst relative K %.2e H %.2e, "
                    "(k1 - k2) / (|k1| + |k2|) %.2e\n",
                    a, singular, worstK, worstH, worstGap);
    }
}

TEST_CASE("curvature: the tube is a cylinder, K = 0 and H = -1/(2 radius), the sheet's dome convex: H < 0") {
    const ControlNet tube = *presetNet("tube");
    double worstK = 0.0, worstH = 0.0;
    forEachSample(tube, 8, [&](PatchId patch, double u, double v, const NurbsSample& s) {
        const SurfaceCurvature c = surfaceCurvature(s);
        INFO(fmt::format("tube patch ({}, {}) at ({}, {})", patch.row, patch.col, u, v));
        REQUIRE_FALSE(c.singular);
        CHECK(std::abs(c.gaussian) <= 1e-4 / 4.0);
        CHECK(std::abs(c.mean - -0.25) <= 1e-4 * 0.25);
        CHECK(std::abs(c.k1) <= 1e-4 * 0.5);
        CHECK(std::abs(c.k2 - -0.5) <= 1e-4 * 0.5);
        CHECK(std::abs(c.radius2 - -2.0) <= 1e-4 * 2.0);
        CHECK(std::abs(c.radius1) >= 1e3);  // flat along the axis (or exactly: infinite)
        // k1 (0) along the axis, k2 around it.
        CHECK(std::abs(std::abs(c.direction1.z) - 1.0) <= 1e-6);
        const glm::dvec3 radial = glm::normalize(glm::dvec3(s.position.x, s.position.y, 0.0));
        CHECK(glm::length(c.normal - radial) <= 1e-6);
        worstK = worseError(worstK, std::abs(c.gaussian));
        worstH = worseError(worstH, std::abs(c.mean + 0.25) / 0.25);
    });
    std::printf("curvature: tube: worst |K| %.2e, relative H %.2e\n", worstK, worstH);

    // z = 2 - x^2/18 - y^2/36 at the points: a convex dome, the normal up.
    const ControlNet sheet = *presetNet("sheet");
    forEachSample(sheet, 8, [&](PatchId patch, double u, double v, const NurbsSample& s) {
        const SurfaceCurvature c = surfaceCurvature(s);
        INFO(fmt::format("sheet patch ({}, {}) at ({}, {})", patch.row, patch.col, u, v));
        REQUIRE_FALSE(c.singular);
        CHECK(c.normal.z > 0.0);
        CHECK(c.gaussian > 0.0);
        CHECK(c.mean < 0.0);
        CHECK(c.k1 < 0.0);
    });

    // A tilted plane: umbilic, no curvature (rounding noise only), radii
    // beyond 1e12, the directions S_u's and n x S_u. The points lie on the
    // plane at uneven places, with uneven weights and knots, so the second
    // derivatives are not zero, only their normal parts.
    std::vector<glm::vec3> points;
    std::vector<float> weights;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 4; ++j) {
            // Multiples of 1/64: z is exact in float, the points exactly planar.
            const auto dyadic = [](double t) { return float(std::round(t * 64.0) / 64.0); };
            const float x = dyadic(i + 0.3 * (j % 2) + 0.1 * i * i), y = dyadic(j + 0.2 * (i % 3) - 0.05 * j * j);
            points.emplace_back(x, y, 0.5f * x - 0.25f * y);
            weights.push_back(float(1.0 + 0.4 * ((i * 3 + j) % 4)));
        }
    const ControlNet plane(5, 4, std::move(points), {Closure::clamped, {0.0, 0.7, 2.0}}, {Closure::clamped, {}},
                           std::move(weights));
    int exactlyFlat = 0, planeSamples = 0;
    forEachSample(plane, 6, [&](PatchId, double, double, const NurbsSample& s) {
        const SurfaceCurvature c = surfaceCurvature(s);
        REQUIRE_FALSE(c.singular);
        CHECK(c.umbilic);
        CHECK(std::abs(c.k1) <= 1e-12);
        CHECK(std::abs(c.k2) <= 1e-12);
        CHECK(std::abs(c.radius1) >= 1e12);
        CHECK(std::abs(c.radius2) >= 1e12);
        CHECK(glm::length(c.direction1 - glm::normalize(s.du)) <= 1e-12);
        CHECK(glm::length(c.direction2 - glm::cross(c.normal, c.direction1)) <= 1e-12);
        CHECK(std::abs(glm::dot(c.normal, glm::normalize(glm::dvec3(-0.5, 0.25, 1.0)))) >= 1.0 - 1e-12);
        exactlyFlat += c.k1 == 0.0 && c.k2 == 0.0;
        ++planeSamples;
    });
    std::printf("curvature: plane: %d of %d samples with k1 = k2 = 0 exactly\n", exactlyFlat, planeSamples);
    CHECK(std::isinf(radiusOfCurvature(0.0)));
    CHECK(radiusOfCurvature(0.0) > 0.0);
    CHECK(radiusOfCurvature(-0.5) == -2.0);
}

TEST_CASE("curvature: a rigid motion leaves K and H alone, scaling by s gives K / s^2 and H / s") {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -0.7, 0.5));
    const double angle = 1.1, s = 0.37;
    const glm::dvec3 shift(3.25, -1.5, 2.0);
    const auto move = [&](glm::dvec3 p) { return rotate(p, axis, angle) + shift; };
    double worstRigid = 0.0, worstScaled = 0.0, worstExact = 0.0, worstDouble = 0.0;
    int nets = 0, compared = 0;
    for (const NurbsKind kind : allNurbsKinds())
        for (int trial = 0; trial < 2; ++trial, ++nets) {
            const ControlNet net = randomNurbsNet(kind, unsigned(3700 + nets));
            const double floorK = 1.0 / (net.extent() * net.extent()), floorH = 1.0 / net.extent();
            // The moved and scaled nets as ControlNets (points rounded to float).
            const ControlNet moved = mappedNet(net, move);
            const ControlNet scaled = mappedNet(net, [&](glm::dvec3 p) { return s * p; });
            // A quarter turn about z and a doubling: exact in float.
            const ControlNet turned =
                mappedNet(net, [](glm::dvec3 p) { return glm::dvec3(-2.0 * p.y, 2.0 * p.x, 2.0 * p.z); });
            // The same motion and scaling in double, evaluated by the reference:
            // no rounding of the points.
            const reference::NurbsNet ref = test::asReference(net);
            reference::NurbsNet refMoved = ref, refScaled = ref;
            for (auto& p : refMoved.points) p = move(p);
            for (auto& p : refScaled.points) p = s * p;
            const NetBases bases(net);
            for (int p = 0; p < net.patchCount(); ++p)
                for (int i = 0; i <= 4; ++i)
                    for (int j = 0; j <= 4; ++j) {
                        const PatchId patch = net.patch(p);
                        const int su = net.patchRowSpan(patch.row), sv = net.patchColSpan(patch.col);
                        const double u = i / 4.0, v = j / 4.0;
                        const NurbsSample x = evaluateNurbs(net, bases, patch, u, v);
                        const SurfaceCurvature a = surfaceCurvature(x);
                        const SurfaceCurvature b = surfaceCurvature(evaluateNurbs(moved, patch, u, v));
                        const SurfaceCurvature c = surfaceCurvature(evaluateNurbs(scaled, patch, u, v));
                        const SurfaceCurvature t = surfaceCurvature(evaluateNurbs(turned, patch, u, v));
                        const SurfaceCurvature r0 =
                            surfaceCurvature(asSample(reference::evaluateNurbsSpan(ref, su, sv, u, v)));
                        const SurfaceCurvature rb =
                            surfaceCurvature(asSample(reference::evaluateNurbsSpan(refMoved, su, sv, u, v)));
                        const SurfaceCurvature rc =
                            surfaceCurvature(asSample(reference::evaluateNurbsSpan(refScaled, su, sv, u, v)));
                        INFO(fmt::format("net {} patch ({}, {}) at ({}, {})", nets, patch.row, patch.col, u, v));
                        CHECK(noNaN(a));
                        CHECK(noNaN(b));
                        CHECK(noNaN(c));
                        const auto differences = [&](const SurfaceCurvature& y, const SurfaceCurvature& z, double by) {
                            return std::max({relative(y.gaussian, z.gaussian / (by * by), floorK / (by * by)),
                                             relative(y.mean, z.mean / by, floorH / by),
                                             relative(y.k1, z.k1 / by, floorH / by),
                                             relative(y.k2, z.k2 / by, floorH / by)});
                        };
                        // Exact: every derivative doubled and turned.
                        if (!a.singular) {
                            REQUIRE_FALSE(t.singular);
                            const double e = differences(t, a, 2.0);
                            CHECK(e <= 1e-12);
                            worstExact = worseError(worstExact, e);
                        }
                        // Only where the net is not folded (the tangents at
                        // least 0.1 radian from parallel): rounding near a
                        // fold would swamp the comparison.
                        if (a.singular || tangentSine(x) < 0.1) continue;
                        ++compared;
                        REQUIRE_FALSE(b.singular);
                        REQUIRE_FALSE(c.singular);
                        REQUIRE_FALSE(rb.singular);
                        REQUIRE_FALSE(rc.singular);
                        // In double: the invariance itself.
                        const double eDouble = std::max(differences(rb, r0, 1.0), differences(rc, r0, s));
                        CHECK(eDouble <= 1e-9);
                        CHECK(glm::length(rb.normal - rotate(r0.normal, axis, angle)) <= 1e-9);
                        CHECK(glm::length(rc.normal - r0.normal) <= 1e-9);
                        // With the points rounded to float: the invariance up
                        // to the change rounding makes to the surface.
                        const double eRigid = differences(b, a, 1.0), eScaled = differences(c, a, s);
                        CHECK(eRigid <= 1e-3);
                        CHECK(eScaled <= 1e-3);
                        CHECK(glm::length(b.normal - rotate(a.normal, axis, angle)) <= 1e-4);
                        worstDouble = worseError(worstDouble, eDouble);
                        worstRigid = worseError(worstRigid, eRigid);
                        worstScaled = worseError(worstScaled, eScaled);
                    }
        }
    std::printf("curvature: %d random nets, %d samples, worst relative K/H/k1/k2 (against max(|value|, the "
                "extent's)): moved and scaled by 0.37 in double %.2e; as float ControlNets: moved %.2e, scaled "
                "%.2e; quarter turn and doubling (exact in float) %.2e\n",
                nets, compared, worstDouble, worstRigid, worstScaled, worstExact);
}

TEST_CASE("curvature: K and H are the same from local and global derivatives and under any change of parameters") {
    // The engine's local derivatives against the independent reference's
    // global ones (span lengths apart) on random nets of every kind.
    double worstGlobal = 0.0, worstReparam = 0.0, worstEuler = 0.0;
    int nets = 0, compared = 0;
    const Reparam same{0.7, 0.4, -0.3, 1.2, 0.5, -0.8, 0.3, -0.6, 0.2, 0.9};     // det J > 0
    const Reparam flipped{0.4, 0.7, 1.2, -0.3, -0.2, 0.6, 0.1, 0.4, -0.5, 0.7};  // det J < 0: n flips
    for (const NurbsKind kind : allNurbsKinds())
        for (int trial = 0; trial < 3; ++trial, ++nets) {
            const ControlNet net = randomNurbsNet(kind, unsigned(3737 + nets));
            const reference::NurbsNet ref = test::asReference(net);
            const NetBases bases(net);
            const double floorK = 1.0 / (net.extent() * net.extent()), floorH = 1.0 / net.extent();
            for (int p = 0; p < net.patchCount(); ++p)
                for (int i = 0; i <= 4; ++i)
                    for (int j = 0; j <= 4; ++j) {
                        const PatchId patch = net.patch(p);
                        const double u = i / 4.0, v = j / 4.0;
                        const NurbsSample local = evaluateNurbs(net, bases, patch, u, v);
                        const NurbsSample global = asSample(reference::evaluateNurbsSpan(
                            ref, net.patchRowSpan(patch.row), net.patchColSpan(patch.col), u, v));
                        if (tangentSine(local) < 0.01) continue;
                        ++compared;
                        const SurfaceCurvature a = surfaceCurvature(local), b = surfaceCurvature(global);
                        INFO(fmt::format("net {} patch ({}, {}) at ({}, {})", nets, patch.row, patch.col, u, v));
                        REQUIRE_FALSE(a.singular);
                        REQUIRE_FALSE(b.singular);
                        const double e = std::max(
                            {relative(b.gaussian, a.gaussian, floorK), relative(b.mean, a.mean, floorH),
                             relative(b.k1, a.k1, floorH), relative(b.k2, a.k2, floorH),
                             glm::length(b.normal - a.normal)});
                        CHECK(e <= 1e-8);
                        worstGlobal = worseError(worstGlobal, e);

                        // A general change of parameters: K unchanged; H and
                        // k1,2 too, or negated and swapped where det J < 0.
                        const SurfaceCurvature c = surfaceCurvature(reparametrised(global, same));
                        const SurfaceCurvature d = surfaceCurvature(reparametrised(global, flipped));
                        const double r = std::max(
                            {relative(c.gaussian, a.gaussian, floorK), relative(c.mean, a.mean, floorH),
                             relative(c.k1, a.k1, floorH), relative(c.k2, a.k2, floorH),
                             relative(d.gaussian, a.gaussian, floorK), relative(d.mean, -a.mean, floorH),
                             relative(d.k1, -a.k2, floorH), relative(d.k2, -a.k1, floorH),
                             glm::length(c.normal - a.normal), glm::length(d.normal + a.normal)});
                        CHECK(r <= 1e-8);
                        worstReparam = worseError(worstReparam, r);

                        // Euler: the normal curvature along direction1 is k1,
                        // along direction2 k2, along any tangent between;
                        // (direction1, direction2, n) right-handed orthonormal.
                        const glm::dvec3 n = a.normal, d1 = a.direction1, d2 = a.direction2;
                        CHECK(std::abs(glm::length(d1) - 1.0) <= 1e-12);
                        CHECK(std::abs(glm::dot(d1, n)) <= 1e-12);
                        CHECK(std::abs(glm::dot(d1, d2)) <= 1e-12);
                        CHECK(glm::length(glm::cross(d1, d2) - n) <= 1e-12);
                        const double gapFloor = std::max(a.k1 - a.k2, floorH);
                        const double eu = std::max(std::abs(normalCurvature(global, d1) - a.k1),
                                                   std::abs(normalCurvature(global, d2) - a.k2)) /
                                          gapFloor;
                        CHECK(eu <= 1e-8);
                        worstEuler = worseError(worstEuler, eu);
                        for (int k = 0; k < 6; ++k) {
                            const double phi = k * pi / 6.0 + 0.1;
                            const double kn = normalCurvature(global, std::cos(phi) * d1 + std::sin(phi) * d2);
                            CHECK(kn <= a.k1 + 1e-9 * gapFloor);
                            CHECK(kn >= a.k2 - 1e-9 * gapFloor);
                            // Euler's formula itself.
                            const double cosine = std::cos(phi), sine = std::sin(phi);
                            const double euler = a.k1 * cosine * cosine + a.k2 * sine * sine;
                            CHECK(std::abs(kn - euler) <= 1e-8 * gapFloor);
                        }
                    }
        }
    std::printf("curvature: %d random nets, %d samples: worst local vs global %.2e, general change of parameters "
                "%.2e, Euler (normal curvature along the directions, over k1 - k2) %.2e\n",
                nets, compared, worstGlobal, worstReparam, worstEuler);
}

TEST_CASE("curvature: a collapsed row is singular, never NaN") {
    // The tube with its first end circle (col 0, interpolated: clamped)
    // collapsed to its centre: a cone point where t_u = 0.
    const ControlNet tube = *presetNet("tube");
    const ControlNet capped = mappedNet(tube, [](glm::dvec3 p) {
        return p.z == -4.0 ? glm::dvec3(0.0, 0.0, -4.0) : p;
    });
    int singular = 0;
    forEachSample(capped, 8, [&](PatchId patch, double u, double v, const NurbsSample& s) {
        const SurfaceCurvature c = surfaceCurvature(s);
        INFO(fmt::format("capped tube patch ({}, {}) at ({}, {}): |S_u| {}", patch.row, patch.col, u, v,
                         glm::length(s.du)));
        CHECK(noNaN(c));
        const bool end = patch.col == 0 && v == 0.0;
        CHECK(c.singular == end);
        singular += c.singular;
        if (c.singular) {
            CHECK(c.gaussian == 0.0);
            CHECK(c.mean == 0.0);
            CHECK(c.k1 == 0.0);
            CHECK(c.k2 == 0.0);
            CHECK(c.normal == glm::dvec3(0.0));
            CHECK(c.direction1 == glm::dvec3(0.0));
            CHECK(std::isinf(c.radius1));
            CHECK(std::isinf(c.radius2));
            CHECK(draftAngleDegrees(c.normal, {0, 0, 1}) == 0.0);
        }
    });
    CHECK(singular == capped.patchRows() * 9);

    // The seed's kind: a torus whose tube is pinched to a point (rows 0..2
    // on the centre circle), t_v = 0 along u = 0 of patch row 0.
    const ControlNet pinched = pinchedTorus(8, 8);
    int pinchedSingular = 0;
    forEachSample(pinched, 8, [&](PatchId patch, double u, double, const NurbsSample& s) {
        const SurfaceCurvature c = surfaceCurvature(s);
        CHECK(noNaN(c));
        if (patch.row == 0 && u == 0.0) {
            CHECK(c.singular);
            CHECK(c.gaussian == 0.0);
        }
        pinchedSingular += c.singular;
    });
    CHECK(pinchedSingular >= pinched.patchCols() * 9);

    // Hand-made: zero, parallel and non-finite tangents.
    NurbsSample s;
    s.du = {1, 0, 0};
    CHECK(surfaceCurvature(s).singular);  // S_v = 0
    s.dv = {2, 0, 0};
    CHECK(surfaceCurvature(s).singular);  // parallel
    s.dv = {2, 1e-13, 0};
    CHECK(surfaceCurvature(s).singular);  // sine 5e-14
    s.dv = {2, 1e-10, 0};
    CHECK_FALSE(surfaceCurvature(s).singular);
    s.dv = {0, 1e-15, 0};
    CHECK(surfaceCurvature(s).singular);  // a vanishing tangent's noise, perpendicular
    s.dv = {0, 1, 0};
    s.duu = {0, 0, std::nan("")};
    const SurfaceCurvature bad = surfaceCurvature(s);
    CHECK(bad.singular);
    CHECK(noNaN(bad));
    s.duu = {0, 0, 1};
    CHECK_FALSE(surfaceCurvature(s).singular);
    CHECK(surfaceCurvature(s).k1 == Approx(1.0));
}

TEST_CASE("curvature: draft angles follow Rhino's and AutoCAD's convention") {
    const glm::dvec3 pull(0, 0, 1);
    // Facing along the pull: 90; a wall parallel to the pull: 0; facing
    // against it: -90 (an undercut is negative).
    CHECK(draftAngleDegrees({0, 0, 1}, pull) == Approx(90.0));
    CHECK(draftAngleDegrees({0, 0, -1}, pull) == Approx(-90.0));
    CHECK(draftAngleDegrees({1, 0, 0}, pull) == Approx(0.0).margin(1e-12));
    CHECK(draftAngleDegrees({0, -1, 0}, pull) == Approx(0.0).margin(1e-12));
    // A wall leaning back by 3 degrees (its normal 3 degrees up): +3.
    const double three = 3.0 * pi / 180.0;
    CHECK(draftAngleDegrees({std::cos(three), 0, std::sin(three)}, pull) == Approx(3.0));
    CHECK(draftAngleDegrees({0, std::cos(three), -std::sin(three)}, pull) == Approx(-3.0));
    // 90 - the angle between n and d, for a tilted pull and unnormalised vectors.
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 2, 3)), d = glm::normalize(glm::dvec3(-1, 0.5, 2));
    CHECK(draftAngleDegrees(n, d) == Approx(90.0 - degrees(std::acos(glm::dot(n, d)))));
    CHECK(draftAngleDegrees(5.0 * n, 0.1 * d) == Approx(draftAngleDegrees(n, d)));
    // Nearly along the pull it stays accurate (atan2, not acos of a dot).
    CHECK(draftAngleDegrees({1e-9, 0, 1}, pull) == Approx(90.0 - degrees(1e-9)).epsilon(1e-15));
    CHECK(draftAngleDegrees({0, 0, 0}, pull) == 0.0);
}

TEST_CASE("curvature: isophote and zebra values") {
    const glm::dvec3 light = glm::normalize(glm::dvec3(1, 1, 1));
    CHECK(isophote(light, light) == Approx(1.0));
    CHECK(isophote(-light, light) == Approx(-1.0));
    CHECK(isophote({0, 0, 1}, light) == Approx(1.0 / std::sqrt(3.0)));
    // Looking down -z at a face up: the view reflects to +z.
    CHECK(glm::length(reflectView({0, 0, -1}, {0, 0, 1}) - glm::dvec3(0, 0, 1)) <= 1e-15);
    const glm::dvec3 view = glm::normalize(glm::dvec3(1, 0, -1));
    CHECK(glm::length(reflectView(view, {0, 0, 1}) - glm::normalize(glm::dvec3(1, 0, 1))) <= 1e-15);
    // Stripes along x, angles from y toward x cross y = z: r = +z is at 90
    // degrees, a quarter of the bands on; r = +y at 0; r = -z at 270.
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    CHECK(zebraBand(z, -z, x, y, 8) == 2);
    CHECK(zebraBand(z, {0, 1, -1e-9}, x, y, 8) == 0);   // r just above +y
    CHECK(zebraBand(z, {0, -1, -1e-9}, x, y, 8) == 3);  // r just short of -y (180 degrees)
    CHECK(zebraBand(-z, z, x, y, 8) == 6);              // r = -z
    CHECK(zebraBand(z, {0, 1, 1e-9}, x, y, 8) == 7);    // just below +y: the last band
    CHECK(zebraBand(z, x, x, y, 8) == 0);               // r along the axis
    CHECK(zebraBand(z, -z, x, y, 0) == 0);
    // Turning the normal about the stripe axis by a turns r by 2a: bands
    // advance twice as fast as the normal turns.
    for (int k = 0; k < 16; ++k) {
        const double a = (k + 0.5) * pi / 16.0;  // r at 90 degrees + (k + 0.5) / 16 of a turn
        const glm::dvec3 normal = rotate(z, x, a);
        CHECK(zebraBand(normal, -z, x, y, 16) == (k + 4) % 16);
    }
}
