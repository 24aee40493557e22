#include "engine/scene/surface_raycast.h"
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_evaluator.h"
#include "testing/sample_nets.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <random>

using namespace donut;

// The default donut (see tests/engine/surface_test.cpp for the conventions):
// p = (Qx(s) D(t), Qy(s) D(t), Z(t)) with ring signs qx = +,-,-,+ and
// qy = +,+,-,- over rows 0..3, and tube (D, Z) = (2,-2), (6,-2), (6,2), (2,2)
// over cols 0..3. At u = 1/2 the weights are B = (1, 23, 23, 1) / 48 and
// B' = (-1, -5, 5, 1) / 8. Patch row 0, u = 1/2: Qy = (1 + 23 - 23 - 1)/48 =
// 0, Qx = (1 - 23 - 23 + 1)/48 = -11/12, Qx' = 0, Qy' = (-1 - 5 - 5 - 1)/8 =
// -3/2: the -x axis. Patch col 0, v = 1/2: Z = 0, D = (2 + 138 + 138 + 2)/48
// = 35/6, D' = 0, Z' = (2 + 10 + 10 + 2)/8 = 3: the outer equator. Patch col 2
// (cols 2, 3, 0, 1): Z = 0, D = (6 + 46 + 46 + 6)/48 = 13/6: the inner one.

TEST_CASE("raycast: along +x from outside hits the outer equator at -385/72", "[raycast]") {
    const SurfaceRaycaster caster(ControlNet::defaultDonut());
    const auto hit = caster.cast({{-20.0, 0.0, 0.0}, {1.0, 0.0, 0.0}});
    REQUIRE(hit);
    CHECK(hit->refined);
    // x = Qx D = -(11/12)(35/6) = -385/72.
    CHECK(hit->position.x == Approx(-385.0 / 72.0).epsilon(1e-10));
    CHECK(hit->position.y == Approx(0.0).margin(1e-10));
    CHECK(hit->position.z == Approx(0.0).margin(1e-10));
    CHECK(hit->distance == Approx(20.0 - 385.0 / 72.0).epsilon(1e-10));
    CHECK(hit->patch.row == 0);
    CHECK(hit->patch.col == 0);
    CHECK(hit->u == Approx(0.5).epsilon(1e-9));
    CHECK(hit->v == Approx(0.5).epsilon(1e-9));
    // t_u = (Qx' D, Qy' D, 0) = (0, -35/4, 0); t_v = (Qx D', Qy D', Z') = (0, 0, 3).
    CHECK(glm::length(hit->tangentU - glm::dvec3(0.0, -35.0 / 4.0, 0.0)) < 1e-9);
    CHECK(glm::length(hit->tangentV - glm::dvec3(0.0, 0.0, 3.0)) < 1e-9);
}

TEST_CASE("raycast: from the centre along -x hits the inner equator at -143/72", "[raycast]") {
    const SurfaceRaycaster caster(ControlNet::defaultDonut());
    const auto hit = caster.cast({{0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}});
    REQUIRE(hit);
    // x = -(11/12)(13/6) = -143/72, patch (0, 2) at (1/2, 1/2).
    CHECK(hit->position.x == Approx(-143.0 / 72.0).epsilon(1e-10));
    CHECK(hit->patch.row == 0);
    CHECK(hit->patch.col == 2);
    CHECK(hit->u == Approx(0.5).epsilon(1e-9));
    CHECK(hit->v == Approx(0.5).epsilon(1e-9));
}

TEST_CASE("raycast: a ray down through the hole or past the donut misses", "[raycast]") {
    const SurfaceRaycaster caster(ControlNet::defaultDonut());
    CHECK_FALSE(caster.cast({{0.0, 0.0, 20.0}, {0.0, 0.0, -1.0}}));
    CHECK_FALSE(caster.cast({{-20.0, 0.0, 5.0}, {1.0, 0.0, 0.0}}));   // above it
    CHECK_FALSE(caster.cast({{-20.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}}));  // pointing away
}

TEST_CASE("raycast: a patch corner is found across the seam of four patches", "[raycast]") {
    // Patch (0, 0) at (0, 0) is (-128/36, 128/36, -8/6) (hand-derived in
    // tests/engine/surface_test.cpp); come in along its outward normal.
    const ControlNet net = ControlNet::defaultDonut();
    const SurfacePoint corner = evaluateSurface(net, {0, 0}, 0.0, 0.0);
    const glm::dvec3 p(-128.0 / 36.0, 128.0 / 36.0, -8.0 / 6.0);
    REQUIRE(glm::length(corner.position - p) < 1e-12);
    const glm::dvec3 n = glm::normalize(glm::cross(corner.tangentU, corner.tangentV));
    const SurfaceRaycaster caster(net);
    const auto hit = caster.cast({p + 10.0 * n, -n});
    REQUIRE(hit);
    CHECK(hit->refined);
    CHECK(glm::length(hit->position - p) < 1e-9);
    CHECK(hit->distance == Approx(10.0).epsilon(1e-10));
}

TEST_CASE("raycast: hits through camera pixels lie on the ray and on the exact surface", "[raycast]") {
    const ControlNet net = ControlNet::defaultDonut();
    const OrbitCamera camera = OrbitCamera::framing(surfaceBounds(net), 30.0f, 35.0f, 40.0f, 1.0f);
    const SurfaceRaycaster caster(net);
    int hits = 0;
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
            const Ray ray = camera.pixelRay({(i + 0.5f) * 16.0f, (j + 0.5f) * 16.0f}, 256, 256);
            const auto hit = caster.cast(ray);
            if (!hit) continue;
            ++hits;
            const SurfacePoint sp = evaluateSurface(net, hit->patch, hit->u, hit->v);
            CHECK(glm::length(sp.position - hit->position) < 1e-9);
            CHECK(glm::length(ray.origin + hit->distance * ray.direction - hit->position) < 1e-6);
            CHECK(glm::length(sp.tangentU - hit->tangentU) < 1e-9);
            CHECK(hit->u >= 0.0);
            CHECK(hit->u < 1.0);
            CHECK(hit->v >= 0.0);
            CHECK(hit->v < 1.0);
        }
    // The framed donut covers a good part of the image but not all of it.
    CHECK(hits > 40);
    CHECK(hits < 256);
}

namespace {

bool sameHit(const std::optional<SurfaceHit>& a, const std::optional<SurfaceHit>& b) {
    if (a.has_value() != b.has_value()) return false;
    if (!a) return true;
    return a->distance == b->distance && a->position == b->position && a->patch.row == b->patch.row &&
           a->patch.col == b->patch.col && a->u == b->u && a->v == b->v && a->tangentU == b->tangentU &&
           a->tangentV == b->tangentV && a->refined == b->refined;
}

}  // namespace

TEST_CASE("raycast: the hierarchy finds exactly the hit of testing every tile, on random nets", "[raycast]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (const ControlNet& net : {ControlNet::defaultDonut(), randomNet(7, 5, 3), randomNet(16, 24, 9),
                                  wobblyTorus(64, 64), randomNet(40, 40, 21)})
        for (int level : {4, 9}) {
            const SurfaceRaycaster caster(net, level);
            const double far = 3.0 * std::max(net.extent(), 1.0);
            int hits = 0;
            for (int k = 0; k < 300; ++k) {
                // From a random place outside, at a random control point (most hit) or anywhere (many miss).
                const glm::dvec3 origin = far * glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
                const glm::dvec3 target = k % 3 == 0 ? far * glm::dvec3(unit(rng), unit(rng), unit(rng))
                                                     : glm::dvec3(net.point(int(rng() % unsigned(net.pointCount()))));
                const Ray ray{origin, glm::normalize(target - origin)};
                const auto fast = caster.cast(ray), every = caster.castExhaustive(ray);
                INFO(net.rows() << " x " << net.cols() << " net, level " << level << ", ray " << k);
                REQUIRE(sameHit(fast, every));
                hits += fast.has_value();
            }
            CHECK(hits > 30);  // both hits and misses were compared
            CHECK(hits < 300);
        }
}

// Nets of other kinds (issue 36): the exact NURBS path, open where clamped.
TEST_CASE("raycast: the tube preset is hit on its exact circle and missed past its open ends", "[raycast][nurbs]") {
    const SurfaceRaycaster caster(*presetNet("tube"));  // radius 2 about +z, z from -4 to 4
    const auto hit = caster.cast({{20.0, 0.0, 1.0}, {-1.0, 0.0, 0.0}});
    REQUIRE(hit);
    CHECK(hit->refined);
    CHECK(glm::length(hit->position - glm::dvec3(2.0, 0.0, 1.0)) < 1e-6);
    CHECK(hit->distance == Approx(18.0).epsilon(1e-7));
    // Above the open end, and down the axis through both open ends: nothing.
    CHECK_FALSE(caster.cast({{20.0, 0.0, 4.5}, {-1.0, 0.0, 0.0}}));
    CHECK_FALSE(caster.cast({{0.0, 0.0, 20.0}, {0.0, 0.0, -1.0}}));
}

TEST_CASE("raycast: the sheet preset is hit on the dome from below, not on a cell joining its open edges",
          "[raycast][nurbs]") {
    const ControlNet sheet = *presetNet("sheet");  // z = 2 - x^2 / 18 - y^2 / 36 at the points; edges at z <= 0
    const SurfaceRaycaster caster(sheet);
    for (const glm::dvec2 xy : {glm::dvec2(0.0, 0.0), glm::dvec2(1.5, -2.0), glm::dvec2(-4.0, 3.0)}) {
        INFO(xy.x << ", " << xy.y);
        const auto hit = caster.cast({{xy.x, xy.y, -20.0}, {0.0, 0.0, 1.0}});
        REQUIRE(hit);
        CHECK(hit->refined);
        // On the ray, and on the exact surface at the parameters it names.
        CHECK(glm::length(glm::dvec2(hit->position) - xy) < 1e-9);
        const glm::dvec3 exact = evaluateNurbs(sheet, hit->patch, hit->u, hit->v).position;
        CHECK(glm::length(exact - hit->position) < 1e-9);
        CHECK(hit->position.z > 0.5);  // the dome, above every edge
    }
}
