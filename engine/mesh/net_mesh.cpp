#include "engine/mesh/net_mesh.h"

#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/robust_normal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <unordered_map>
#include <utility>

namespace donut {

namespace {

bool sameBits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Point rows (along u) or columns (along v) `first` and `last` hold the same points and weights.
bool linesCoincide(const ControlNet& net, bool alongU) {
    const int lines = alongU ? net.rows() : net.cols(), across = alongU ? net.cols() : net.rows();
    for (int k = 0; k < across; ++k) {
        const int first = alongU ? net.index(0, k) : net.index(k, 0);
        const int last = alongU ? net.index(lines - 1, k) : net.index(k, lines - 1);
        if (!sameBits(net.point(first), net.point(last)) || !sameBits(net.weight(first), net.weight(last))) return false;
    }
    return true;
}

// Point row (along u) or column (along v) `line` is one point repeated: a
// pole (by value: an exact sphere's pole has +0 and -0 in it).
bool collapsedLine(const ControlNet& net, bool alongU, int line) {
    const int across = alongU ? net.cols() : net.rows();
    const glm::vec3 first = alongU ? net.at(line, 0) : net.at(0, line);
    for (int k = 1; k < across; ++k)
        if ((alongU ? net.at(line, k) : net.at(k, line)) != first) return false;
    return true;
}

// One direction of the grid, as the mesh sees it.
struct GridLines {
    int patches = 0, span = 0, cells = 0;
    bool periodic = true, welded = false;
    bool poleFirst = false, poleLast = false;  // an open end collapsed to one point
    std::vector<bool> creaseBefore;  // per patch: the knot before it has multiplicity 3

    // A raw line index (cells + 1 wraps, or is welded) as a stored one.
    int stored(int line) const { return periodic ? line % cells : (welded && line == cells ? 0 : line); }
    bool creaseAt(int storedLine) const {
        return storedLine % span == 0 && storedLine / span < patches && creaseBefore[std::size_t(storedLine / span)];
    }
    bool poleAt(int storedLine) const {
        return (poleFirst && storedLine == 0) || (poleLast && !periodic && storedLine == cells);
    }
    // The patch owning a stored line and the local parameter there.
    std::pair<int, double> owner(int line) const {
        const int patch = std::min(line / span, patches - 1);
        return {patch, double(line - patch * span) / double(span)};
    }
};

GridLines gridLines(const ControlNet& net, const SurfaceGrid& grid, bool alongU) {
    const SplineDirection& d = alongU ? net.uDirection() : net.vDirection();
    GridLines lines;
    lines.patches = alongU ? grid.rows : grid.cols;
    lines.span = grid.span();
    lines.cells = alongU ? grid.ringCells() : grid.tubeCells();
    lines.periodic = d.closure == Closure::periodic;
    lines.welded = alongU ? weldedU(net) : weldedV(net);
    if (!lines.periodic && !lines.welded) {
        const int points = alongU ? net.rows() : net.cols();
        lines.poleFirst = collapsedLine(net, alongU, 0);
        lines.poleLast = collapsedLine(net, alongU, points - 1);
    }
    const int spans = spanCount(d.closure, alongU ? net.rows() : net.cols());
    const auto span = [&](int p) { return alongU ? net.patchRowSpan(p) : net.patchColSpan(p); };
    lines.creaseBefore.assign(std::size_t(lines.patches), false);
    for (int p = 0; p < lines.patches; ++p) {
        if (p == 0 && !lines.periodic) continue;
        const int previous = p == 0 ? span(lines.patches - 1) - spans : span(p - 1);
        lines.creaseBefore[std::size_t(p)] = span(p) - previous == maxKnotMultiplicity;
    }
    return lines;
}

double angleDegrees(const glm::vec3& a, const glm::vec3& b) {
    return std::acos(std::clamp(double(glm::dot(a, b)), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

class NetMeshBuilder {
public:
    NetMeshBuilder(const ControlNet& net, const SurfaceSamples& s, MeshTangents tangents)
        : net_(net), s_(s), g_(s.grid), u_(gridLines(net, g_, true)), v_(gridLines(net, g_, false)),
          bases_(net), tangents_(tangents == MeshTangents::kept) {}

    SurfaceMesh build() {
        addGridVertices();
        for (int a = 0; a < g_.ringCells(); ++a)
            for (int b = 0; b < g_.tubeCells(); ++b)
                mesh_.quads.push_back({corner(a, b, a, b), corner(a, b, a + 1, b), corner(a, b, a + 1, b + 1),
                                       corner(a, b, a, b + 1)});
        if (closedSurface(net_) && enclosedVolume(mesh_) < 0.0) faceInward();
        return std::move(mesh_);
    }

private:
    // The grid vertex that stands for (a, b): itself, the first row's for a
    // welded end, a pole's first for every vertex of a pole.
    std::size_t representative(int a, int b) const {
        int sa = u_.stored(a), sb = v_.stored(b);
        if (v_.poleAt(sb)) sa = 0;
        if (u_.poleAt(sa)) sb = 0;
        return g_.globalIndex(sa, sb);
    }

    // Every grid vertex but a welded end's, numbered in grid order; a welded
    // end's normal is added to the vertex it becomes.
    void addGridVertices() {
        const std::vector<glm::vec3> normals = gridNormals(s_);
        base_.assign(g_.vertexCount(), 0);
        std::vector<glm::vec3> sums;
        for (int a = 0; a < g_.ringCount(); ++a)
            for (int b = 0; b < g_.tubeCount(); ++b) {
                const std::size_t i = g_.globalIndex(a, b), kept = representative(a, b);
                if (kept != i) continue;
                base_[i] = std::uint32_t(mesh_.positions.size());
                mesh_.positions.emplace_back(s_.positions[i]);
                mesh_.gridVertex.push_back(std::uint32_t(i));
                sums.push_back(normals[i]);
                if (tangents_) {
                    mesh_.tangentsU.emplace_back(s_.tangentsU[i]);
                    mesh_.tangentsV.emplace_back(s_.tangentsV[i]);
                }
            }
        for (int a = 0; a < g_.ringCount(); ++a)
            for (int b = 0; b < g_.tubeCount(); ++b) {
                const std::size_t i = g_.globalIndex(a, b), kept = representative(a, b);
                if (kept == i) continue;
                base_[i] = base_[kept];
                sums[base_[kept]] += normals[i];
            }
        for (std::size_t k = 0; k < sums.size(); ++k) {
            const glm::vec3 average = unitOrZero(sums[k]);
            mesh_.normals.push_back(average != glm::vec3(0.0f) ? average : normals[mesh_.gridVertex[k]]);
        }
    }

    // Corner (a, b) of cell (ca, cb), raw indices: past a crease it is the
    // previous patch's side of it.
    std::uint32_t corner(int ca, int cb, int a, int b) {
        const int sa = u_.stored(a), sb = v_.stored(b);
        const bool sideU = a == ca + 1 && u_.creaseAt(sa), sideV = b == cb + 1 && v_.creaseAt(sb);
        const std::size_t i = g_.globalIndex(sa, sb);
        if ((!sideU && !sideV) || u_.poleAt(sa) || v_.poleAt(sb)) return base_[i];
        const std::uint64_t key = (std::uint64_t(i) << 2) | (sideU ? 1u : 0u) | (sideV ? 2u : 0u);
        const auto found = creaseCopies_.find(key);
        if (found != creaseCopies_.end()) return found->second;
        return creaseCopies_[key] = creaseVertex(i, sa, sb, sideU, sideV);
    }

    std::pair<int, double> before(const GridLines& lines, int storedLine) const {
        return {(storedLine / lines.span - 1 + lines.patches) % lines.patches, 1.0};
    }

    // The vertex of the patch before the crease at local parameter 1: a copy
    // where its normal differs from the shared vertex's.
    std::uint32_t creaseVertex(std::size_t i, int a, int b, bool sideU, bool sideV) {
        const auto [pr, lu] = sideU ? before(u_, a) : u_.owner(a);
        const auto [pc, lv] = sideV ? before(v_, b) : v_.owner(b);
        const NurbsSample e = evaluateNurbs(net_, bases_, {pr, pc}, lu, lv);
        const glm::dvec3 cross = glm::cross(e.du, e.dv);
        const double length = glm::length(cross);
        const std::uint32_t shared = base_[i];
        if (!(length > 1e-12 * glm::length(e.du) * glm::length(e.dv))) return shared;  // singular: no side of its own
        const glm::vec3 normal(cross / length);
        if (angleDegrees(normal, mesh_.normals[shared]) <= creaseDegrees) return shared;
        const auto copy = std::uint32_t(mesh_.positions.size());
        mesh_.positions.push_back(mesh_.positions[shared]);  // the same point, bit for bit
        mesh_.normals.push_back(normal);
        mesh_.gridVertex.push_back(std::uint32_t(i));
        if (tangents_) {
            mesh_.tangentsU.emplace_back(e.du);
            mesh_.tangentsV.emplace_back(e.dv);
        }
        return copy;
    }

    void faceInward() {
        mesh_.orientation = -1.0f;
        for (glm::vec3& n : mesh_.normals) n = -n;
        for (auto& q : mesh_.quads) std::swap(q[1], q[3]);
    }

    const ControlNet& net_;
    const SurfaceSamples& s_;
    const SurfaceGrid& g_;
    GridLines u_, v_;
    NetBases bases_;
    bool tangents_;
    SurfaceMesh mesh_;
    std::vector<std::uint32_t> base_;  // grid vertex -> mesh vertex
    std::unordered_map<std::uint64_t, std::uint32_t> creaseCopies_;
};

float wrapped(double x) {
    const double f = x - std::floor(x);
    return f < 1.0 ? float(f) : 0.0f;
}

// The texture coordinate of each grid line of a direction.
std::vector<float> lineCoordinates(const GridLines& lines, const std::vector<double>& fractions, int count) {
    std::vector<float> out;
    out.reserve(std::size_t(count));
    for (int line = 0; line < count; ++line) {
        const auto [p, local] = lines.owner(line);
        const double f0 = fractions[std::size_t(p)], f1 = fractions[std::size_t(p) + 1];
        const double x = line - p * lines.span == lines.span ? f1 : f0 + (f1 - f0) * local;
        out.push_back(lines.periodic || lines.welded ? wrapped(x) : float(x));
    }
    return out;
}

}  // namespace

bool weldedU(const ControlNet& net) {
    return net.uDirection().closure == Closure::clamped && linesCoincide(net, true);
}
bool weldedV(const ControlNet& net) {
    return net.vDirection().closure == Closure::clamped && linesCoincide(net, false);
}

namespace {

// Which directions are open, and when only one is, how many of its two ends
// are not poles (0 to 2; 0 when both or neither are open).
struct OpenEnds {
    bool openU = false, openV = false;
    int ends = 0;
};
OpenEnds openEnds(const ControlNet& net) {
    OpenEnds o;
    o.openU = net.uDirection().closure == Closure::clamped && !weldedU(net);
    o.openV = net.vDirection().closure == Closure::clamped && !weldedV(net);
    if (o.openU != o.openV) {
        const bool alongU = o.openU;
        const int last = (alongU ? net.rows() : net.cols()) - 1;
        o.ends = (collapsedLine(net, alongU, 0) ? 0 : 1) + (collapsedLine(net, alongU, last) ? 0 : 1);
    }
    return o;
}

}  // namespace

bool closedSurface(const ControlNet& net) { return expectedBoundaryLoops(net) == 0; }

int expectedBoundaryLoops(const ControlNet& net) {
    const OpenEnds o = openEnds(net);
    return o.openU && o.openV ? 1 : o.openU || o.openV ? o.ends : 0;
}

int expectedEulerCharacteristic(const ControlNet& net) {
    const OpenEnds o = openEnds(net);
    if (o.openU && o.openV) return 1;       // a disc
    if (o.openU || o.openV) return 2 - o.ends;  // a sphere, a disc, a cylinder
    return 0;                               // a torus
}

std::string openDirections(const ControlNet& net) {
    const OpenEnds o = openEnds(net);
    if (o.openU && o.openV) return "u and v (clamped both ways)";
    if (o.ends == 0) return {};
    if (o.openU) return "u (along the rows, clamped)";
    if (o.openV) return "v (along the cols, clamped)";
    return {};
}

SurfaceMesh buildNetMesh(const ControlNet& net, const SurfaceSamples& samples, MeshTangents tangents) {
    if (net.uniformPeriodic()) return buildSurfaceMesh(samples, tangents);
    return NetMeshBuilder(net, samples, tangents).build();
}

std::vector<glm::vec2> netTexCoords(const ControlNet& net, const SurfaceGrid& grid, const SurfaceMesh& mesh) {
    if (net.uniformPeriodic() && mesh.gridVertex.empty()) return gridTexCoords(grid);
    const std::vector<float> s = lineCoordinates(gridLines(net, grid, true),
                                                 patchDomainFractions(net.uDirection(), net.rows()), grid.ringCount());
    const std::vector<float> t = lineCoordinates(gridLines(net, grid, false),
                                                 patchDomainFractions(net.vDirection(), net.cols()), grid.tubeCount());
    std::vector<glm::vec2> st;
    st.reserve(mesh.positions.size());
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
        const std::size_t i = mesh.gridVertex.empty() ? k : mesh.gridVertex[k];
        st.emplace_back(s[i / std::size_t(grid.tubeCount())], t[i % std::size_t(grid.tubeCount())]);
    }
    return st;
}

TextureWrap netTextureWrap(const ControlNet& net) {
    return {net.uDirection().closure == Closure::periodic || weldedU(net),
            net.vDirection().closure == Closure::periodic || weldedV(net)};
}

}  // namespace donut
