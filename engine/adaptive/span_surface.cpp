#include "engine/adaptive/span_surface.h"

namespace donut {

SpanSurface::SpanSurface(const ControlNet& net, PatchId patch)
    : u_(spanBasis(net.uDirection(), net.rows(), net.patchRowSpan(patch.row))),
      v_(spanBasis(net.vDirection(), net.cols(), net.patchColSpan(patch.col))), rational_(net.rational()) {
    const int row = net.patchRowSpan(patch.row), col = net.patchColSpan(patch.col);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const int index = net.index(row + i, col + j);
            const double w = double(net.weight(index));
            h_[std::size_t(i)][std::size_t(j)] = glm::dvec4(glm::dvec3(net.point(index)) * w, w);
        }
}

std::array<double, 4> SpanSurface::valueAt(const SpanBasis& basis, double t) {
    std::array<double, 4> n{};
    for (std::size_t k = 0; k < 4; ++k) {
        const auto& p = basis.power[k];
        n[k] = ((p[3] * t + p[2]) * t + p[1]) * t + p[0];
    }
    return n;
}

glm::dvec3 SpanSurface::position(double u, double v) const {
    const auto bu = basisU(u), bv = basisV(v);
    glm::dvec4 sum(0.0);
    for (std::size_t i = 0; i < 4; ++i) {
        glm::dvec4 row(0.0);
        for (std::size_t j = 0; j < 4; ++j) row += bv[j] * h_[i][j];
        sum += bu[i] * row;
    }
    return project(sum);
}

}  // namespace donut
