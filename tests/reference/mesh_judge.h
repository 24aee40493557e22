#pragma once
// An exported grid mesh, as read back from its file, judged against the
// independent NURBS reference (reference/nurbs_reference.h): every face
// corner's position and normal against the reference evaluated on the face's
// own patch (so at a crease each side is judged by its own patch), and the
// topology counted from the faces alone. It knows only the file's documented
// order: faces cell by cell, row-major, corners (a, b), (a+1, b), (a+1, b+1),
// (a, b+1), or with the middle two swapped when the mesh faces -(t_u x t_v).
#include "reference/nurbs_reference.h"
#include "tests/reference/nurbs_test_support.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace donut::test {

// A ball about +z, 8 points around (periodic) by 5 from the south pole to
// the north (clamped): columns 0 and 4 are one point each, the poles. With
// `bowl` the north column is a rim of radius 1.5 (where t_v = 0: the last
// two columns are equal) instead.
inline ControlNet ballNet(bool bowl) {
    const std::array<glm::vec2, 5> profile = {{{0, -2}, {1.5f, -2}, {2.5f, 0}, {1.5f, 2}, {bowl ? 1.5f : 0.0f, 2}}};
    std::vector<glm::vec3> points;
    for (int r = 0; r < 8; ++r) {
        const float angle = float(r) * 2.0f * 3.14159265f / 8.0f;
        for (const glm::vec2& p : profile) points.emplace_back(p.x * std::cos(angle), p.x * std::sin(angle), p.y);
    }
    return ControlNet(8, 5, points, {Closure::periodic, {}}, {Closure::clamped, {}});
}

struct MeshVerdict {
    bool layout = false;            // as many faces as the grid has cells, four corners each
    double worstPosition = 0.0;     // over the net's extent
    double worstNormalDegrees = 0.0;
    int orientation = 0;            // +1 faces t_u x t_v, -1 the opposite (0: neither fits)
    int boundaryLoops = 0;          // vertices merged where their positions are equal
    long long boundaryEdges = 0;    // the same
    long long indexBoundaryEdges = 0;  // as the file's indices are, nothing merged
    bool manifold = true, consistent = true;
    double volume = 0.0;  // signed, by the divergence theorem over the faces
};

inline MeshVerdict judgeGridMesh(const ControlNet& net, int level, const std::vector<glm::dvec3>& positions,
                                 const std::vector<glm::dvec3>& normals,
                                 const std::vector<std::vector<std::size_t>>& faces) {
    MeshVerdict verdict;
    const int span = level - 1, uCells = net.patchRows() * span, vCells = net.patchCols() * span;
    verdict.layout = faces.size() == std::size_t(uCells) * std::size_t(vCells) && normals.size() == positions.size();
    for (const auto& f : faces) verdict.layout = verdict.layout && f.size() == 4;
    if (!verdict.layout) return verdict;
    const reference::NurbsNet ref = asReference(net);
    const double extent = net.extent();
    // The reference at corner (da, db) of cell (a, b), on the cell's patch.
    const auto exact = [&](int a, int b, int da, int db) {
        const int r = a / span, c = b / span;
        return reference::evaluateNurbsSpan(ref, net.patchRowSpan(r), net.patchColSpan(c),
                                            double(a - r * span + da) / span, double(b - c * span + db) / span);
    };
    const std::array<std::array<int, 2>, 4> facingFront = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
    const std::array<std::array<int, 2>, 4> facingBack = {{{0, 0}, {0, 1}, {1, 1}, {1, 0}}};
    const auto fits = [&](const std::array<std::array<int, 2>, 4>& corners) {
        for (int k = 0; k < 4; ++k)
            if (glm::length(positions[faces[0][std::size_t(k)]] - exact(0, 0, corners[k][0], corners[k][1]).position) >
                1e-5 * extent)
                return false;
        return true;
    };
    verdict.orientation = fits(facingFront) ? 1 : fits(facingBack) ? -1 : 0;
    if (verdict.orientation == 0) return verdict;
    const auto& corners = verdict.orientation > 0 ? facingFront : facingBack;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const int a = int(f / std::size_t(vCells)), b = int(f % std::size_t(vCells));
        for (int k = 0; k < 4; ++k) {
            const std::size_t vertex = faces[f][std::size_t(k)];
            const reference::NurbsPoint p = exact(a, b, corners[k][0], corners[k][1]);
            verdict.worstPosition = std::max(verdict.worstPosition, glm::length(positions[vertex] - p.position) / extent);
            const glm::dvec3 cross = glm::cross(p.du, p.dv);
            if (glm::length(cross) < 1e-6 * glm::length(p.du) * glm::length(p.dv)) continue;  // singular: no normal
            const double cosine = glm::dot(glm::normalize(cross) * double(verdict.orientation), glm::normalize(normals[vertex]));
            verdict.worstNormalDegrees = std::max(
                verdict.worstNormalDegrees, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi);
        }
        const auto& q = faces[f];
        verdict.volume += glm::dot(positions[q[0]], glm::cross(positions[q[1]], positions[q[2]])) +
                          glm::dot(positions[q[0]], glm::cross(positions[q[2]], positions[q[3]]));
    }
    verdict.volume /= 6.0;
    // Topology: directed edges, once with the file's indices, once merged by position.
    std::map<std::tuple<double, double, double>, std::size_t> byPosition;
    std::vector<std::size_t> merged(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
        merged[i] = byPosition.try_emplace({positions[i].x, positions[i].y, positions[i].z}, byPosition.size())
                        .first->second;
    const auto edgesOf = [&](bool merge) {
        std::map<std::pair<std::size_t, std::size_t>, int> directed;
        for (const auto& q : faces)
            for (std::size_t k = 0; k < 4; ++k) {
                const std::size_t from = q[k], to = q[(k + 1) % 4];
                if ((merge ? merged[from] == merged[to] : from == to)) continue;  // a pole's quad: one edge has no length
                ++directed[merge ? std::pair{merged[from], merged[to]} : std::pair{from, to}];
            }
        return directed;
    };
    const auto unmerged = edgesOf(false);
    for (const auto& [edge, n] : unmerged)
        if (!unmerged.count({edge.second, edge.first})) ++verdict.indexBoundaryEdges;
    const auto directed = edgesOf(true);
    std::map<std::size_t, std::vector<std::size_t>> boundary;
    for (const auto& [edge, n] : directed) {
        const auto back = directed.find({edge.second, edge.first});
        const int backCount = back == directed.end() ? 0 : back->second;
        if (n > 1 || backCount > 1) verdict.manifold = verdict.consistent = false;
        if (backCount == 0) {
            ++verdict.boundaryEdges;
            boundary[edge.first].push_back(edge.second);
            boundary[edge.second].push_back(edge.first);
        }
    }
    std::set<std::size_t> seen;
    for (const auto& [start, _] : boundary) {
        if (seen.count(start)) continue;
        ++verdict.boundaryLoops;
        std::vector<std::size_t> stack{start};
        while (!stack.empty()) {
            const std::size_t v = stack.back();
            stack.pop_back();
            if (!seen.insert(v).second) continue;
            for (const std::size_t w : boundary[v]) stack.push_back(w);
        }
    }
    return verdict;
}

}  // namespace donut::test
