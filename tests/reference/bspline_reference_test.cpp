// The reference evaluation against closed forms and against the engine.
#include "tests/reference/reference_test_support.h"

#include "reference/bspline_reference.h"
#include "reference/poly_data.h"

#include "engine/base/worst_error.h"
#include "engine/surface/cpu_evaluator.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>

#include <random>

using namespace donut;
using namespace donut::reference;

namespace {

using glm::distance;

}  // namespace

TEST_CASE("reference weights form a partition of unity, are non-negative and vanish at the ends", "[reference]") {
    for (int k = 0; k <= 64; ++k) {
        const double t = k / 64.0;
        const CubicWeights w = patchWeights(t);
        double sum = 0.0, derivativeSum = 0.0;
        for (int i = 0; i < 4; ++i) {
            CHECK(w.value[std::size_t(i)] >= 0.0);
            sum += w.value[std::size_t(i)];
            derivativeSum += w.derivative[std::size_t(i)];
        }
        CHECK(sum == Approx(1.0).margin(1e-15));
        CHECK(derivativeSum == Approx(0.0).margin(1e-14));
    }
    // Cubic B-splines: the corner weights are (1, 4, 1, 0) / 6 and the last
    // point has no say at t = 0 (nor the first at t = 1).
    const CubicWeights at0 = patchWeights(0.0), at1 = patchWeights(1.0);
    CHECK(at0.value[0] == Approx(1.0 / 6));
    CHECK(at0.value[1] == Approx(4.0 / 6));
    CHECK(at0.value[2] == Approx(1.0 / 6));
    CHECK(at0.value[3] == 0.0);
    CHECK(at1.value[0] == 0.0);
    CHECK(at1.value[3] == Approx(1.0 / 6));
}

TEST_CASE("reference: the unrolled triangle gives the recursion's weights, and positions from them", "[reference]") {
    for (int k = 0; k <= 97; ++k) {
        const double t = k / 97.0;
        const auto triangle = patchBasis(t);
        const CubicWeights recursion = patchWeights(t);
        for (std::size_t i = 0; i < 4; ++i) CHECK(triangle[i] == Approx(recursion.value[i]).margin(1e-15));
    }
    const ControlNet net = ControlNet::defaultDonut();
    for (const auto& [u, v] : {std::pair{0.0, 0.0}, std::pair{0.3, 0.8}, std::pair{1.0, 0.5}})
        CHECK(distance(evaluatePosition(net, {1, 2}, u, v), evaluate(net, {1, 2}, u, v).position) < 1e-14);
}

TEST_CASE("reference derivatives match central differences of the recursion", "[reference]") {
    constexpr double h = 1e-6;
    for (double t : {0.1, 0.25, 0.5, 0.77, 0.9}) {
        const CubicWeights w = patchWeights(t), lo = patchWeights(t - h), hi = patchWeights(t + h);
        for (std::size_t i = 0; i < 4; ++i)
            CHECK(w.derivative[i] == Approx((hi.value[i] - lo.value[i]) / (2 * h)).margin(1e-8));
    }
}

TEST_CASE("reference reproduces linear functions: a planar net gives its plane", "[reference]") {
    // P(r, c) = origin + r X + c Y is affine in (r, c); cubic B-splines have
    // linear precision, so away from the wrap-around the surface is exactly
    // p(u, v) = P(1 + u, 1 + v) with t_u = X and t_v = Y.
    const glm::dvec3 origin(0.5, -1.0, 2.0), X(1.0, 0.2, 0.5), Y(-0.3, 1.0, 0.25);
    const int rows = 8, cols = 8;
    std::vector<glm::vec3> points;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) points.emplace_back(origin + double(r) * X + double(c) * Y);
    const ControlNet net(rows, cols, points);
    const glm::dvec3 normal = glm::normalize(glm::cross(X, Y));
    for (int pr = 0; pr + 3 < rows; ++pr)
        for (int pc = 0; pc + 3 < cols; ++pc)
            for (double u : {0.0, 0.3, 1.0})
                for (double v : {0.0, 0.6, 1.0}) {
                    const ReferencePoint p = evaluate(net, {pr, pc}, u, v);
                    const glm::dvec3 expected = origin + (pr + 1 + u) * X + (pc + 1 + v) * Y;
                    CHECK(distance(p.position, expected) < 1e-6);
                    CHECK(std::abs(glm::dot(p.position - origin, normal)) < 1e-6);
                    CHECK(distance(p.tangentU, X) < 1e-6);
                    CHECK(distance(p.tangentV, Y) < 1e-6);
                }
}

TEST_CASE("reference commutes with affine maps of the net", "[reference]") {
    const ControlNet net = test::randomNet(6, 5, 7);
    const glm::dmat3 A(1.2, 0.3, -0.4, 0.1, 0.9, 0.2, -0.5, 0.25, 1.5);
    const glm::dvec3 b(3.0, -2.0, 0.5);
    std::vector<glm::vec3> mapped;
    for (const auto& p : net.points()) mapped.emplace_back(A * glm::dvec3(p) + b);
    const ControlNet image(net.rows(), net.cols(), mapped);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        const PatchId patch = net.patch(int(rng() % unsigned(net.patchCount())));
        const double u = unit(rng), v = unit(rng);
        const ReferencePoint p = evaluate(net, patch, u, v), q = evaluate(image, patch, u, v);
        // Tolerances cover rounding the mapped control points to float.
        CHECK(distance(q.position, A * p.position + b) < 1e-5);
        CHECK(distance(q.tangentU, A * p.tangentU) < 1e-5);
        CHECK(distance(q.tangentV, A * p.tangentV) < 1e-5);
    }
}

TEST_CASE("reference agrees with the engine's exact evaluation", "[reference]") {
    for (const auto& net : {ControlNet::defaultDonut(), test::randomNet(7, 5, 1), test::randomNet(4, 11, 2)}) {
        std::mt19937 rng(9);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (int k = 0; k < 300; ++k) {
            const PatchId patch = net.patch(int(rng() % unsigned(net.patchCount())));
            const double u = k < 4 ? double(k % 2) : unit(rng), v = k < 4 ? double(k / 2) : unit(rng);
            const ReferencePoint p = evaluate(net, patch, u, v);
            const SurfacePoint e = evaluateSurface(net, patch, u, v);
            CHECK(distance(p.position, e.position) < 1e-12 * net.extent());
            CHECK(distance(p.tangentU, e.tangentU) < 1e-12 * net.extent());
            CHECK(distance(p.tangentV, e.tangentV) < 1e-12 * net.extent());
        }
    }
}

TEST_CASE("reference is continuous across patch seams, so shared vertices are well defined", "[reference]") {
    const ControlNet net = test::randomNet(5, 6, 4);
    for (int r = 0; r < net.rows(); ++r)
        for (int c = 0; c < net.cols(); ++c)
            for (double t : {0.0, 0.4, 1.0}) {
                const ReferencePoint endU = evaluate(net, {r, c}, 1.0, t), startU = evaluate(net, {r + 1, c}, 0.0, t);
                const ReferencePoint endV = evaluate(net, {r, c}, t, 1.0), startV = evaluate(net, {r, c + 1}, t, 0.0);
                CHECK(distance(endU.position, startU.position) < 1e-12 * net.extent());
                CHECK(distance(endU.tangentU, startU.tangentU) < 1e-12 * net.extent());
                CHECK(distance(endV.position, startV.position) < 1e-12 * net.extent());
                CHECK(distance(endV.tangentV, startV.tangentV) < 1e-12 * net.extent());
            }
}

TEST_CASE("reference exact integrals of the default donut are those of its symmetric shape", "[reference]") {
    // The default donut is symmetric under x -> -x, y -> -y, z -> -z; its
    // volume must be the same for the net mirrored in z (orientation flips).
    const ControlNet net = ControlNet::defaultDonut();
    std::vector<glm::vec3> mirrored;
    for (const auto& p : net.points()) mirrored.emplace_back(p.x, p.y, -p.z);
    const SurfaceIntegrals a = integrate(net), b = integrate(ControlNet(4, 4, mirrored));
    CHECK(a.orientation == 1.0);  // the default net's order points t_u x t_v outward
    CHECK(b.orientation == -1.0);
    CHECK(b.volume == Approx(a.volume).epsilon(1e-12));
    CHECK(b.area == Approx(a.area).epsilon(1e-12));
    // The donut lies inside its net's bounding box [-6, 6]^2 x [-2, 2].
    CHECK(a.volume > 0.0);
    CHECK(a.volume < 12.0 * 12.0 * 4.0);
}

TEST_CASE("reference tessellation is closed and carries its (patch, u, v) and outward normals", "[reference]") {
    for (int level : {2, 3, 9}) {
        const ControlNet net = test::randomNet(5, 4, 3, true);
        const ReferenceTessellation t = tessellate(net, level);
        const SurfaceGrid& g = t.grid;
        REQUIRE(t.polyData->GetNumberOfPoints() == vtkIdType(g.vertexCount()));
        REQUIRE(t.polyData->GetNumberOfPolys() == vtkIdType(g.cellCount()));
        CHECK(t.orientation == -1.0);  // the reversed tube
        auto* patch = vtkIntArray::SafeDownCast(t.polyData->GetPointData()->GetArray(patchArray));
        vtkDataArray* uv = t.polyData->GetPointData()->GetArray(patchUVArray);
        vtkDataArray* normals = t.polyData->GetPointData()->GetNormals();
        REQUIRE(patch != nullptr);
        REQUIRE(uv != nullptr);
        REQUIRE(normals != nullptr);
        for (int ring = 0; ring < g.ringCount(); ++ring)
            for (int tube = 0; tube < g.tubeCount(); ++tube) {
                const auto id = vtkIdType(g.globalIndex(ring, tube));
                double p[3], n[3], at[2];
                t.polyData->GetPoint(id, p);
                normals->GetTuple(id, n);
                uv->GetTuple(id, at);
                const ReferencePoint e = evaluate(net, net.patch(patch->GetValue(id)), at[0], at[1]);
                CHECK(distance(glm::dvec3(p[0], p[1], p[2]), e.position) < 1e-12);
                const glm::dvec3 outward = -glm::normalize(glm::cross(e.tangentU, e.tangentV));
                CHECK(distance(glm::dvec3(n[0], n[1], n[2]), outward) < 1e-12);
            }
    }
}

TEST_CASE("reference samples match the engine's CPU evaluator on every grid vertex", "[reference]") {
    // N = 2 (patch corners only) up to a large N; nets of several sizes.
    for (const auto& net : {ControlNet::defaultDonut(), test::randomNet(7, 5, 21), test::randomNet(9, 4, 22)})
        for (int level : {2, 3, 17, 64, 129}) {
            CAPTURE(net.rows(), net.cols(), level);
            const SurfaceSamples r = referenceSamples(net, level), c = test::cpuSamples(net, level);
            REQUIRE(r.positions.size() == c.positions.size());
            WorstError worst;
            for (std::size_t i = 0; i < r.positions.size(); ++i) {
                worst.add(glm::length(r.positions[i] - c.positions[i]));
                worst.add(glm::length(r.tangentsU[i] - c.tangentsU[i]));
                worst.add(glm::length(r.tangentsV[i] - c.tangentsV[i]));
            }
            CHECK(worst.value() < 1e-5 * net.extent());
        }
}
