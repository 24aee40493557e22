// The NURBS reference against judges of its own: the closed-form uniform
// cubic basis, the Cox-de Boor recursion, the textbook end conditions of
// clamped and multiple-knot curves, circles and the torus, and finite
// differences.
#include "reference/nurbs_reference.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace donut::reference;

namespace {

// The uniform cubic B-spline basis and its derivatives, written out.
double uniformBasis(int i, double u) {
    switch (i) {
        case 0: return (1 - u) * (1 - u) * (1 - u) / 6;
        case 1: return (3 * u * u * u - 6 * u * u + 4) / 6;
        case 2: return (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6;
        default: return u * u * u / 6;
    }
}

double uniformBasisD1(int i, double u) {
    switch (i) {
        case 0: return -(1 - u) * (1 - u) / 2;
        case 1: return (9 * u * u - 12 * u) / 6;
        case 2: return (-9 * u * u + 6 * u + 3) / 6;
        default: return u * u / 2;
    }
}

double uniformBasisD2(int i, double u) {
    switch (i) {
        case 0: return 1 - u;
        case 1: return 3 * u - 2;
        case 2: return -3 * u + 1;
        default: return u;
    }
}

using glm::distance;

glm::dvec3 randomPoint(std::mt19937& random) {
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    const double x = coordinate(random), y = coordinate(random), z = coordinate(random);
    return {x, y, z};
}

NurbsNet randomNet(int rows, int cols, std::mt19937& random, bool rational) {
    NurbsNet net;
    net.rows = rows;
    net.cols = cols;
    std::uniform_real_distribution<double> weight(0.5, 2.0);
    for (int i = 0; i < rows * cols; ++i) {
        net.points.push_back(randomPoint(random));
        if (rational) net.weights.push_back(weight(random));
    }
    return net;
}

glm::dvec3& pointAt(NurbsNet& net, int r, int c) { return net.points[std::size_t(r * net.cols + c)]; }
glm::dvec3 pointAt(const NurbsNet& net, int r, int c) { return net.points[std::size_t(r * net.cols + c)]; }
double weightAt(const NurbsNet& net, int r, int c) {
    return net.weights.empty() ? 1.0 : net.weights[std::size_t(r * net.cols + c)];
}

struct WeightedPoint {
    glm::dvec3 position{0.0};
    double weight = 1.0;  // a curve point's: its homogeneous weight sum N_i w_i
};

// A rational curve sum N_i w_i P_i / sum N_i w_i by the Cox-de Boor
// recursion, `point(i)` giving the i-th unwrapped point and weight.
WeightedPoint coxDeBoorCurve(const std::vector<double>& knots, int basisCount, double t, int knotSpan,
                             const std::function<WeightedPoint(int)>& point) {
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (int i = 0; i < basisCount; ++i) {
        const WeightedPoint p = point(i);
        const double n = nurbsBasis(knots, i, t, knotSpan);
        sum += n * p.weight * p.position;
        weight += n * p.weight;
    }
    return {sum / weight, weight};
}

// Row r of the net as a curve in v (the v direction's knots), at global v on
// textbook knot span `knotSpan`: its point and homogeneous weight.
WeightedPoint rowCurve(const NurbsNet& net, int r, double v, int knotSpan) {
    const std::vector<double> knots = fullKnotVector(net.v, net.cols);
    const int basisCount = net.v.periodic ? net.cols + 3 : net.cols;
    return coxDeBoorCurve(knots, basisCount, v, knotSpan, [&](int j) {
        const int c = j % net.cols;
        return WeightedPoint{pointAt(net, r, c), weightAt(net, r, c)};
    });
}

WeightedPoint colCurve(const NurbsNet& net, int c, double u, int knotSpan) {
    const std::vector<double> knots = fullKnotVector(net.u, net.rows);
    const int basisCount = net.u.periodic ? net.rows + 3 : net.rows;
    return coxDeBoorCurve(knots, basisCount, u, knotSpan, [&](int i) {
        const int r = i % net.rows;
        return WeightedPoint{pointAt(net, r, c), weightAt(net, r, c)};
    });
}

// The message of the std::invalid_argument `f` throws ("" when it does not).
std::string refusal(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

using Catch::Matchers::Contains;

std::vector<double> localSamples() { return {0.0, 0.125, 0.3, 0.5, 0.71, 0.9, 1.0}; }

}  // namespace

TEST_CASE("nurbs reference: the full knot vectors follow u_j = t_{j-3}", "[nurbs_reference]") {
    // Uniform periodic, 4 points: t_k = k extended with period 4.
    const std::vector<double> periodic = fullKnotVector({true, {}}, 4);
    REQUIRE(periodic.size() == 11);
    for (std::size_t j = 0; j < periodic.size(); ++j) CHECK(periodic[j] == double(j) - 3.0);
    // Uniform clamped, 5 points: 2 spans, the ends 4 times.
    CHECK(fullKnotVector({false, {}}, 5) == std::vector<double>{0, 0, 0, 0, 1, 2, 2, 2, 2});
    // Non-uniform periodic, 5 points, T = 4: t_{-3..-1} = t_{2..4} - 4, t_{6..8} = t_{1..3} + 4.
    CHECK(fullKnotVector({true, {1, 1.5, 2, 3.5, 4, 5}}, 5) ==
          std::vector<double>{-2, -0.5, 0, 1, 1.5, 2, 3.5, 4, 5, 5.5, 6, 7.5});
    CHECK(fullKnotVector({false, {-1, 0.5, 0.5, 2}}, 6) == std::vector<double>{-1, -1, -1, -1, 0.5, 0.5, 2, 2, 2, 2});
    CHECK(nurbsSpanCount({true, {}}, 7) == 7);
    CHECK(nurbsSpanCount({false, {}}, 7) == 4);
    CHECK(nurbsBreakpoints({false, {}}, 6) == std::vector<double>{0, 1, 2, 3});
}

TEST_CASE("nurbs reference: Cox-de Boor on uniform knots is the closed-form cubic basis", "[nurbs_reference]") {
    const int n = 5;
    const std::vector<double> knots = fullKnotVector({true, {}}, n);
    for (int s = 0; s < n; ++s)
        for (int k = 0; k <= 16; ++k) {
            const double x = k / 16.0, t = s + x;
            double sum = 0.0;
            for (int i = 0; i < n + 3; ++i) {
                const double value = nurbsBasis(knots, i, t, s + 3);
                sum += value;
                const int local = i - s;
                if (local >= 0 && local <= 3)
                    CHECK(value == Approx(uniformBasis(local, x)).margin(1e-15));
                else
                    CHECK(value == 0.0);
            }
            CHECK(sum == Approx(1.0).margin(1e-15));
        }
    // The span's end from the left: (0, 1, 4, 1) / 6.
    CHECK(nurbsBasis(knots, 0, 1.0, 3) == 0.0);
    CHECK(nurbsBasis(knots, 1, 1.0, 3) == Approx(1.0 / 6));
    CHECK(nurbsBasis(knots, 2, 1.0, 3) == Approx(4.0 / 6));
    CHECK(nurbsBasis(knots, 3, 1.0, 3) == Approx(1.0 / 6));
}

TEST_CASE("nurbs reference: non-uniform basis is a non-negative partition of unity", "[nurbs_reference]") {
    const std::vector<double> knots = fullKnotVector({false, {0, 0.3, 0.3, 0.3, 1.2, 2.0}}, 8);
    for (int span = 3; span < 8; ++span) {
        if (knots[std::size_t(span)] == knots[std::size_t(span) + 1]) continue;
        for (int k = 0; k <= 10; ++k) {
            const double a = knots[std::size_t(span)], b = knots[std::size_t(span) + 1];
            const double t = a + k / 10.0 * (b - a);
            double sum = 0.0;
            for (int i = 0; i < 8; ++i) {
                const double value = nurbsBasis(knots, i, t, span);
                CHECK(value >= 0.0);
                sum += value;
            }
            CHECK(sum == Approx(1.0).margin(1e-14));
        }
    }
}

TEST_CASE("nurbs reference: the evaluator's basis (A2.3) is the Cox-de Boor basis, periodic points wrapped",
          "[nurbs_reference]") {
    // One point of the net is (1, 0, 0), the others 0: the surface's x is the
    // tensor basis of that point (periodic: basis j and j + n both belong to it).
    NurbsNet net;
    net.rows = 6;
    net.cols = 5;
    net.u = {false, {0, 0.5, 0.5, 1.7}};
    net.v = {true, {0, 0.3, 1.1, 1.1, 2.0, 2.6}};
    const std::vector<double> ku = fullKnotVector(net.u, net.rows), kv = fullKnotVector(net.v, net.cols);
    const std::vector<double> tu = nurbsBreakpoints(net.u, net.rows), tv = nurbsBreakpoints(net.v, net.cols);
    for (const auto& [a, b] : std::vector<std::pair<int, int>>{{0, 0}, {2, 4}, {5, 1}, {3, 3}}) {
        net.points.assign(30, glm::dvec3(0.0));
        net.points[std::size_t(a * net.cols + b)] = {1, 0, 0};
        for (int su = 0; su < 3; ++su)
            for (int sv = 0; sv < 5; ++sv) {
                if (tu[std::size_t(su)] == tu[std::size_t(su) + 1] || tv[std::size_t(sv)] == tv[std::size_t(sv) + 1])
                    continue;
                for (double lu : localSamples())
                    for (double lv : {0.0, 0.4, 1.0}) {
                        const double u = (1 - lu) * tu[std::size_t(su)] + lu * tu[std::size_t(su) + 1];
                        const double v = (1 - lv) * tv[std::size_t(sv)] + lv * tv[std::size_t(sv) + 1];
                        double nv = nurbsBasis(kv, b, v, sv + 3);
                        if (b < 3) nv += nurbsBasis(kv, b + 5, v, sv + 3);
                        const double expected = nurbsBasis(ku, a, u, su + 3) * nv;
                        const NurbsPoint p = evaluateNurbsSpan(net, su, sv, lu, lv);
                        CHECK(p.position.x == Approx(expected).margin(1e-14));
                    }
            }
    }
}

TEST_CASE("nurbs reference: uniform periodic non-rational spans are the closed-form uniform patches",
          "[nurbs_reference]") {
    std::mt19937 random(20240611);
    const NurbsNet net = randomNet(5, 7, random, false);
    for (int r = 0; r < net.rows; ++r)
        for (int c = 0; c < net.cols; ++c)
            for (double u : localSamples())
                for (double v : localSamples()) {
                    NurbsPoint expected;
                    for (int i = 0; i < 4; ++i)
                        for (int j = 0; j < 4; ++j) {
                            const glm::dvec3 p = pointAt(net, (r + i) % net.rows, (c + j) % net.cols);
                            expected.position += uniformBasis(i, u) * uniformBasis(j, v) * p;
                            expected.du += uniformBasisD1(i, u) * uniformBasis(j, v) * p;
                            expected.dv += uniformBasis(i, u) * uniformBasisD1(j, v) * p;
                            expected.duu += uniformBasisD2(i, u) * uniformBasis(j, v) * p;
                            expected.duv += uniformBasisD1(i, u) * uniformBasisD1(j, v) * p;
                            expected.dvv += uniformBasis(i, u) * uniformBasisD2(j, v) * p;
                        }
                    const NurbsPoint got = evaluateNurbsSpan(net, r, c, u, v);
                    CHECK(distance(got.position, expected.position) < 1e-12);
                    CHECK(distance(got.du, expected.du) < 1e-12);
                    CHECK(distance(got.dv, expected.dv) < 1e-12);
                    CHECK(distance(got.duu, expected.duu) < 1e-12);
                    CHECK(distance(got.duv, expected.duv) < 1e-12);
                    CHECK(distance(got.dvv, expected.dvv) < 1e-12);
                    // The global entry: the same point at (r + u, c + v); local 1
                    // is the next span's 0, whose position and first and second
                    // derivatives agree (C2).
                    const NurbsPoint global = evaluateNurbs(net, r + u, c + v);
                    CHECK(distance(global.position, expected.position) < 1e-12);
                    CHECK(distance(global.du, expected.du) < 1e-12);
                    CHECK(distance(global.dvv, expected.dvv) < 1e-12);
                }
}

TEST_CASE("nurbs reference: a clamped net interpolates its corners and end rows and is tangent to the end legs",
          "[nurbs_reference]") {
    std::mt19937 random(7);
    for (const bool rational : {false, true}) {
        CAPTURE(rational);
        NurbsNet net = randomNet(6, 5, random, rational);
        net.u = {false, {0, 0.4, 1.3, 2}};
        net.v = {false, {-1, 0.5, 1}};
        const int lastR = net.rows - 1, lastC = net.cols - 1;
        const double u0 = 0, u1 = 2, v0 = -1, v1 = 1;
        CHECK(distance(evaluateNurbs(net, u0, v0).position, pointAt(net, 0, 0)) < 1e-14);
        CHECK(distance(evaluateNurbs(net, u1, v0).position, pointAt(net, lastR, 0)) < 1e-14);
        CHECK(distance(evaluateNurbs(net, u0, v1).position, pointAt(net, 0, lastC)) < 1e-14);
        CHECK(distance(evaluateNurbs(net, u1, v1).position, pointAt(net, lastR, lastC)) < 1e-14);

        // The boundary curves are the end rows' (cols') clamped B-splines,
        // by Cox-de Boor over the same knots, whatever the other points are.
        const auto movedExcept = [&](const std::function<bool(int, int)>& kept) {
            NurbsNet moved = net;
            for (int r = 0; r < net.rows; ++r)
                for (int c = 0; c < net.cols; ++c)
                    if (!kept(r, c)) pointAt(moved, r, c) += randomPoint(random);
            return moved;
        };
        const std::vector<double> tu = nurbsBreakpoints(net.u, net.rows), tv = nurbsBreakpoints(net.v, net.cols);
        for (const int c : {0, lastC}) {
            const NurbsNet moved = movedExcept([c](int, int col) { return col == c; });
            const int sv = c == 0 ? 0 : 1;
            const double lv = c == 0 ? 0 : 1;
            for (int s = 0; s < 3; ++s)
                for (double l : localSamples()) {
                    const double u = (1 - l) * tu[std::size_t(s)] + l * tu[std::size_t(s) + 1];
                    const glm::dvec3 expected = colCurve(net, c, u, s + 3).position;
                    CHECK(distance(evaluateNurbsSpan(net, s, sv, l, lv).position, expected) < 1e-14);
                    CHECK(distance(evaluateNurbsSpan(moved, s, sv, l, lv).position, expected) < 1e-14);
                }
        }
        for (const int r : {0, lastR}) {
            const NurbsNet moved = movedExcept([r](int row, int) { return row == r; });
            const int su = r == 0 ? 0 : 2;
            const double lu = r == 0 ? 0 : 1;
            for (int s = 0; s < 2; ++s)
                for (double l : localSamples()) {
                    const double v = (1 - l) * tv[std::size_t(s)] + l * tv[std::size_t(s) + 1];
                    const glm::dvec3 expected = rowCurve(net, r, v, s + 3).position;
                    CHECK(distance(evaluateNurbsSpan(net, su, s, lu, l).position, expected) < 1e-14);
                    CHECK(distance(evaluateNurbsSpan(moved, su, s, lu, l).position, expected) < 1e-14);
                }
        }

        // End derivatives (The NURBS Book, eq. 4.9): C'(t_0) = 3 / (t_1 - t_0)
        // w_1 / w_0 (P_1 - P_0) and C'(t_S) = 3 / (t_S - t_{S-1}) w_{n-2} /
        // w_{n-1} (P_{n-1} - P_{n-2}); leg(end, next) = 3 / width w_next /
        // w_end (P_end - P_next), the derivative at the far end, minus it at the start.
        const auto legU = [&](int end, int next, int c, double width) {
            return 3.0 / width * weightAt(net, next, c) / weightAt(net, end, c) *
                   (pointAt(net, end, c) - pointAt(net, next, c));
        };
        const auto legV = [&](int r, int end, int next, double width) {
            return 3.0 / width * weightAt(net, r, next) / weightAt(net, r, end) *
                   (pointAt(net, r, end) - pointAt(net, r, next));
        };
        const NurbsPoint c00 = evaluateNurbs(net, u0, v0), c11 = evaluateNurbs(net, u1, v1);
        const NurbsPoint c10 = evaluateNurbs(net, u1, v0), c01 = evaluateNurbs(net, u0, v1);
        CHECK(distance(c00.du, -legU(0, 1, 0, 0.4)) < 1e-12);
        CHECK(distance(c00.dv, -legV(0, 0, 1, 1.5)) < 1e-12);
        CHECK(distance(c11.du, legU(lastR, lastR - 1, lastC, 0.7)) < 1e-12);
        CHECK(distance(c11.dv, legV(lastR, lastC, lastC - 1, 0.5)) < 1e-12);
        CHECK(distance(c10.du, legU(lastR, lastR - 1, 0, 0.7)) < 1e-12);
        CHECK(distance(c10.dv, -legV(lastR, 0, 1, 1.5)) < 1e-12);
        CHECK(distance(c01.du, -legU(0, 1, lastC, 0.4)) < 1e-12);
        CHECK(distance(c01.dv, legV(0, lastC, lastC - 1, 0.5)) < 1e-12);

        // Along a whole non-rational end row, du is 3 / (t_1 - t_0) times the
        // difference of the first two rows' curves.
        if (!rational)
            for (double l : localSamples()) {
                const double v = (1 - l) * tv[0] + l * tv[1];
                const glm::dvec3 leg = rowCurve(net, 1, v, 3).position - rowCurve(net, 0, v, 3).position;
                CHECK(distance(evaluateNurbsSpan(net, 0, 0, 0, l).du, 3.0 / 0.4 * leg) < 1e-12);
            }
    }
}

namespace {

// The unit circle from 4 degree-elevated rational quadratic quarter arcs,
// written from the angles: arc k's Bezier points are 3k+2 .. 3k+5 (mod 12),
// for the breakpoints 0,0,0,1,1,1,2,2,2,3,3,3,4.
void unitCirclePoints(std::vector<glm::dvec3>& points, std::vector<double>& weights) {
    points.assign(12, glm::dvec3(0.0));
    weights.assign(12, 1.0);
    const double pi = std::acos(-1.0), w = std::cos(pi / 4);
    for (int k = 0; k < 4; ++k) {
        const double a = k * pi / 2, b = a + pi / 2, m = a + pi / 4;
        const glm::dvec3 p0(std::cos(a), std::sin(a), 0), p2(std::cos(b), std::sin(b), 0);
        const glm::dvec3 p1 = glm::dvec3(std::cos(m), std::sin(m), 0) / w;  // the tangents' crossing
        points[std::size_t(3 * k + 2) % 12] = p0;
        points[std::size_t(3 * k + 3) % 12] = (p0 + 2 * w * p1) / (1 + 2 * w);
        points[std::size_t(3 * k + 4) % 12] = (2 * w * p1 + p2) / (1 + 2 * w);
        weights[std::size_t(3 * k + 3) % 12] = weights[std::size_t(3 * k + 4) % 12] = (1 + 2 * w) / 3;
    }
}

// A circle net `circle` (rows) extruded along z over 4 clamped cols.
NurbsNet cylinder(const std::vector<glm::dvec3>& circle, const std::vector<double>& weights, NurbsDirection u) {
    NurbsNet net;
    net.rows = int(circle.size());
    net.cols = 4;
    net.u = std::move(u);
    net.v = {false, {}};
    for (std::size_t r = 0; r < circle.size(); ++r)
        for (int c = 0; c < 4; ++c) {
            net.points.push_back(circle[r] + glm::dvec3(0, 0, c));
            net.weights.push_back(weights[r]);
        }
    return net;
}

// On the unit circle (about z): |p|^2 = 1, so p . p_u = 0 and p . p_uu + |p_u|^2 = 0.
void checkOnUnitCircle(const NurbsPoint& p) {
    const glm::dvec3 xy(p.position.x, p.position.y, 0), du(p.du.x, p.du.y, 0), duu(p.duu.x, p.duu.y, 0);
    CHECK(std::abs(glm::length(xy) - 1.0) < 1e-13);
    CHECK(std::abs(glm::dot(xy, du)) < 1e-12 * glm::length(du));
    CHECK(std::abs(glm::dot(xy, duu) + glm::dot(du, du)) < 1e-12 * glm::dot(du, du));
}

}  // namespace

TEST_CASE("nurbs reference: rational quarter and full circles lie on the circle", "[nurbs_reference]") {
    SECTION("a quarter circle, one clamped span") {
        const double w = std::sqrt(0.5);
        const glm::dvec3 p0(1, 0, 0), p1(1, 1, 0), p2(0, 1, 0);
        const NurbsNet net = cylinder({p0, (p0 + 2 * w * p1) / (1 + 2 * w), (2 * w * p1 + p2) / (1 + 2 * w), p2},
                                      {1, (1 + 2 * w) / 3, (1 + 2 * w) / 3, 1}, {false, {}});
        for (int k = 0; k <= 32; ++k)
            for (double v : {0.0, 0.5, 1.0}) checkOnUnitCircle(evaluateNurbs(net, k / 32.0, v));
        CHECK(distance(evaluateNurbs(net, 0, 0).position, p0) < 1e-15);
        CHECK(distance(evaluateNurbs(net, 1, 0).position, p2) < 1e-15);
        // Symmetric about the diagonal: the middle is at 45 degrees.
        CHECK(distance(evaluateNurbs(net, 0.5, 0).position, glm::dvec3(w, w, 0)) < 1e-15);
    }
    SECTION("a full periodic circle of 4 arcs, 12 points, triple knots") {
        std::vector<glm::dvec3> points;
        std::vector<double> weights;
        unitCirclePoints(points, weights);
        const NurbsNet net = cylinder(points, weights, {true, {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4}});
        for (const int span : {2, 5, 8, 11})
            for (int k = 0; k <= 16; ++k) checkOnUnitCircle(evaluateNurbsSpan(net, span, 0, k / 16.0, 0.3));
        for (int k = -40; k <= 80; ++k) {
            const double u = k / 10.0 + 0.013;
            const NurbsPoint p = evaluateNurbs(net, u, 0.5);
            checkOnUnitCircle(p);
            CHECK(distance(p.position, evaluateNurbs(net, u + 4, 0.5).position) < 1e-13);  // period 4
        }
        // Each unit of u is a quarter turn, counter-clockwise from +x.
        CHECK(distance(evaluateNurbs(net, 0, 0).position, glm::dvec3(1, 0, 0)) < 1e-15);
        CHECK(distance(evaluateNurbs(net, 1, 0).position, glm::dvec3(0, 1, 0)) < 1e-15);
        CHECK(distance(evaluateNurbs(net, 2, 0).position, glm::dvec3(-1, 0, 0)) < 1e-15);
        CHECK(distance(evaluateNurbs(net, 3, 0).position, glm::dvec3(0, -1, 0)) < 1e-15);
    }
}

TEST_CASE("nurbs reference: torusDistance", "[nurbs_reference]") {
    CHECK(torusDistance({4, 0, 0}, 3, 1) == Approx(0.0).margin(1e-15));
    CHECK(torusDistance({0, -2, 0}, 3, 1) == Approx(0.0).margin(1e-15));
    CHECK(torusDistance({0, 3, 1}, 3, 1) == Approx(0.0).margin(1e-15));
    CHECK(torusDistance({3, 0, 0}, 3, 1) == Approx(1.0));     // the tube's centre circle
    CHECK(torusDistance({0, 0, 0}, 3, 1) == Approx(2.0));     // the centre
    CHECK(torusDistance({0, 3, 3}, 3, 1) == Approx(2.0));     // above the tube
    CHECK(torusDistance({6, 8, 0}, 3, 1) == Approx(6.0));     // 10 from the axis
}

TEST_CASE("nurbs reference: the exact torus lies on the torus and du x dv points out of it", "[nurbs_reference]") {
    const double R = 3.0, r = 1.0;
    const NurbsNet net = exactTorusReference(R, r);
    REQUIRE(net.rows == 12);
    REQUIRE(net.cols == 12);
    const auto checkPoint = [&](const NurbsPoint& p) {
        CHECK(torusDistance(p.position, R, r) < 1e-12 * (R + r));
        const glm::dvec3 axisward(p.position.x, p.position.y, 0);
        const glm::dvec3 tubeCentre = R * glm::normalize(axisward);
        const glm::dvec3 normal = glm::cross(p.du, p.dv);
        REQUIRE(glm::length(normal) > 1e-6);
        // Exactly radial from the tube's centre, outward.
        CHECK(glm::dot(glm::normalize(normal), glm::normalize(p.position - tubeCentre)) > 1 - 1e-12);
        // u counter-clockwise about +z.
        CHECK(p.position.x * p.du.y - p.position.y * p.du.x > 0);
    };
    for (const int su : {2, 5, 8, 11})
        for (const int sv : {2, 5, 8, 11})
            for (int i = 0; i <= 8; ++i)
                for (int j = 0; j <= 8; ++j) checkPoint(evaluateNurbsSpan(net, su, sv, i / 8.0, j / 8.0));
    for (int k = 0; k < 200; ++k) checkPoint(evaluateNurbs(net, -3.0 + 0.047 * k, 9.5 - 0.061 * k));
    // The parameterisation the header states.
    CHECK(distance(evaluateNurbs(net, 0, 0).position, glm::dvec3(R + r, 0, 0)) < 1e-14);
    CHECK(distance(evaluateNurbs(net, 1, 0).position, glm::dvec3(0, R + r, 0)) < 1e-14);
    CHECK(distance(evaluateNurbs(net, 0, 1).position, glm::dvec3(R, 0, r)) < 1e-14);
    CHECK(distance(evaluateNurbs(net, 0, 2).position, glm::dvec3(R - r, 0, 0)) < 1e-14);
    CHECK(distance(evaluateNurbs(net, 0, 3).position, glm::dvec3(R, 0, -r)) < 1e-14);
    const NurbsPoint start = evaluateNurbs(net, 0, 0);
    CHECK(start.du.y > 0);
    CHECK(start.dv.z > 0);
    CHECK(glm::dot(glm::cross(start.du, start.dv), glm::dvec3(1, 0, 0)) > 0);
}

namespace {

// Central differences: first derivatives from positions, second from first
// derivatives, relative 1e-6, at parameters at least 0.1 span from a knot
// (or at a simple knot, where the surface is C2) so h = 1e-4 never crosses
// a change of polynomial that would spoil the difference.
void checkFiniteDifferences(const NurbsNet& net, double u, double v, bool secondToo) {
    CAPTURE(u, v);
    const double h = 1e-4;
    const NurbsPoint p = evaluateNurbs(net, u, v);
    const NurbsPoint up = evaluateNurbs(net, u + h, v), um = evaluateNurbs(net, u - h, v);
    const NurbsPoint vp = evaluateNurbs(net, u, v + h), vm = evaluateNurbs(net, u, v - h);
    const auto close = [](const glm::dvec3& difference, const glm::dvec3& exact) {
        return glm::length(difference - exact) <= 1e-6 * std::max(glm::length(exact), 1e-2);
    };
    CHECK(close((up.position - um.position) / (2 * h), p.du));
    CHECK(close((vp.position - vm.position) / (2 * h), p.dv));
    if (!secondToo) return;
    CHECK(close((up.du - um.du) / (2 * h), p.duu));
    CHECK(close((vp.dv - vm.dv) / (2 * h), p.dvv));
    CHECK(close((vp.du - vm.du) / (2 * h), p.duv));
    CHECK(close((up.dv - um.dv) / (2 * h), p.duv));
}

}  // namespace

TEST_CASE("nurbs reference: derivatives agree with central differences on rational nets", "[nurbs_reference]") {
    SECTION("a random non-uniform rational net, clamped u, periodic v") {
        std::mt19937 random(99);
        NurbsNet net = randomNet(6, 7, random, true);
        net.u = {false, {0, 0.7, 1.5, 2.6}};
        net.v = {true, {0.2, 0.9, 1.4, 2.5, 3.1, 3.8, 4.9, 5.5}};
        const std::vector<double> tu = nurbsBreakpoints(net.u, net.rows), tv = nurbsBreakpoints(net.v, net.cols);
        for (std::size_t su = 0; su + 1 < tu.size(); ++su)
            for (std::size_t sv = 0; sv + 1 < tv.size(); ++sv)
                for (double lu : {0.15, 0.5, 0.85})
                    for (double lv : {0.15, 0.5, 0.85})
                        checkFiniteDifferences(net, (1 - lu) * tu[su] + lu * tu[su + 1],
                                               (1 - lv) * tv[sv] + lv * tv[sv + 1], true);
        // Across the periodic seam v = t_0 = t_n and at simple interior knots.
        for (double u : {0.3, 1.1, 2.2}) {
            checkFiniteDifferences(net, u, 0.2, false);
            checkFiniteDifferences(net, u, 5.5, false);
            checkFiniteDifferences(net, u, 2.5, false);
            const NurbsPoint a = evaluateNurbs(net, u, 1.0), b = evaluateNurbs(net, u, 1.0 + 5.3),
                             c = evaluateNurbs(net, u, 1.0 - 2 * 5.3);
            CHECK(distance(a.position, b.position) < 1e-12);
            CHECK(distance(a.duv, c.duv) < 1e-10);
        }
    }
    SECTION("the exact torus") {
        const NurbsNet net = exactTorusReference(2.0, 0.5);
        for (double u : {0.1, 0.5, 1.37, 2.9, 3.6})
            for (double v : {0.2, 0.5, 1.81, 2.25, 3.9}) checkFiniteDifferences(net, u, v, true);
    }
}

TEST_CASE("nurbs reference: a triple interior knot passes through its control row, C0 only", "[nurbs_reference]") {
    std::mt19937 random(31);
    NurbsNet net = randomNet(7, 5, random, true);
    net.u = {false, {0, 1, 1, 1, 2}};  // spans 0 = [0, 1] (points 0..3), 3 = [1, 2] (points 3..6)
    net.v = {true, {}};
    NurbsNet moved = net;
    for (const int r : {0, 1, 2, 4, 5, 6})
        for (int c = 0; c < net.cols; ++c) pointAt(moved, r, c) += randomPoint(random);
    for (int sv = 0; sv < net.cols; ++sv)
        for (double lv : localSamples()) {
            const double v = sv + lv;
            const WeightedPoint q2 = rowCurve(net, 2, v, sv + 3), q3 = rowCurve(net, 3, v, sv + 3),
                                q4 = rowCurve(net, 4, v, sv + 3);
            const NurbsPoint left = evaluateNurbsSpan(net, 0, sv, 1.0, lv);
            const NurbsPoint right = evaluateNurbsSpan(net, 3, sv, 0.0, lv);
            CHECK(distance(left.position, q3.position) < 1e-14);
            CHECK(distance(right.position, q3.position) < 1e-14);
            CHECK(distance(evaluateNurbsSpan(moved, 0, sv, 1.0, lv).position, q3.position) < 1e-14);
            // The rational Bezier end derivatives of the homogeneous columns.
            const glm::dvec3 fromLeft = 3.0 * q2.weight / q3.weight * (q3.position - q2.position);
            const glm::dvec3 fromRight = 3.0 * q4.weight / q3.weight * (q4.position - q3.position);
            CHECK(distance(left.du, fromLeft) < 1e-12);
            CHECK(distance(right.du, fromRight) < 1e-12);
            CHECK(distance(left.du, right.du) > 1e-3);
            // Along the knot line both sides share the row's curve and its v derivatives.
            CHECK(distance(left.dv, right.dv) < 1e-12);
            // The global entry takes the span on the knot's right.
            CHECK(distance(evaluateNurbs(net, 1.0, v).du, fromRight) < 1e-12);
        }
    CHECK_THAT(refusal([&] { evaluateNurbsSpan(net, 1, 0, 0.5, 0.5); }), Contains("span 1 is empty"));
}

TEST_CASE("nurbs reference: the domain's right end belongs to the last non-empty span", "[nurbs_reference]") {
    std::mt19937 random(5);
    NurbsNet net = randomNet(5, 6, random, true);
    net.u = {true, {0, 1, 2, 3, 3, 3}};  // periodic: the last two spans are empty
    net.v = {false, {0, 1, 2, 2}};       // clamped: not allowed to repeat the end...
    CHECK_THAT(refusal([&] { evaluateNurbs(net, 0, 0); }), Contains("clamped end"));
    net.v = {false, {0, 1, 2.5, 3}};
    const NurbsPoint end = evaluateNurbs(net, 3, 3), fromSpans = evaluateNurbsSpan(net, 2, 2, 1, 1);
    CHECK(distance(end.position, fromSpans.position) < 1e-14);
    CHECK(distance(end.du, fromSpans.du) < 1e-12);
    CHECK(distance(end.duu, fromSpans.duu) < 1e-10);
    CHECK(distance(end.dvv, fromSpans.dvv) < 1e-10);
}

TEST_CASE("nurbs reference: bad input is refused with what and why", "[nurbs_reference]") {
    NurbsNet good;
    good.rows = 4;
    good.cols = 5;
    good.points.assign(20, glm::dvec3(0.5));
    good.weights.assign(20, 1.0);
    REQUIRE(refusal([&] { evaluateNurbs(good, 0.5, 0.5); }).empty());
    const auto refusalOf = [&](const std::function<void(NurbsNet&)>& spoil) {
        NurbsNet net = good;
        spoil(net);
        return refusal([&] { evaluateNurbs(net, 0.5, 0.5); });
    };
    CHECK_THAT(refusalOf([](NurbsNet& n) {
                   n.rows = 3;
                   n.points.resize(15);
                   n.weights.resize(15);
               }),
               Contains("u (rows)") && Contains("3 control points") && Contains("at least 4"));
    CHECK_THAT(refusalOf([](NurbsNet& n) {
                   n.cols = 2;
                   n.points.resize(8);
                   n.weights.resize(8);
               }),
               Contains("v (cols)") && Contains("at least 4"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.points.pop_back(); }),
               Contains("19 control points") && Contains("rows * cols = 20"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.weights.pop_back(); }),
               Contains("19 weights") && Contains("one per point"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.weights[7] = 0; }),
               Contains("weight of point (1, 2)") && Contains("not positive"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.weights[0] = -1; }),
               Contains("weight of point (0, 0)") && Contains("not positive"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.weights[19] = std::nan(""); }),
               Contains("weight of point (3, 4)") && Contains("not finite"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.weights[3] = std::numeric_limits<double>::infinity(); }),
               Contains("not finite"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.points[13].y = std::nan(""); }),
               Contains("control point (2, 3)") && Contains("not finite"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.u.knots = {0, 1, 2, 3}; }),
               Contains("u (rows)") && Contains("4 knots") && Contains("need 5"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.u = {false, {0, 1, 2}}; }),
               Contains("3 knots") && Contains("clamped") && Contains("need 2"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.v.knots = {0, 1, 0.5, 2, 3, 4}; }),
               Contains("v (cols) knots decrease") && Contains("t_2 = 0.5 < t_1 = 1"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.v.knots = {0, 1, std::nan(""), 2, 3, 4}; }),
               Contains("v (cols) knot t_2") && Contains("not finite"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.v.knots = {0, 1, 1, 1, 1, 2}; }),
               Contains("knot 1 has multiplicity 4") && Contains("at most 3"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.v.knots = {0, 0, 1, 2, 2, 2}; }),
               Contains("multiplicity 4") && Contains("seam"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.v.knots = {1, 1, 1, 1, 1, 1}; }),
               Contains("v (cols)") && Contains("empty domain"));
    CHECK_THAT(refusalOf([](NurbsNet& n) { n.u = {false, {2, 2}}; }), Contains("empty domain"));
    CHECK_THAT(refusalOf([](NurbsNet& n) {
                   n.rows = 8;
                   n.points.resize(40);
                   n.weights.resize(40, 1.0);
                   n.u = {false, {0, 1, 1, 1, 1, 2}};
               }),
               Contains("multiplicity 4") && Contains("interior"));
    CHECK_THAT(refusalOf([](NurbsNet& n) {
                   n.rows = 6;
                   n.points.resize(30);
                   n.weights.resize(30, 1.0);
                   n.u = {false, {0, 0, 1, 2}};
               }),
               Contains("u (rows) clamped end knot repeated") && Contains("t_0 = t_1"));

    NurbsNet clamped = good;
    clamped.u = {false, {0, 2}};
    CHECK_THAT(refusal([&] { evaluateNurbs(clamped, 2.5, 0); }),
               Contains("u (rows) parameter 2.5") && Contains("outside the clamped domain [0, 2]"));
    CHECK_THAT(refusal([&] { evaluateNurbs(good, 0, std::nan("")); }),
               Contains("v (cols) parameter") && Contains("not finite"));
    CHECK_THAT(refusal([&] { evaluateNurbsSpan(good, 4, 0, 0, 0); }),
               Contains("u (rows) span 4 out of range") && Contains("4 spans"));
    CHECK_THAT(refusal([&] { evaluateNurbsSpan(good, 0, -1, 0, 0); }), Contains("v (cols) span -1 out of range"));
    CHECK_THAT(refusal([&] { evaluateNurbsSpan(good, 0, 0, 1.5, 0); }),
               Contains("local parameter 1.5 is outside [0, 1]"));
    CHECK_THAT(refusal([&] { evaluateNurbsSpan(good, 0, 0, 0, std::nan("")); }), Contains("outside [0, 1]"));
    NurbsNet repeated = good;
    repeated.v.knots = {0, 1, 1, 2, 3, 4};
    CHECK_THAT(refusal([&] { evaluateNurbsSpan(repeated, 0, 1, 0, 0); }), Contains("v (cols) span 1 is empty"));

    CHECK_THAT(refusal([] { exactTorusReference(1, 2); }), Contains("torus radii") && Contains("0 < r < R"));
    CHECK_THAT(refusal([] { exactTorusReference(1, 0); }), Contains("0 < r < R"));
    CHECK_THAT(refusal([] { exactTorusReference(std::numeric_limits<double>::infinity(), 1); }), Contains("0 < r < R"));
    const std::vector<double> knots = fullKnotVector({false, {}}, 4);
    CHECK_THAT(refusal([&] { nurbsBasis(knots, 4, 0.5, 3); }), Contains("basis index 4 out of range"));
    CHECK_THAT(refusal([&] { nurbsBasis(knots, 0, 0.5, 7); }), Contains("knot span 7 out of range"));
}
