#include "engine/adaptive/span_curvature.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <limits>

namespace donut {

namespace {

// bernstein[order][k][m]: the Bernstein coefficients (degree 3 - order) of
// the order-th derivative of N_k over the span, from its power form.
using SpanBernstein = std::array<std::array<std::array<double, 4>, 4>, 4>;

SpanBernstein spanBernstein(const SpanBasis& basis) {
    SpanBernstein b{};
    for (std::size_t k = 0; k < 4; ++k) {
        const auto& p = basis.power[k];
        b[0][k] = {p[0], p[0] + p[1] / 3.0, p[0] + 2.0 * p[1] / 3.0 + p[2] / 3.0, p[0] + p[1] + p[2] + p[3]};
        const double q0 = p[1], q1 = 2.0 * p[2], q2 = 3.0 * p[3];  // N_k', quadratic
        b[1][k] = {q0, q0 + q1 / 2.0, q0 + q1 + q2, 0.0};
        const double l0 = 2.0 * p[2], l1 = 6.0 * p[3];  // N_k'', linear
        b[2][k] = {l0, l0 + l1, 0.0, 0.0};
        b[3][k] = {6.0 * p[3], 0.0, 0.0, 0.0};  // N_k''', constant
    }
    return b;
}

// The largest |xyz| and |w| of a derivative's Bezier coefficients, and the smallest w.
struct Hull {
    double xyz = 0.0, w = 0.0, wMin = std::numeric_limits<double>::infinity();
};

// One patch: its homogeneous points (w (P - centroid), w) and both directions' Bernstein tables.
class SpanPatch {
public:
    SpanPatch(const ControlNet& net, PatchId patch)
        : u_(spanBasis(net.uDirection(), net.rows(), net.patchRowSpan(patch.row))),
          v_(spanBasis(net.vDirection(), net.cols(), net.patchColSpan(patch.col))), bu_(spanBernstein(u_)),
          bv_(spanBernstein(v_)) {
        const int row = net.patchRowSpan(patch.row), col = net.patchColSpan(patch.col);
        glm::dvec3 centroid(0.0);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) centroid += glm::dvec3(net.at(row + i, col + j)) / 16.0;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                const int index = net.index(row + i, col + j);
                const double w = double(net.weight(index));
                const glm::dvec3 p = glm::dvec3(net.point(index)) - centroid;
                h_[std::size_t(i)][std::size_t(j)] = glm::dvec4(w * p, w);
                reach_ = std::max(reach_, glm::length(p));
                wMin_ = std::min(wMin_, w);
            }
    }

    // The derivative of order a in u and b in v, over its (4 - a) x (4 - b) Bezier coefficients.
    Hull hull(int a, int b) const {
        Hull out;
        for (int m = 0; m <= 3 - a; ++m)
            for (int n = 0; n <= 3 - b; ++n) {
                glm::dvec4 c(0.0);
                for (std::size_t i = 0; i < 4; ++i)
                    for (std::size_t j = 0; j < 4; ++j)
                        c += bu_[std::size_t(a)][i][std::size_t(m)] * bv_[std::size_t(b)][j][std::size_t(n)] * h_[i][j];
                out.xyz = std::max(out.xyz, glm::length(glm::dvec3(c)));
                out.w = std::max(out.w, std::abs(c.w));
                out.wMin = std::min(out.wMin, c.w);
            }
        return out;
    }

    // The lengths of the exact second derivatives of the patch at (u, v) (the quotient rule where rational).
    PatchCurvature secondAt(double u, double v, bool rational) const {
        const SpanWeights su = evaluateSpanBasis(u_, u), sv = evaluateSpanBasis(v_, v);
        glm::dvec4 a(0.0), au(0.0), av(0.0), auu(0.0), auv(0.0), avv(0.0);
        for (std::size_t i = 0; i < 4; ++i)
            for (std::size_t j = 0; j < 4; ++j) {
                const glm::dvec4& p = h_[i][j];
                a += su.value[i] * sv.value[j] * p;
                au += su.first[i] * sv.value[j] * p;
                av += su.value[i] * sv.first[j] * p;
                auu += su.second[i] * sv.value[j] * p;
                auv += su.first[i] * sv.first[j] * p;
                avv += su.value[i] * sv.second[j] * p;
            }
        if (!rational) return {glm::length(glm::dvec3(auu)), glm::length(glm::dvec3(auv)), glm::length(glm::dvec3(avv))};
        const double w = a.w;
        const glm::dvec3 s = glm::dvec3(a) / w, su1 = (glm::dvec3(au) - au.w * s) / w, sv1 = (glm::dvec3(av) - av.w * s) / w;
        return {glm::length((glm::dvec3(auu) - 2.0 * au.w * su1 - auu.w * s) / w),
                glm::length((glm::dvec3(auv) - au.w * sv1 - av.w * su1 - auv.w * s) / w),
                glm::length((glm::dvec3(avv) - 2.0 * av.w * sv1 - avv.w * s) / w)};
    }

    double reach() const { return reach_; }  // the largest |P - centroid|: S - centroid is within it
    double smallestWeight() const { return wMin_; }

private:
    SpanBasis u_, v_;
    SpanBernstein bu_, bv_;
    std::array<std::array<glm::dvec4, 4>, 4> h_{};
    double reach_ = 0.0, wMin_ = std::numeric_limits<double>::infinity();
};

// Bounds of |S| and its derivatives to third order for S = A / W, from A = W S differentiated:
// A_u = W_u S + W S_u, A_uu = W_uu S + 2 W_u S_u + W S_uu, A_uv = W_uv S + W_u S_v + W_v S_u + W S_uv,
// A_uuu = W_uuu S + 3 W_uu S_u + 3 W_u S_uu + W S_uuu,
// A_uuv = W_uuv S + W_uu S_v + 2 W_uv S_u + 2 W_u S_uv + W_v S_uu + W S_uuv (and the same with u, v
// swapped); each term bounded by its hull, W from below.
struct RationalBounds {
    PatchCurvature second;
    double uuu = 0.0, uuv = 0.0, uvv = 0.0, vvv = 0.0;
};
RationalBounds rationalBounds(const SpanPatch& patch) {
    const double w = std::max(patch.hull(0, 0).wMin, patch.smallestWeight());
    const double s = patch.reach();
    const Hull u = patch.hull(1, 0), v = patch.hull(0, 1);
    const Hull uu = patch.hull(2, 0), uv = patch.hull(1, 1), vv = patch.hull(0, 2);
    const double su = (u.xyz + u.w * s) / w, sv = (v.xyz + v.w * s) / w;
    RationalBounds b;
    b.second = {(uu.xyz + 2.0 * u.w * su + uu.w * s) / w, (uv.xyz + u.w * sv + v.w * su + uv.w * s) / w,
                (vv.xyz + 2.0 * v.w * sv + vv.w * s) / w};
    const double suu = b.second.uu, suv = b.second.uv, svv = b.second.vv;
    const Hull uuu = patch.hull(3, 0), uuv = patch.hull(2, 1), uvv = patch.hull(1, 2), vvv = patch.hull(0, 3);
    b.uuu = (uuu.xyz + uuu.w * s + 3.0 * uu.w * su + 3.0 * u.w * suu) / w;
    b.vvv = (vvv.xyz + vvv.w * s + 3.0 * vv.w * sv + 3.0 * v.w * svv) / w;
    b.uuv = (uuv.xyz + uuv.w * s + uu.w * sv + 2.0 * uv.w * su + 2.0 * u.w * suv + v.w * suu) / w;
    b.uvv = (uvv.xyz + uvv.w * s + vv.w * su + 2.0 * uv.w * sv + 2.0 * v.w * suv + u.w * svv) / w;
    return b;
}
PatchCurvature rationalBound(const SpanPatch& patch) { return rationalBounds(patch).second; }

}  // namespace

PatchCurvature spanPatchCurvature(const ControlNet& net, PatchId id) {
    const SpanPatch patch(net, id);
    if (net.rational()) return rationalBound(patch);
    return {patch.hull(2, 0).xyz, patch.hull(1, 1).xyz, patch.hull(0, 2).xyz};
}

LocalCurvature spanLocalCurvature(const ControlNet& net, PatchId id) {
    const SpanPatch patch(net, id);
    LocalCurvature out;
    out.patch = net.rational() ? rationalBound(patch)
                               : PatchCurvature{patch.hull(2, 0).xyz, patch.hull(1, 1).xyz, patch.hull(0, 2).xyz};
    // Each square: the exact second derivatives at its centre plus half its side times the third
    // derivatives' bounds (as adaptive_levels.cpp does for the seed), never above the patch's bound.
    double uuu = patch.hull(3, 0).xyz, uuv = patch.hull(2, 1).xyz, uvv = patch.hull(1, 2).xyz,
           vvv = patch.hull(0, 3).xyz;
    if (net.rational()) {
        const RationalBounds b = rationalBounds(patch);
        uuu = b.uuu, uuv = b.uuv, uvv = b.uvv, vvv = b.vvv;
    }
    const double half = 0.5 / localCells;
    for (int a = 0; a < localCells; ++a)
        for (int b = 0; b < localCells; ++b) {
            const PatchCurvature at = patch.secondAt((a + 0.5) / localCells, (b + 0.5) / localCells, net.rational());
            out.cells.push_back({std::min(out.patch.uu, at.uu + half * (uuu + uuv)),
                                 std::min(out.patch.uv, at.uv + half * (uuv + uvv)),
                                 std::min(out.patch.vv, at.vv + half * (uvv + vvv))});
        }
    return out;
}

}  // namespace donut
