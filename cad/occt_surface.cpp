#include "cad/occt_surface.h"

#include "engine/base/error.h"

#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace donut {

namespace {

// One direction in OCCT's terms: distinct knots, their multiplicities, and
// how far donut's point 0 is from OCCT's pole 1.
struct OcctKnots {
    std::vector<double> values;
    std::vector<int> mults;
    int poleShift = 0;
};

// Runs of equal breakpoints, in order.
OcctKnots groupRuns(const std::vector<double>& t, std::size_t first, std::size_t last) {
    OcctKnots k;
    for (std::size_t i = first; i <= last; ++i) {
        if (!k.values.empty() && t[i] == k.values.back())
            ++k.mults.back();
        else
            k.values.push_back(t[i]), k.mults.push_back(1);
    }
    return k;
}

// Periodic: one period t_0 .. t_n; the run at t_0 and the run ending at t_n
// are one knot (t_n is t_0 a period on), of multiplicity f + b - 1, written
// at both ends as OCCT wants. OCCT numbers the poles as if the whole run
// were at the end (f = 1): its pole 1 is donut's point f - 1 (seen by
// tests/cad/occt_surface_test.cpp's seam runs), so a run at the start
// shifts the poles.
OcctKnots periodicKnots(const std::vector<double>& t) {
    const std::size_t n = t.size() - 1;
    std::size_t f = 1, b = 1;
    while (t[f] == t[0]) ++f;
    while (t[n - b] == t[n]) ++b;
    OcctKnots k = groupRuns(t, f, n - b);
    const int seam = int(f + b - 1);
    k.values.insert(k.values.begin(), t[0]);
    k.mults.insert(k.mults.begin(), seam);
    k.values.push_back(t[n]);
    k.mults.push_back(seam);
    k.poleShift = 1 - int(f);
    return k;
}

OcctKnots clampedKnots(const std::vector<double>& t) {
    OcctKnots k = groupRuns(t, 0, t.size() - 1);
    k.mults.front() = k.mults.back() = 4;
    return k;
}

OcctKnots occtKnots(const SplineDirection& direction, int points) {
    const auto t = breakpoints(direction, points);
    return direction.closure == Closure::periodic ? periodicKnots(t) : clampedKnots(t);
}

TColStd_Array1OfReal realArray(const std::vector<double>& values) {
    TColStd_Array1OfReal a(1, int(values.size()));
    for (int i = 0; i < int(values.size()); ++i) a.SetValue(i + 1, values[std::size_t(i)]);
    return a;
}

TColStd_Array1OfInteger intArray(const std::vector<int>& values) {
    TColStd_Array1OfInteger a(1, int(values.size()));
    for (int i = 0; i < int(values.size()); ++i) a.SetValue(i + 1, values[std::size_t(i)]);
    return a;
}

int wrap(int i, int n) { return ((i % n) + n) % n; }

// Donut's breakpoints of an OCCT direction: each knot as often as its
// multiplicity, except that a clamped end is once (donut's ends are clamped
// already) and a periodic one is once at the start, its whole run at the end
// (toOcctSurface's numbering). Uniform knots are donut's "no knots".
std::vector<double> donutKnots(const TColStd_Array1OfReal& knots, const TColStd_Array1OfInteger& mults,
                               bool periodic) {
    const int first = knots.Lower(), last = knots.Upper();
    std::vector<double> t{knots(first)};
    for (int i = first + 1; i < last; ++i) t.insert(t.end(), std::size_t(mults(i)), knots(i));
    t.insert(t.end(), std::size_t(periodic ? mults(first) : 1), knots(last));
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] != double(k)) return t;
    return {};
}

std::string checkOcctDirection(const TColStd_Array1OfReal& knots, const TColStd_Array1OfInteger& mults,
                               bool periodic) {
    for (int i = knots.Lower(); i <= knots.Upper(); ++i) {
        const bool end = i == knots.Lower() || i == knots.Upper();
        if (end && !periodic) continue;  // OCCT clamps every open B-spline: multiplicity 4
        if (mults(i) > maxKnotMultiplicity)
            return fmt::format("knot {:g} has multiplicity {}: at most {} (more splits the surface)", knots(i),
                               mults(i), maxKnotMultiplicity);
    }
    return {};
}

SplineDirection readDirection(const TColStd_Array1OfReal& knots, const TColStd_Array1OfInteger& mults,
                              bool periodic, const std::string& where) {
    if (auto why = checkOcctDirection(knots, mults, periodic); !why.empty()) throw Error(where + ": " + why);
    return {periodic ? Closure::periodic : Closure::clamped, donutKnots(knots, mults, periodic)};
}

// One direction of an OCCT surface as donut reads it: its closure and knots,
// and how many of its poles are the net's (the first ones).
struct ReadDirection {
    SplineDirection direction;
    int points = 0;
};

// The poles of row (col) i and i + n agree, for i = 1 .. 3: the unwrapped
// form of a periodic direction, as IGES (entity 128 has no periodic knots)
// and some STEP writers store one.
bool wrapsAround(const Geom_BSplineSurface& surface, bool alongU, int n) {
    const int others = alongU ? surface.NbVPoles() : surface.NbUPoles();
    const auto pole = [&](int i, int j) { return alongU ? surface.Pole(i, j) : surface.Pole(j, i); };
    const auto weight = [&](int i, int j) { return alongU ? surface.Weight(i, j) : surface.Weight(j, i); };
    for (int i = 1; i <= 3; ++i)
        for (int j = 1; j <= others; ++j)
            if (pole(i, j).Distance(pole(i + n, j)) > 1e-12 * std::max(1.0, pole(i, j).XYZ().Modulus()) ||
                std::abs(weight(i, j) - weight(i + n, j)) > 1e-12 * weight(i, j))
                return false;
    return true;
}

// An open direction whose ends are not clamped (OCCT allows it): read as the
// periodic direction it unwraps, or refused. Donut's t_k is the flat knot
// u_{k+3}, its points the first n of the n + 3 poles.
ReadDirection readUnclamped(const Geom_BSplineSurface& surface, bool alongU, const std::string& where) {
    const TColStd_Array1OfReal& flat = alongU ? surface.UKnotSequence() : surface.VKnotSequence();
    const int poles = alongU ? surface.NbUPoles() : surface.NbVPoles(), n = poles - 3;
    const auto u = [&](int j) { return flat(flat.Lower() + j); };  // u_0 .. u_{poles+3}
    const double period = u(n + 3) - u(3);
    bool periodicKnots = n >= ControlNet::minSize;
    for (int j = 0; periodicKnots && j + n <= poles + 3; ++j)
        periodicKnots = std::abs(u(j + n) - u(j) - period) <= 1e-12 * std::max(1.0, std::abs(period) + std::abs(u(j)));
    if (!periodicKnots || !wrapsAround(surface, alongU, n))
        throw Error(fmt::format("{}: an open direction whose ends are not clamped (end knot multiplicity below 4) and "
                                "that is no periodic one unwrapped: donut reads clamped or periodic directions",
                                where));
    std::vector<double> t;
    for (int k = 0; k <= n; ++k) t.push_back(u(k + 3));
    return {{Closure::periodic, t}, n};
}

ReadDirection readOcctDirection(const Geom_BSplineSurface& surface, bool alongU, const std::string& where) {
    const bool periodic = alongU ? surface.IsUPeriodic() : surface.IsVPeriodic();
    const auto& mults = alongU ? surface.UMultiplicities() : surface.VMultiplicities();
    const int poles = alongU ? surface.NbUPoles() : surface.NbVPoles();
    if (!periodic && (mults(mults.Lower()) != 4 || mults(mults.Upper()) != 4))
        return readUnclamped(surface, alongU, where);
    return {readDirection(alongU ? surface.UKnots() : surface.VKnots(), mults, periodic, where), poles};
}

}  // namespace

ControlNet fromOcctSurface(const Geom_BSplineSurface& surface, const std::string& where) {
    if (surface.UDegree() != 3 || surface.VDegree() != 3)
        throw Error(fmt::format("{}: a B-spline surface of degree {} x {}: donut reads degree 3 (bicubic)", where,
                                surface.UDegree(), surface.VDegree()));
    const ReadDirection u = readOcctDirection(surface, true, where + ": u (OCCT's U)");
    const ReadDirection v = readOcctDirection(surface, false, where + ": v (OCCT's V)");
    const int rows = u.points, cols = v.points;
    if (rows < ControlNet::minSize || rows > ControlNet::maxSize || cols < ControlNet::minSize ||
        cols > ControlNet::maxSize)
        throw Error(fmt::format("{}: {} x {} poles: a net has {} .. {} points each way", where, rows, cols,
                                ControlNet::minSize, ControlNet::maxSize));
    std::vector<glm::vec3> points;
    std::vector<float> weights;
    for (int i = 1; i <= rows; ++i)
        for (int j = 1; j <= cols; ++j) {
            const gp_Pnt& p = surface.Pole(i, j);
            for (const double c : {p.X(), p.Y(), p.Z()})
                if (auto why = checkCoordinate(c); !why.empty())
                    throw Error(fmt::format("{}: pole ({}, {}): {:g} {}", where, i, j, c, why));
            points.emplace_back(float(p.X()), float(p.Y()), float(p.Z()));
            if (surface.IsURational() || surface.IsVRational()) weights.push_back(float(surface.Weight(i, j)));
        }
    try {
        return ControlNet(rows, cols, std::move(points), u.direction, v.direction, std::move(weights));
    } catch (const Error& e) {
        throw Error(fmt::format("{}: {}", where, e.what()));
    }
}

Handle(Geom_BSplineSurface) elevatedToCubic(const Geom_BSplineSurface& surface, const std::string& where) {
    if (surface.UDegree() > 3 || surface.VDegree() > 3)
        throw Error(fmt::format("{}: a B-spline surface of degree {} x {}: donut holds degree 3, and a higher degree "
                                "is lowered only approximately (refused rather than changed)",
                                where, surface.UDegree(), surface.VDegree()));
    Handle(Geom_BSplineSurface) copy = Handle(Geom_BSplineSurface)::DownCast(surface.Copy());
    copy->IncreaseDegree(3, 3);
    return copy;
}

Handle(Geom_BSplineSurface) toOcctSurface(const ControlNet& net) {
    const OcctKnots u = occtKnots(net.uDirection(), net.rows());
    const OcctKnots v = occtKnots(net.vDirection(), net.cols());
    TColgp_Array2OfPnt poles(1, net.rows(), 1, net.cols());
    TColStd_Array2OfReal weights(1, net.rows(), 1, net.cols());
    for (int i = 1; i <= net.rows(); ++i)
        for (int j = 1; j <= net.cols(); ++j) {
            const int index = net.index(wrap(i - 1 - u.poleShift, net.rows()), wrap(j - 1 - v.poleShift, net.cols()));
            const glm::vec3& p = net.point(index);
            poles.SetValue(i, j, gp_Pnt(double(p.x), double(p.y), double(p.z)));
            weights.SetValue(i, j, double(net.weight(index)));
        }
    const bool uPeriodic = net.uDirection().closure == Closure::periodic;
    const bool vPeriodic = net.vDirection().closure == Closure::periodic;
    if (!net.rational())
        return new Geom_BSplineSurface(poles, realArray(u.values), realArray(v.values), intArray(u.mults),
                                       intArray(v.mults), 3, 3, uPeriodic, vPeriodic);
    return new Geom_BSplineSurface(poles, weights, realArray(u.values), realArray(v.values), intArray(u.mults),
                                   intArray(v.mults), 3, 3, uPeriodic, vPeriodic);
}

}  // namespace donut
