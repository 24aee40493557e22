#include "cad/occt_surface.h"

#include "engine/base/error.h"

#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include <fmt/format.h>

#include <algorithm>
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

}  // namespace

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
