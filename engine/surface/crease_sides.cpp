#include "engine/surface/crease_sides.h"

#include "engine/surface/curvature.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/spline_direction.h"

namespace donut {

namespace {

// Per patch of a direction: the knot after it has multiplicity 3 (the last
// patch's only where the direction is periodic: its far line is the first).
std::vector<bool> creaseAfter(const ControlNet& net, bool alongU) {
    const SplineDirection& d = alongU ? net.uDirection() : net.vDirection();
    const int patches = alongU ? net.patchRows() : net.patchCols();
    const int spans = spanCount(d.closure, alongU ? net.rows() : net.cols());
    const auto span = [&](int p) { return alongU ? net.patchRowSpan(p) : net.patchColSpan(p); };
    std::vector<bool> after(std::size_t(patches), false);
    for (int p = 0; p < patches; ++p) {
        if (p + 1 == patches && d.closure != Closure::periodic) continue;
        const int next = p + 1 < patches ? span(p + 1) : span(0) + spans;
        after[std::size_t(p)] = next - span(p) == maxKnotMultiplicity;
    }
    return after;
}

}  // namespace

CreaseSides creaseSides(const ControlNet& net, const SurfaceGrid& grid) {
    const std::vector<bool> rows = creaseAfter(net, true), cols = creaseAfter(net, false);
    const int n = grid.span() + 1;
    CreaseSides sides;
    sides.firsts.assign(std::size_t(grid.rows + grid.cols), -1);
    for (int r = 0; r < grid.rows; ++r) {
        if (!rows[std::size_t(r)]) continue;
        sides.firsts[std::size_t(r)] = int(sides.vertices.size());
        for (int c = 0; c < grid.cols; ++c)
            for (int j = 0; j < n; ++j) sides.vertices.push_back({{r, c}, grid.span(), j});
    }
    for (int c = 0; c < grid.cols; ++c) {
        if (!cols[std::size_t(c)]) continue;
        sides.firsts[std::size_t(grid.rows + c)] = int(sides.vertices.size());
        for (int r = 0; r < grid.rows; ++r)
            for (int i = 0; i < n; ++i) sides.vertices.push_back({{r, c}, i, grid.span()});
    }
    return sides;
}

namespace {

template <class Each>
std::vector<glm::vec4> forEachSide(const ControlNet& net, const SurfaceGrid& grid, const CreaseSides& sides, Each each) {
    const NetBases bases(net);
    const double span = grid.span();
    std::vector<glm::vec4> out;
    out.reserve(sides.vertices.size() * 2);
    for (const SideVertex& s : sides.vertices) each(evaluateNurbs(net, bases, s.patch, s.i / span, s.j / span), out);
    return out;
}

}  // namespace

std::vector<glm::vec4> creaseSideTangents(const ControlNet& net, const SurfaceGrid& grid, const CreaseSides& sides) {
    return forEachSide(net, grid, sides, [](const NurbsSample& e, std::vector<glm::vec4>& out) {
        out.emplace_back(glm::vec3(e.du), 0.0f);
        out.emplace_back(glm::vec3(e.dv), 0.0f);
    });
}

std::vector<glm::vec4> creaseSideCurvature(const ControlNet& net, const SurfaceGrid& grid, const CreaseSides& sides) {
    return forEachSide(net, grid, sides, [](const NurbsSample& e, std::vector<glm::vec4>& out) {
        const SurfaceCurvature c = surfaceCurvature(e);
        out.push_back(c.singular ? glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)
                                 : glm::vec4(float(c.gaussian), float(c.mean), float(c.k1), 0.0f));
    });
}

}  // namespace donut
