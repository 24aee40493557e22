#include "reference/nurbs_reference.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace donut::reference {

namespace {

constexpr int degree = 3;
constexpr int maxDerivative = 2;  // position, first and second derivatives

std::string digits17(double x) {
    std::ostringstream out;
    out << std::setprecision(17) << x;
    return out.str();
}

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument("NURBS reference: " + what); }

// One direction, resolved once per evaluation: its breakpoints and full knots.
struct Direction {
    const char* name = "";  // "u (rows)" or "v (cols)", for messages
    bool periodic = true;
    int pointCount = 0;
    std::vector<double> breaks;  // t_0 .. t_S
    std::vector<double> full;    // u_0 .. (see fullKnotVector)
    int basisCount() const { return periodic ? pointCount + degree : pointCount; }
    int spanCount() const { return int(breaks.size()) - 1; }
    // Basis function b belongs to point b (periodic: the unwrapped P_{n+i} = P_i).
    int pointOf(int basis) const { return periodic ? basis % pointCount : basis; }
};

void checkPointCount(int pointCount, const char* name) {
    if (pointCount < degree + 1)
        refuse(std::string(name) + ": " + std::to_string(pointCount) +
               " control points, a cubic needs at least 4 in each direction");
}

std::string knotName(const char* name, int k) { return std::string(name) + " knot t_" + std::to_string(k); }

void checkKnotOrder(const std::vector<double>& t, const char* name) {
    for (std::size_t k = 0; k < t.size(); ++k)
        if (!std::isfinite(t[k])) refuse(knotName(name, int(k)) + " = " + digits17(t[k]) + " is not finite");
    for (std::size_t k = 1; k < t.size(); ++k)
        if (t[k] < t[k - 1])
            refuse(name + std::string(" knots decrease: t_") + std::to_string(k) + " = " + digits17(t[k]) + " < t_" +
                   std::to_string(k - 1) + " = " + digits17(t[k - 1]));
}

void checkMultiplicity(const std::map<double, int>& counts, const char* name, const char* where) {
    for (const auto& [value, count] : counts)
        if (count > degree)
            refuse(std::string(name) + " knot " + digits17(value) + " has multiplicity " + std::to_string(count) + where +
                   ", a cubic allows at most 3 (the surface would come apart)");
}

// Periodic: t_n is t_0 again, so a run at the end adds to the run at the start.
void checkPeriodicMultiplicity(const std::vector<double>& t, const char* name) {
    const std::size_t n = t.size() - 1;
    std::map<double, int> counts;
    for (std::size_t k = 0; k < n; ++k) ++counts[t[k] == t[n] ? t[0] : t[k]];
    checkMultiplicity(counts, name, " (periodic, counted across the seam t_n = t_0)");
}

// Clamped: the ends already have multiplicity 4 in the full vector; a repeated
// end would make the first (last) basis function vanish.
void checkClampedMultiplicity(const std::vector<double>& t, const char* name) {
    const std::size_t last = t.size() - 1;
    if (t[1] == t[0])
        refuse(std::string(name) + " clamped end knot repeated: t_0 = t_1 = " + digits17(t[0]) +
               ", the clamped end already has multiplicity 4");
    if (t[last - 1] == t[last])
        refuse(std::string(name) + " clamped end knot repeated: t_" + std::to_string(last - 1) + " = t_" +
               std::to_string(last) + " = " + digits17(t[last]) + ", the clamped end already has multiplicity 4");
    std::map<double, int> counts;
    for (std::size_t k = 1; k < last; ++k) ++counts[t[k]];
    checkMultiplicity(counts, name, " (interior)");
}

std::vector<double> breakpointsOf(const NurbsDirection& direction, int pointCount, const char* name) {
    checkPointCount(pointCount, name);
    const int spans = direction.periodic ? pointCount : pointCount - degree;
    if (direction.knots.empty()) {
        std::vector<double> t(std::size_t(spans) + 1);
        for (std::size_t k = 0; k < t.size(); ++k) t[k] = double(k);
        return t;
    }
    if (int(direction.knots.size()) != spans + 1)
        refuse(std::string(name) + ": " + std::to_string(direction.knots.size()) + " knots for " +
               std::to_string(pointCount) + (direction.periodic ? " periodic" : " clamped") + " points, need " +
               std::to_string(spans + 1) + " (spans + 1, spans = " +
               (direction.periodic ? "points" : "points - 3") + ")");
    const std::vector<double>& t = direction.knots;
    checkKnotOrder(t, name);
    if (!(t.back() > t.front()))
        refuse(std::string(name) + ": empty domain, t_0 = t_" + std::to_string(spans) + " = " + digits17(t.front()));
    if (direction.periodic)
        checkPeriodicMultiplicity(t, name);
    else
        checkClampedMultiplicity(t, name);
    return t;
}

std::vector<double> fullKnotsOf(const std::vector<double>& t, bool periodic) {
    const int spans = int(t.size()) - 1;
    std::vector<double> full;
    if (periodic) {
        // u_j = t_{j-3}, t_{k+n} = t_k + T, for j = 0 .. n + 6.
        const int n = spans;
        const double period = t[std::size_t(n)] - t[0];
        for (int j = 0; j < n + 7; ++j) {
            const int k = j - degree;  // -3 .. n + 3
            if (k < 0)
                full.push_back(t[std::size_t(k + n)] - period);
            else if (k > n)
                full.push_back(t[std::size_t(k - n)] + period);
            else
                full.push_back(t[std::size_t(k)]);
        }
    } else {
        // n + 4 knots: t_0 four times, t_1 .. t_{S-1}, t_S four times.
        for (int j = 0; j < degree; ++j) full.push_back(t.front());
        full.insert(full.end(), t.begin(), t.end());
        for (int j = 0; j < degree; ++j) full.push_back(t.back());
    }
    return full;
}

Direction resolve(const NurbsDirection& direction, int pointCount, const char* name) {
    Direction d;
    d.name = name;
    d.periodic = direction.periodic;
    d.pointCount = pointCount;
    d.breaks = breakpointsOf(direction, pointCount, name);
    d.full = fullKnotsOf(d.breaks, d.periodic);
    return d;
}

constexpr const char* uName = "u (rows)";
constexpr const char* vName = "v (cols)";

double weightAt(const NurbsNet& net, int r, int c) {
    return net.weights.empty() ? 1.0 : net.weights[std::size_t(r) * std::size_t(net.cols) + std::size_t(c)];
}

std::string pointName(const NurbsNet& net, std::size_t index) {
    return "(" + std::to_string(index / std::size_t(net.cols)) + ", " + std::to_string(index % std::size_t(net.cols)) +
           ")";
}

void checkNetArrays(const NurbsNet& net) {
    const std::size_t count = std::size_t(net.rows) * std::size_t(net.cols);
    if (net.points.size() != count)
        refuse(std::to_string(net.points.size()) + " control points for a " + std::to_string(net.rows) + " x " +
               std::to_string(net.cols) + " net, need rows * cols = " + std::to_string(count));
    if (!net.weights.empty() && net.weights.size() != count)
        refuse(std::to_string(net.weights.size()) + " weights for " + std::to_string(count) +
               " control points, need one per point (or none for all 1)");
    for (std::size_t i = 0; i < count; ++i) {
        const glm::dvec3& p = net.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            refuse("control point " + pointName(net, i) + " is not finite");
    }
    for (std::size_t i = 0; i < net.weights.size(); ++i) {
        const double w = net.weights[i];
        if (!std::isfinite(w)) refuse("weight of point " + pointName(net, i) + " = " + digits17(w) + " is not finite");
        if (w <= 0.0)
            refuse("weight of point " + pointName(net, i) + " = " + digits17(w) +
                   " is not positive (weights must be > 0)");
    }
}

// FindSpan (A2.1) on the textbook vector: the k with u_k <= t < u_{k+1},
// except that the domain's right end belongs to the last non-empty span.
int findKnotSpan(const Direction& d, double t) {
    const std::vector<double>& u = d.full;
    const int end = d.basisCount();  // u[end] is the domain's right end
    if (t >= u[std::size_t(end)]) {
        int k = end - 1;
        while (u[std::size_t(k)] == u[std::size_t(k) + 1]) --k;
        return k;
    }
    int low = degree, high = end;
    int mid = (low + high) / 2;
    while (t < u[std::size_t(mid)] || t >= u[std::size_t(mid) + 1]) {
        if (t < u[std::size_t(mid)])
            high = mid;
        else
            low = mid;
        mid = (low + high) / 2;
    }
    return mid;
}

// A global parameter inside the domain: periodic ones wrap modulo T.
double domainParameter(const Direction& d, double t) {
    if (!std::isfinite(t)) refuse(std::string(d.name) + " parameter " + digits17(t) + " is not finite");
    const double first = d.breaks.front(), last = d.breaks.back();
    if (t >= first && t <= last) return t;
    if (!d.periodic)
        refuse(std::string(d.name) + " parameter " + digits17(t) + " is outside the clamped domain [" + digits17(first) +
               ", " + digits17(last) + "]");
    const double period = last - first;
    double wrapped = first + std::fmod(t - first, period);
    if (wrapped < first) wrapped += period;
    return std::min(wrapped, last);
}

// ders[k][j] = the k-th derivative of N_{span-3+j}(t), j = 0..3, k = 0..2:
// DersBasisFuns (A2.3) as in the book.
using BasisDerivatives = std::array<std::array<double, degree + 1>, maxDerivative + 1>;

BasisDerivatives dersBasisFuns(const std::vector<double>& u, int span, double t) {
    constexpr int p = degree, n = maxDerivative;
    const auto knot = [&](int j) { return u[std::size_t(j)]; };
    double ndu[p + 1][p + 1] = {};  // upper triangle: basis values; lower: knot differences
    double left[p + 1] = {}, right[p + 1] = {};
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = t - knot(span + 1 - j);
        right[j] = knot(span + j) - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    BasisDerivatives ders{};
    for (int j = 0; j <= p; ++j) ders[0][std::size_t(j)] = ndu[j][p];
    for (int r = 0; r <= p; ++r) {
        double a[2][p + 1] = {};
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= n; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = r - 1 <= pk ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders[std::size_t(k)][std::size_t(r)] = d;
            std::swap(s1, s2);
        }
    }
    double factor = p;  // p! / (p - k)!
    for (int k = 1; k <= n; ++k) {
        for (auto& value : ders[std::size_t(k)]) value *= factor;
        factor *= p - k;
    }
    return ders;
}

// Surface at (u, v) on the textbook knot spans (spanU, spanV): the
// derivatives of the homogeneous net (A3.6 on (w P, w)), then the quotient
// rule RatSurfaceDerivs (A4.4).
NurbsPoint surfaceAt(const NurbsNet& net, const Direction& du, int spanU, double u, const Direction& dv, int spanV,
                     double v) {
    const BasisDerivatives nu = dersBasisFuns(du.full, spanU, u);
    const BasisDerivatives nv = dersBasisFuns(dv.full, spanV, v);
    constexpr int d = maxDerivative;
    glm::dvec3 aders[d + 1][d + 1] = {};  // derivatives of sum N N w P
    double wders[d + 1][d + 1] = {};      // derivatives of sum N N w
    for (int i = 0; i <= degree; ++i) {
        const int r = du.pointOf(spanU - degree + i);
        for (int j = 0; j <= degree; ++j) {
            const int c = dv.pointOf(spanV - degree + j);
            const double w = weightAt(net, r, c);
            const glm::dvec3 wp = w * net.points[std::size_t(r) * std::size_t(net.cols) + std::size_t(c)];
            for (int k = 0; k <= d; ++k)
                for (int l = 0; l <= d - k; ++l) {
                    const double b = nu[std::size_t(k)][std::size_t(i)] * nv[std::size_t(l)][std::size_t(j)];
                    aders[k][l] += b * wp;
                    wders[k][l] += b * w;
                }
        }
    }
    constexpr double binomial[d + 1][d + 1] = {{1, 0, 0}, {1, 1, 0}, {1, 2, 1}};
    glm::dvec3 skl[d + 1][d + 1] = {};
    for (int k = 0; k <= d; ++k)
        for (int l = 0; l <= d - k; ++l) {
            glm::dvec3 value = aders[k][l];
            for (int j = 1; j <= l; ++j) value -= binomial[l][j] * wders[0][j] * skl[k][l - j];
            for (int i = 1; i <= k; ++i) {
                value -= binomial[k][i] * wders[i][0] * skl[k - i][l];
                glm::dvec3 mixed(0.0);
                for (int j = 1; j <= l; ++j) mixed += binomial[l][j] * wders[i][j] * skl[k - i][l - j];
                value -= binomial[k][i] * mixed;
            }
            skl[k][l] = value / wders[0][0];
        }
    NurbsPoint out;
    out.position = skl[0][0];
    out.du = skl[1][0];
    out.dv = skl[0][1];
    out.duu = skl[2][0];
    out.duv = skl[1][1];
    out.dvv = skl[0][2];
    return out;
}

// The global parameter of span s at `local`, exact at both ends (local 1
// gives t_{s+1} itself, so the span's own polynomial is evaluated there).
double spanParameter(const Direction& d, int span, double local) {
    if (span < 0 || span >= d.spanCount())
        refuse(std::string(d.name) + " span " + std::to_string(span) + " out of range, the direction has " +
               std::to_string(d.spanCount()) + " spans");
    if (!(local >= 0.0 && local <= 1.0))
        refuse(std::string(d.name) + " local parameter " + digits17(local) + " is outside [0, 1]");
    const double a = d.breaks[std::size_t(span)], b = d.breaks[std::size_t(span) + 1];
    if (!(b > a))
        refuse(std::string(d.name) + " span " + std::to_string(span) + " is empty (t_" + std::to_string(span) +
               " = t_" + std::to_string(span + 1) + " = " + digits17(a) + "), it has no surface to evaluate");
    return (1.0 - local) * a + local * b;
}

double coxDeBoor(const std::vector<double>& u, int i, int p, double t, int span) {
    if (p == 0) return i == span ? 1.0 : 0.0;
    const auto knot = [&](int j) { return u[std::size_t(j)]; };
    double value = 0.0;
    if (const double width = knot(i + p) - knot(i); width > 0.0)
        value += (t - knot(i)) / width * coxDeBoor(u, i, p - 1, t, span);
    if (const double width = knot(i + p + 1) - knot(i + 1); width > 0.0)
        value += (knot(i + p + 1) - t) / width * coxDeBoor(u, i + 1, p - 1, t, span);
    return value;
}

// The unit circle as 4 rational cubic quarter arcs, counter-clockwise from
// +x: arc k (angles k..k+1 quarter turns) has the Bezier points 3k+2 ..
// 3k+5 (mod 12), matching the breakpoints 0,0,0,1,1,1,2,2,2,3,3,3,4 whose
// span 3k+2 is [k, k+1].
struct CirclePoint {
    glm::dvec2 position{0.0};
    double weight = 1.0;
};

std::array<CirclePoint, 12> unitCircle() {
    const glm::dvec2 axes[4] = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}};
    const double w = std::sqrt(0.5);  // the quadratic quarter arc's middle weight
    std::array<CirclePoint, 12> circle;
    for (int k = 0; k < 4; ++k) {
        const glm::dvec2 p0 = axes[k], p2 = axes[(k + 1) % 4];
        const glm::dvec2 p1 = p0 + p2;  // the corner of the square
        // Degree elevation of (P0, 1), (w P1, w), (P2, 1) in homogeneous form.
        circle[std::size_t(3 * k + 2) % 12] = {p0, 1.0};
        circle[std::size_t(3 * k + 3) % 12] = {(p0 + 2.0 * w * p1) / (1.0 + 2.0 * w), (1.0 + 2.0 * w) / 3.0};
        circle[std::size_t(3 * k + 4) % 12] = {(2.0 * w * p1 + p2) / (1.0 + 2.0 * w), (1.0 + 2.0 * w) / 3.0};
    }
    return circle;
}

}  // namespace

void validateNurbsNet(const NurbsNet& net) {
    checkPointCount(net.rows, uName);
    checkPointCount(net.cols, vName);
    checkNetArrays(net);
    breakpointsOf(net.u, net.rows, uName);
    breakpointsOf(net.v, net.cols, vName);
}

int nurbsSpanCount(const NurbsDirection& direction, int pointCount) {
    checkPointCount(pointCount, "direction");
    return direction.periodic ? pointCount : pointCount - degree;
}

std::vector<double> nurbsBreakpoints(const NurbsDirection& direction, int pointCount) {
    return breakpointsOf(direction, pointCount, "direction");
}

std::vector<double> fullKnotVector(const NurbsDirection& direction, int pointCount) {
    return fullKnotsOf(breakpointsOf(direction, pointCount, "direction"), direction.periodic);
}

double nurbsBasis(const std::vector<double>& fullKnots, int i, double t, int knotSpan) {
    const int count = int(fullKnots.size());
    if (i < 0 || i + degree + 1 >= count)
        refuse("basis index " + std::to_string(i) + " out of range for " + std::to_string(count) +
               " knots (N_{i,3} needs u_i .. u_{i+4})");
    if (knotSpan < 0 || knotSpan + 1 >= count)
        refuse("knot span " + std::to_string(knotSpan) + " out of range for " + std::to_string(count) + " knots");
    return coxDeBoor(fullKnots, i, degree, t, knotSpan);
}

NurbsPoint evaluateNurbs(const NurbsNet& net, double u, double v) {
    validateNurbsNet(net);
    const Direction du = resolve(net.u, net.rows, uName), dv = resolve(net.v, net.cols, vName);
    const double tu = domainParameter(du, u), tv = domainParameter(dv, v);
    return surfaceAt(net, du, findKnotSpan(du, tu), tu, dv, findKnotSpan(dv, tv), tv);
}

NurbsPoint evaluateNurbsSpan(const NurbsNet& net, int spanU, int spanV, double localU, double localV) {
    validateNurbsNet(net);
    const Direction du = resolve(net.u, net.rows, uName), dv = resolve(net.v, net.cols, vName);
    const double tu = spanParameter(du, spanU, localU), tv = spanParameter(dv, spanV, localV);
    // Breakpoint span s is the textbook knot span s + 3.
    return surfaceAt(net, du, spanU + degree, tu, dv, spanV + degree, tv);
}

double torusDistance(glm::dvec3 p, double majorRadius, double minorRadius) {
    const double fromAxis = std::sqrt(p.x * p.x + p.y * p.y);
    return std::abs(std::hypot(fromAxis - majorRadius, p.z) - minorRadius);
}

NurbsNet exactTorusReference(double majorRadius, double minorRadius) {
    if (!std::isfinite(majorRadius) || !std::isfinite(minorRadius) || !(minorRadius > 0.0) ||
        !(majorRadius > minorRadius))
        refuse("torus radii R = " + digits17(majorRadius) + ", r = " + digits17(minorRadius) +
               ": a ring torus needs finite 0 < r < R");
    const std::array<CirclePoint, 12> circle = unitCircle();
    NurbsNet net;
    net.rows = net.cols = 12;
    const std::vector<double> knots = {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4};
    net.u = {true, knots};
    net.v = {true, knots};
    for (const CirclePoint& ring : circle)  // rows: azimuth about +z
        for (const CirclePoint& tube : circle) {
            // The tube's circle in the (distance from the axis, z) half plane,
            // starting outside and rising; revolved by the ring's circle.
            const double fromAxis = majorRadius + minorRadius * tube.position.x;
            net.points.emplace_back(fromAxis * ring.position.x, fromAxis * ring.position.y,
                                    minorRadius * tube.position.y);
            net.weights.push_back(ring.weight * tube.weight);
        }
    return net;
}

}  // namespace donut::reference
