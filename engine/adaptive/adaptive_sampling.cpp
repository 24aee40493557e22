#include "engine/adaptive/adaptive_sampling.h"

#include "engine/surface/basis.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace donut {

UniformGridTest::UniformGridTest(const ControlNet& net, int patch, int density) : density_(density) {
    const PatchId id = net.patch(patch);
    exact_.resize(std::size_t(density + 1) * std::size_t(density + 1));
    if (!net.uniformPeriodic()) {
        span_.emplace(net, id);
        return;
    }
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) c_[std::size_t(i)][std::size_t(j)] = glm::dvec3(net.at(id.row + i, id.col + j));
}

bool UniformGridTest::meets(LevelRequest n, double tolerance) {
    const int K = density_;
    const int su = n.u - 1, sv = n.v - 1;
    if (span_) {
        spanRows_.resize(std::size_t(K * su + 1));
        for (int a = 0; a <= K * su; ++a) {
            const auto bu = span_->basisU(double(a) / double(K * su));
            for (std::size_t j = 0; j < 4; ++j)
                spanRows_[std::size_t(a)][j] = bu[0] * span_->point(0, j) + bu[1] * span_->point(1, j) +
                                               bu[2] * span_->point(2, j) + bu[3] * span_->point(3, j);
        }
    } else {
        rows_.resize(std::size_t(K * su + 1));
        for (int a = 0; a <= K * su; ++a) {
            const auto bu = cubicBSplineBasis(double(a) / double(K * su));
            for (std::size_t j = 0; j < 4; ++j)
                rows_[std::size_t(a)][j] = bu[0] * c_[0][j] + bu[1] * c_[1][j] + bu[2] * c_[2][j] + bu[3] * c_[3][j];
        }
    }
    cols_.resize(std::size_t(K * sv + 1));
    for (int b = 0; b <= K * sv; ++b)
        cols_[std::size_t(b)] = span_ ? span_->basisV(double(b) / double(K * sv)) : cubicBSplineBasis(double(b) / double(K * sv));
    const int i0 = std::min(su - 1, int(failU_ * su)), j0 = std::min(sv - 1, int(failV_ * sv));
    for (int di = 0; di < su; ++di)
        for (int dj = 0; dj < sv; ++dj) {
            const int i = (i0 + di) % su, j = (j0 + dj) % sv;
            if (!cellMeets(i, j, tolerance)) {
                failU_ = (i + 0.5) / su, failV_ = (j + 0.5) / sv;
                return false;
            }
        }
    return true;
}

bool UniformGridTest::cellMeets(int i, int j, double tolerance) {
    const int K = density_;
    const double limit = tolerance * tolerance;  // compared squared: no root per sample
    const auto exact = [&](int x, int y) -> glm::dvec3& {
        return exact_[std::size_t(x) * std::size_t(K + 1) + std::size_t(y)];
    };
    for (int x = 0; x <= K; ++x)
        for (int y = 0; y <= K; ++y) {
            const auto& bv = cols_[std::size_t(K * j + y)];
            if (span_) {
                const auto& row = spanRows_[std::size_t(K * i + x)];
                exact(x, y) = span_->project(bv[0] * row[0] + bv[1] * row[1] + bv[2] * row[2] + bv[3] * row[3]);
                continue;
            }
            const auto& row = rows_[std::size_t(K * i + x)];
            exact(x, y) = bv[0] * row[0] + bv[1] * row[1] + bv[2] * row[2] + bv[3] * row[3];
        }
    // The corners as the mesh stores them: rounded to float.
    const std::array<glm::dvec3, 4> p{glm::dvec3(glm::vec3(exact(0, 0))), glm::dvec3(glm::vec3(exact(K, 0))),
                                      glm::dvec3(glm::vec3(exact(K, K))), glm::dvec3(glm::vec3(exact(0, K)))};
    return forEachCellSample(K, [&](const CellSample& s) {
        const glm::dvec3 d = cellSamplePoint(p, s, K) - exact(s.x, s.y);
        return glm::dot(d, d) <= limit;
    });
}

namespace {

double cellCount(LevelRequest n) { return double(n.u - 1) * double(n.v - 1); }

}  // namespace

LevelRequest fewestCells(const std::function<bool(int, int)>& meets, LevelRequest start, LevelRequest cap) {
    // The fewest v levels that meet it at u levels nu, from `from` (0 when none up to the cap).
    const auto lowestV = [&](int nu, int from) {
        int nv = from;
        if (meets(nu, nv)) {
            while (nv > 2 && meets(nu, nv - 1)) --nv;
            return nv;
        }
        while (++nv <= cap.v)
            if (meets(nu, nv)) return nv;
        return 0;
    };
    LevelRequest best{start.u, lowestV(start.u, start.v)};
    // Along the boundary of what meets it: fewer u levels need more v levels and the other way round;
    // walk each way while the cells keep falling (three steps of no gain end it).
    for (const int step : {-1, 1}) {
        int nv = best.v, idle = 0;
        const LevelRequest from = best;
        for (int nu = from.u + step; nu >= 2 && nu <= cap.u && idle < 3; nu += step) {
            nv = lowestV(nu, nv);
            if (nv == 0) break;
            if (cellCount({nu, nv}) < cellCount(best)) best = {nu, nv}, idle = 0;
            else ++idle;
        }
    }
    return best;
}

LevelRequest loweredRequest(const ControlNet& net, int patch, LevelRequest bounded, double tolerance) {
    UniformGridTest test(net, patch, sampledDensity);
    std::map<std::pair<int, int>, bool> tested;  // the walk comes back to levels it tried
    const auto meets = [&](int nu, int nv) {
        const auto [at, fresh] = tested.try_emplace({nu, nv}, false);
        if (fresh) at->second = test.meets({nu, nv}, tolerance);
        return at->second;
    };
    // Float rounding near the coordinates' precision: the bound's levels are as low as it goes here
    // (chooseAdaptive's whole-mesh sampling raises them).
    if (!meets(bounded.u, bounded.v)) return bounded;
    // Both directions scaled together, by s / 64: the smallest s that meets it (bisection).
    const auto scaled = [&](int s) {
        const auto level = [s](int n) { return 1 + std::max(1, int(std::ceil(double(s) * double(n - 1) / 64.0))); };
        return LevelRequest{level(bounded.u), level(bounded.v)};
    };
    int low = 0, high = 64;
    while (high - low > 1) {
        const int middle = (low + high) / 2;
        const LevelRequest n = scaled(middle);
        (meets(n.u, n.v) ? high : low) = middle;
    }
    return fewestCells(meets, scaled(high), {2 * bounded.u, 2 * bounded.v});
}

}  // namespace donut
