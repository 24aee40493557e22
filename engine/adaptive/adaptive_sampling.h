#pragma once
// Adaptive levels lowered a posteriori (docs/adaptive.md): the bound's
// levels (adaptive_levels.h) are 2-4x conservative in deviation, so each
// patch searches for the coarsest (n_u, n_v) whose own uniform grid, densely
// sampled against the exact surface, stays within the tolerance, as CAD
// meshers check their deflection at sample points. The mesh built from the
// lowered requests is sampled again as a whole (adaptive_mesh.h's
// chooseAdaptive): its transition strips and shared edges are not the
// uniform grid's. No GL in here.
#include "engine/adaptive/adaptive_levels.h"
#include "engine/adaptive/span_surface.h"

#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace donut {

// Samples per triangle edge of the a-posteriori check: each triangle at the
// barycentric points (i, j, k) / 12, i + j + k = 12 (91 points), a multiple
// of the choice's old density 4 and of `donut check`'s 6, so every point
// those samplers use is one of these.
inline constexpr int sampledDensity = 12;

// The samples of one grid cell, the cell on both diagonals (a reader may
// split a quad either way): each triangle's corners (indices into the cell's
// corners (0, 0), (1, 0), (1, 1), (0, 1)), the weights (wa, wb, wc) of its
// barycentric point, summing to `density`, and that point's place (x, y) on
// the cell's lattice of density x density steps. The mesh point is
// (wa p[t0] + wb p[t1] + wc p[t2]) / density; `visit` returns false to stop,
// and then so does this. The one walk of UniformGridTest and of
// measureUniformDeviation.
struct CellSample {
    std::array<int, 3> corners;
    std::array<int, 3> weights;
    int x, y;
};
template <class Visit>
bool forEachCellSample(int density, Visit&& visit) {
    static constexpr std::array<std::array<int, 2>, 4> at{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
    for (const auto& t : {std::array{0, 1, 2}, std::array{0, 2, 3}, std::array{0, 1, 3}, std::array{1, 2, 3}})
        for (int wa = 0; wa <= density; ++wa)
            for (int wb = 0; wa + wb <= density; ++wb) {
                const int wc = density - wa - wb;
                const auto& a = at[std::size_t(t[0])];
                const auto& b = at[std::size_t(t[1])];
                const auto& c = at[std::size_t(t[2])];
                if (!visit(CellSample{t, {wa, wb, wc}, wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1]}))
                    return false;
            }
    return true;
}

// The cell's mesh point of sample `s` from its corners `p` (as the mesh stores them).
inline glm::dvec3 cellSamplePoint(const std::array<glm::dvec3, 4>& p, const CellSample& s, int density) {
    return (double(s.weights[0]) * p[std::size_t(s.corners[0])] + double(s.weights[1]) * p[std::size_t(s.corners[1])] +
            double(s.weights[2]) * p[std::size_t(s.corners[2])]) / double(density);
}

// Whether one patch's uniform nu x nv grid (vertices rounded to float, as
// the mesh stores them; each cell on both diagonals) has every sample at
// `density` within a tolerance of the exact surface (formula (1)). Every
// sample of a cell is a point of the lattice of density x density steps per
// cell, so each is evaluated once per cell, from the control points
// contracted with B(u) per lattice row (any net: its span bases and
// homogeneous points, span_surface.h).
class UniformGridTest {
public:
    UniformGridTest(const ControlNet& net, int patch, int density);
    // Where a test failed, the next one starts (a coarser grid fails first where this one did).
    bool meets(LevelRequest levels, double tolerance);

private:
    bool cellMeets(int i, int j, double tolerance);

    int density_;
    std::array<std::array<glm::dvec3, 4>, 4> c_{};  // the seed's kind
    std::optional<SpanSurface> span_;               // any other
    std::vector<std::array<glm::dvec3, 4>> rows_;
    std::vector<std::array<glm::dvec4, 4>> spanRows_;
    std::vector<std::array<double, 4>> cols_;
    std::vector<glm::dvec3> exact_;  // one cell's lattice points
    double failU_ = 0.5, failV_ = 0.5;
};

// The fewest cells (n_u - 1)(n_v - 1) that `meets`, searched from `start`
// (which meets) along the boundary of the levels that meet it: the fewest
// n_v at start.u, then n_u stepped each way (fewer n_u need more n_v) while
// the cells fall, up to `cap`.
LevelRequest fewestCells(const std::function<bool(int nu, int nv)>& meets, LevelRequest start, LevelRequest cap);

// The coarsest (fewest cells) levels of patch `patch` that uniformPatchMeets
// finds, searched from `bounded` (levels that meet the tolerance by the
// bound): first both directions scaled down together, then a walk along the
// boundary of the levels that meet it, trading one direction for the other.
// Never above `bounded` in both directions at once.
LevelRequest loweredRequest(const ControlNet& net, int patch, LevelRequest bounded, double tolerance);

}  // namespace donut
