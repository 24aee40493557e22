#include "engine/mesh/adaptive_mesh.h"

#include "engine/base/error.h"
#include "engine/base/worst_error.h"
#include "engine/mesh/net_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/surface/basis.h"
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/robust_normal.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

namespace donut {

namespace {

std::string describeOpen(bool openU, bool openV) {
    if (openU && openV) return "open both ways";
    return openU ? "open in u" : openV ? "open in v" : "closed both ways";
}

// Samples one triangle (positions a, b, c at parameters ta, tb, tc) into `out`.
void sampleTriangle(const std::array<glm::dvec3, 3>& p, const std::array<glm::dvec2, 3>& t, PatchId patch,
                    const ExactSurface& exact, int density, Deviation& out, double& patchWorst) {
    for (int i = 0; i <= density; ++i)
        for (int j = 0; i + j <= density; ++j) {
            const double a = double(i) / density, b = double(j) / density, c = 1.0 - a - b;
            const glm::dvec2 uv = a * t[0] + b * t[1] + c * t[2];
            const double d = glm::length(a * p[0] + b * p[1] + c * p[2] - exact(patch, uv.x, uv.y));
            ++out.samples;
            patchWorst = worseError(patchWorst, d);
            if (isWorseError(d, out.worst)) out.worst = d, out.patch = patch, out.u = uv.x, out.v = uv.y;
        }
}

// A face of `corners` corners: a triangle, or a quad on both diagonals.
void sampleFace(const std::array<glm::dvec3, 4>& p, const std::array<glm::dvec2, 4>& t, int corners, PatchId patch,
                const ExactSurface& exact, int density, Deviation& out, double& patchWorst) {
    if (corners == 3)
        return sampleTriangle({p[0], p[1], p[2]}, {t[0], t[1], t[2]}, patch, exact, density, out, patchWorst);
    for (const auto& [a, b, c] : {std::array{0, 1, 2}, std::array{0, 2, 3}, std::array{0, 1, 3}, std::array{1, 2, 3}})
        sampleTriangle({p[std::size_t(a)], p[std::size_t(b)], p[std::size_t(c)]},
                       {t[std::size_t(a)], t[std::size_t(b)], t[std::size_t(c)]}, patch, exact, density, out,
                       patchWorst);
}

glm::dvec3 faceCross(const SurfaceMesh& mesh, const std::uint32_t* index, int corners) {
    const auto at = [&](int k) { return glm::dvec3(mesh.positions[index[k]]); };
    // Newell's sum: a triangle's cross product, a quad's across its diagonals.
    return corners == 3 ? glm::cross(at(1) - at(0), at(2) - at(0)) : glm::cross(at(2) - at(0), at(3) - at(1));
}

// Normals t_u x t_v by the normal rule, with the faces around a vertex as the limit where it is singular.
std::vector<glm::vec3> adaptiveNormals(const SurfaceMesh& mesh) {
    std::vector<glm::dvec3> around(mesh.positions.size(), glm::dvec3(0.0));
    for (const auto& q : mesh.quads)
        for (const std::uint32_t i : q) around[i] += faceCross(mesh, q.data(), 4);
    for (const auto& t : mesh.triangles)
        for (const std::uint32_t i : t) around[i] += faceCross(mesh, t.data(), 3);
    std::vector<glm::vec3> normals;
    normals.reserve(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3 a = around[i];
        const double largest = std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)});
        const glm::vec3 fallback = largest > 0.0 ? unitOrZero(glm::vec3(a / largest)) : glm::vec3(0.0f);
        normals.push_back(robustNormal(mesh.tangentsU[i], mesh.tangentsV[i], fallback));
    }
    return normals;
}

// Any other kind than the seed's: its span bases and homogeneous points, the last patch's kept.
ExactSurface spanSurface(const ControlNet& net) {
    struct Patch {
        PatchId id{-1, -1};
        std::optional<SpanSurface> surface;
    };
    return [&net, last = Patch{}](PatchId patch, double u, double v) mutable {
        if (patch.row != last.id.row || patch.col != last.id.col) last.id = patch, last.surface.emplace(net, patch);
        return last.surface->position(u, v);
    };
}

// A mesh vertex: the seed's evaluator for the seed's kind (its bits as before), else the NURBS one.
SurfacePoint evaluateVertex(const ControlNet& net, const std::optional<NetBases>& bases, PatchId patch, double u,
                            double v) {
    if (!bases) return evaluateSurface(net, patch, u, v);
    const NurbsSample s = evaluateNurbs(net, *bases, patch, u, v);
    return {s.position, s.du, s.dv};
}

std::optional<NetBases> basesUnlessSeed(const ControlNet& net) {
    if (net.uniformPeriodic()) return std::nullopt;
    return NetBases(net);
}

}  // namespace

ExactSurface engineSurface(const ControlNet& net) {
    if (!net.uniformPeriodic()) return spanSurface(net);
    // Formula (1) alone: the samples need no tangents. The samplers go patch by patch, so the last
    // patch's control points are kept (each copy of the function its own).
    struct Patch {
        PatchId id{-1, -1};
        std::array<std::array<glm::dvec3, 4>, 4> c{};
    };
    return [&net, last = Patch{}](PatchId patch, double u, double v) mutable {
        if (patch.row != last.id.row || patch.col != last.id.col) {
            last.id = patch;
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j)
                    last.c[std::size_t(i)][std::size_t(j)] = glm::dvec3(net.at(patch.row + i, patch.col + j));
        }
        const auto bu = cubicBSplineBasis(u), bv = cubicBSplineBasis(v);
        glm::dvec3 sum(0.0);
        for (std::size_t i = 0; i < 4; ++i) {
            glm::dvec3 row(0.0);
            for (std::size_t j = 0; j < 4; ++j) row += bv[j] * last.c[i][j];
            sum += bu[i] * row;
        }
        return sum;
    };
}

namespace {

// Per patch row (u) or col (v): whether the knot where it starts has multiplicity 3 (a crease; two empty
// spans before it, counted across the seam of a periodic direction).
std::vector<bool> creaseBefore(const ControlNet& net, bool alongU) {
    const int patches = alongU ? net.patchRows() : net.patchCols();
    const SplineDirection& d = alongU ? net.uDirection() : net.vDirection();
    const int spans = spanCount(d.closure, alongU ? net.rows() : net.cols());
    const auto span = [&](int k) { return alongU ? net.patchRowSpan(k) : net.patchColSpan(k); };
    std::vector<bool> crease(std::size_t(patches), false);
    for (int k = 0; k < patches; ++k) {
        if (k == 0 && d.closure == Closure::clamped) continue;
        const int before = k > 0 ? span(k - 1) : span(patches - 1) - spans;
        crease[std::size_t(k)] = span(k) - before >= maxKnotMultiplicity;
    }
    return crease;
}

// Where a crease turns the normal (more than creaseDegrees, net_mesh.h's rule), the faces of the patch on
// the far side of it from a vertex's owner get a vertex of their own: the same position bit for bit, with
// that patch's tangents and normal (appended, with its (patch, u, v)). One copy per vertex and side.
void splitCreases(const ControlNet& net, const NetBases& bases, AdaptiveTessellation& out) {
    const std::vector<bool> creaseU = creaseBefore(net, true), creaseV = creaseBefore(net, false);
    if (std::find(creaseU.begin(), creaseU.end(), true) == creaseU.end() &&
        std::find(creaseV.begin(), creaseV.end(), true) == creaseV.end())
        return;
    SurfaceMesh& mesh = out.mesh;
    const double sameNormal = std::cos(creaseDegrees * 3.14159265358979323846 / 180.0);
    std::map<std::tuple<std::uint32_t, bool, bool>, std::uint32_t> copies;
    std::size_t quad = 0, triangle = 0;
    const std::size_t owned = out.vertices.size();
    for (int p = 0; p < out.levels.patchCount(); ++p) {
        const PatchId face = net.patch(p);
        forEachPatchFace(out.levels, out.offsets, p, [&](const AdaptiveFace& f) {
            std::uint32_t* corners = f.corners == 4 ? mesh.quads[quad++].data() : mesh.triangles[triangle++].data();
            for (int k = 0; k < f.corners; ++k) {
                const std::uint32_t i = f.index[std::size_t(k)];
                if (i >= owned) continue;
                const PatchId owner = net.patch(out.vertices[i].patch);
                const bool acrossU = owner.row != face.row && creaseU[std::size_t(owner.row)];
                const bool acrossV = owner.col != face.col && creaseV[std::size_t(owner.col)];
                if (!acrossU && !acrossV) continue;
                const glm::dvec2 uv = f.uv[std::size_t(k)];
                const NurbsSample s = evaluateNurbs(net, bases, face, uv.x, uv.y);
                const glm::vec3 normal =
                    mesh.orientation * robustNormal(glm::vec3(s.du), glm::vec3(s.dv), mesh.orientation * mesh.normals[i]);
                if (double(glm::dot(normal, mesh.normals[i])) >= sameNormal) continue;
                const auto [at, fresh] = copies.try_emplace({i, acrossU, acrossV}, std::uint32_t(mesh.positions.size()));
                if (fresh) {
                    out.creaseCopyOf.push_back(i);
                    mesh.positions.push_back(mesh.positions[i]);
                    mesh.tangentsU.emplace_back(s.du);
                    mesh.tangentsV.emplace_back(s.dv);
                    mesh.normals.push_back(normal);
                    out.vertices.push_back({p, uv.x, uv.y});
                }
                std::replace(corners, corners + f.corners, i, at->second);
            }
        });
    }
}

}  // namespace

AdaptiveLevels adaptiveNetLevels(const ControlNet& net, const std::vector<LevelRequest>& requested) {
    return levelsFromRequests(net.patchRows(), net.patchCols(), requested,
                              net.uDirection().closure == Closure::clamped && !weldedU(net),
                              net.vDirection().closure == Closure::clamped && !weldedV(net));
}

std::vector<glm::vec2> adaptiveNetTexCoords(const ControlNet& net, const AdaptiveTessellation& t) {
    if (net.uniformPeriodic()) return adaptiveTexCoords(t.vertices, net.rows(), net.cols());
    const std::vector<double> fu = patchDomainFractions(net.uDirection(), net.rows());
    const std::vector<double> fv = patchDomainFractions(net.vDirection(), net.cols());
    const auto coordinate = [](const std::vector<double>& f, int patch, double local, bool open) {
        const double x = f[std::size_t(patch)] + (f[std::size_t(patch) + 1] - f[std::size_t(patch)]) * local;
        if (open) return float(x);
        const double wrapped = x - std::floor(x);
        return wrapped < 1.0 ? float(wrapped) : 0.0f;
    };
    std::vector<glm::vec2> st;
    st.reserve(t.vertices.size());
    for (const AdaptiveVertex& v : t.vertices) {
        const PatchId patch = net.patch(v.patch);
        st.emplace_back(coordinate(fu, patch.row, v.u, t.levels.openU), coordinate(fv, patch.col, v.v, t.levels.openV));
    }
    return st;
}

AdaptiveTessellation tessellateAdaptive(const ControlNet& net, const AdaptiveLevels& levels) {
    const bool clampedU = net.uDirection().closure == Closure::clamped;
    const bool clampedV = net.vDirection().closure == Closure::clamped;
    // Open exactly where clamped, or closed where welded.
    const bool fitsU = levels.openU == clampedU || (!levels.openU && weldedU(net));
    const bool fitsV = levels.openV == clampedV || (!levels.openV && weldedV(net));
    if (levels.rows != net.patchRows() || levels.cols != net.patchCols() || !fitsU || !fitsV)
        throw Error(fmt::format("adaptive levels for {} x {} patches ({}) used on a net of {} x {} ({})", levels.rows,
                                levels.cols, describeOpen(levels.openU, levels.openV), net.patchRows(),
                                net.patchCols(), describeOpen(clampedU, clampedV)));
    const bool openU = levels.openU, openV = levels.openV;
    AdaptiveTessellation out;
    out.levels = levels;
    out.offsets = adaptiveVertexOffsets(levels);
    out.vertices = adaptiveVertices(levels, out.offsets);
    SurfaceMesh& mesh = out.mesh;
    const std::optional<NetBases> bases = basesUnlessSeed(net);
    for (const AdaptiveVertex& vertex : out.vertices) {
        const SurfacePoint s = evaluateVertex(net, bases, net.patch(vertex.patch), vertex.u, vertex.v);
        mesh.positions.emplace_back(s.position);
        mesh.tangentsU.emplace_back(s.tangentU);
        mesh.tangentsV.emplace_back(s.tangentV);
    }
    for (int p = 0; p < levels.patchCount(); ++p)
        forEachPatchFace(levels, out.offsets, p, [&mesh](const AdaptiveFace& f) {
            if (f.corners == 4) mesh.quads.push_back(f.index);
            else mesh.triangles.push_back({f.index[0], f.index[1], f.index[2]});
        });
    // Faces run counter-clockwise in (u, v), i.e. about t_u x t_v: flip all when that points inward.
    // An open surface has no inside: its front is t_u x t_v (as buildSurfaceMesh's).
    mesh.orientation = openU || openV || enclosedVolume(mesh) >= 0.0 ? 1.0f : -1.0f;
    if (mesh.orientation < 0) {
        for (auto& q : mesh.quads) std::swap(q[1], q[3]);
        for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    }
    for (const glm::vec3& normal : adaptiveNormals(mesh)) mesh.normals.push_back(mesh.orientation * normal);
    return out;
}

Deviation measureDeviation(const AdaptiveTessellation& t, const ExactSurface& exact, int density) {
    Deviation out;
    out.perPatch.assign(std::size_t(t.levels.patchCount()), 0.0);
    for (int p = 0; p < t.levels.patchCount(); ++p) {
        const PatchId patch{p / t.levels.cols, p % t.levels.cols};
        forEachPatchFace(t.levels, t.offsets, p, [&](const AdaptiveFace& f) {
            std::array<glm::dvec3, 4> positions{};
            for (int k = 0; k < f.corners; ++k)
                positions[std::size_t(k)] = glm::dvec3(t.mesh.positions[f.index[std::size_t(k)]]);
            sampleFace(positions, f.uv, f.corners, patch, exact, density, out, out.perPatch[std::size_t(p)]);
        });
    }
    return out;
}

namespace {

// The worst sample of patch p's uniform grid cells at levels nu x nv, each
// cell on both diagonals at `density`. Every sample is a point of the lattice
// of density x density steps per cell, so `exact` is asked once per lattice
// point (the reference's Cox-de Boor is the slow part).
double uniformPatchDeviation(const ControlNet& net, int p, LevelRequest levels, const ExactSurface& exact,
                             int density, Deviation& out) {
    const PatchId patch = net.patch(p);
    const int K = density, spanU = levels.u - 1, spanV = levels.v - 1;
    const std::size_t latticeV = std::size_t(K * spanV + 1);
    std::vector<glm::dvec3> lattice;
    lattice.reserve(std::size_t(K * spanU + 1) * latticeV);
    for (int a = 0; a <= K * spanU; ++a)
        for (int b = 0; b <= K * spanV; ++b) lattice.push_back(exact(patch, double(a) / (K * spanU), double(b) / (K * spanV)));
    const auto exactAt = [&](int a, int b) -> const glm::dvec3& { return lattice[std::size_t(a) * latticeV + std::size_t(b)]; };
    // The mesh's vertices: the surface at the cell corners, rounded to float as the mesh stores them.
    const std::optional<NetBases> bases = basesUnlessSeed(net);
    const auto vertex = [&](int i, int j) {
        return glm::dvec3(glm::vec3(evaluateVertex(net, bases, patch, double(i) / spanU, double(j) / spanV).position));
    };
    std::vector<glm::dvec3> corners;
    corners.reserve(std::size_t(levels.u) * std::size_t(levels.v));
    for (int i = 0; i <= spanU; ++i)
        for (int j = 0; j <= spanV; ++j) corners.push_back(vertex(i, j));
    const auto corner = [&](int i, int j) { return corners[std::size_t(i) * std::size_t(levels.v) + std::size_t(j)]; };
    WorstError worst;
    for (int i = 0; i < spanU; ++i)
        for (int j = 0; j < spanV; ++j) {
            const std::array<glm::dvec3, 4> cell{corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)};
            forEachCellSample(K, [&](const CellSample& s) {
                const int a = K * i + s.x, b = K * j + s.y;
                const double d = glm::length(cellSamplePoint(cell, s, K) - exactAt(a, b));
                ++out.samples;
                worst.add(d);
                if (isWorseError(d, out.worst))
                    out.worst = d, out.patch = patch, out.u = double(a) / (K * spanU), out.v = double(b) / (K * spanV);
                return true;
            });
        }
    return worst.value();
}

// Whether every patch's uniform grid at `levels` is within `tolerance` of `exact` at sampledDensity.
bool uniformGridMeets(const ControlNet& net, LevelRequest levels, double tolerance, const ExactSurface& exact) {
    for (int p = 0; p < net.patchCount(); ++p) {
        Deviation scratch;
        if (!(uniformPatchDeviation(net, p, levels, exact, sampledDensity, scratch) <= tolerance)) return false;
    }
    return true;
}

// `grid`, found on the engine's lattice sampler, confirmed against `exact`
// (the reference, for donut check): raised in both directions while it
// misses there (float rounding between the two); {0, 0} past maxLevel.
LevelRequest confirmedUniformGrid(const ControlNet& net, LevelRequest grid, double tolerance,
                                  const ExactSurface& exact, int maxLevel) {
    while (!uniformGridMeets(net, grid, tolerance, exact)) {
        if (grid.u >= maxLevel && grid.v >= maxLevel) return {0, 0};
        grid = {std::min(grid.u + 1, maxLevel), std::min(grid.v + 1, maxLevel)};
    }
    return grid;
}

}  // namespace

Deviation measureUniformDeviation(const ControlNet& net, int level, const ExactSurface& exact, int density) {
    if (level < 2) throw Error(fmt::format("tessellation level {} is below the minimum 2", level));
    Deviation out;
    for (int p = 0; p < net.patchCount(); ++p)
        out.perPatch.push_back(uniformPatchDeviation(net, p, {level, level}, exact, density, out));
    return out;
}

std::string sampledGuarantee(double tolerance) {
    return fmt::format("sampled: every triangle within {:.4g} at its barycentric points (i, j, k) / {} (quads on both "
                       "diagonals), against the exact surface",
                       tolerance, sampledDensity);
}

AdaptiveChoice chooseAdaptive(const ControlNet& net, double tolerance, int maxLevel, const ExactSurface& exact) {
    const ExactSurface truth = exact ? exact : engineSurface(net);
    const std::vector<LevelRequest> bounded = boundedRequests(net, tolerance, maxLevel);
    AdaptiveChoice choice;
    choice.boundedTriangles = adaptiveTriangleCount(adaptiveNetLevels(net, bounded));
    std::vector<LevelRequest> requested;
    for (int p = 0; p < net.patchCount(); ++p) {
        const LevelRequest n = loweredRequest(net, p, bounded[std::size_t(p)], tolerance);
        requested.push_back({std::min(n.u, maxLevel), std::min(n.v, maxLevel)});
    }
    for (;;) {
        choice.tessellation = tessellateAdaptive(net, adaptiveNetLevels(net, requested));
        choice.deviation = measureDeviation(choice.tessellation, truth, sampledDensity);
        bool raised = false;
        for (std::size_t p = 0; p < requested.size(); ++p)
            if (!(choice.deviation.perPatch[p] <= tolerance)) {  // a NaN sample raises it too
                LevelRequest& n = requested[p];
                if (n.u >= maxLevel && n.v >= maxLevel)
                    throw Error(fmt::format("deflection {}: patch {} still deviates {:.3g} at level {}", tolerance, p,
                                            choice.deviation.perPatch[p], maxLevel));
                n = {std::min(n.u + 1, maxLevel), std::min(n.v + 1, maxLevel)};
                ++choice.raisedBySampling;
                raised = true;
            }
        if (!raised) {
            if (!net.uniformPeriodic()) splitCreases(net, NetBases(net), choice.tessellation);
            return choice;
        }
    }
}

int coarsestUniformLevel(const ControlNet& net, double tolerance, const ExactSurface& exact, int maxLevel) {
    // Searched patch by patch on the engine's lattice sampler at the density the adaptive levels are
    // chosen at (the same samples: a fair comparison), then confirmed against `exact`.
    int level = 2;
    for (int p = 0; p < net.patchCount(); ++p) {
        UniformGridTest test(net, p, sampledDensity);
        const auto meets = [&](int n) { return test.meets({n, n}, tolerance); };
        if (meets(level)) continue;
        // The patch needs more than `level`: double until it meets, then bisect.
        int low = level, high = level;
        while (!meets(high)) {
            if (high >= maxLevel) return 0;
            low = high;
            high = std::min(maxLevel, 2 * high - 1);
        }
        while (high - low > 1) {
            const int middle = (low + high) / 2;
            (meets(middle) ? high : low) = middle;
        }
        level = high;
    }
    return confirmedUniformGrid(net, {level, level}, tolerance, exact, maxLevel).u;
}

}  // namespace donut

namespace donut {

LevelRequest coarsestUniformGrid(const ControlNet& net, double tolerance, const ExactSurface& exact, int square,
                                 int maxLevel) {
    if (square < 2) return {0, 0};
    // Searched on the engine's lattice sampler (fast), then confirmed against `exact`.
    std::vector<UniformGridTest> tests;
    for (int p = 0; p < net.patchCount(); ++p) tests.emplace_back(net, p, sampledDensity);
    std::size_t failed = 0;  // the patch that failed last goes first
    const auto meets = [&](int nu, int nv) {
        for (std::size_t k = 0; k < tests.size(); ++k) {
            const std::size_t p = (failed + k) % tests.size();
            if (!tests[p].meets({nu, nv}, tolerance)) return failed = p, false;
        }
        return true;
    };
    const LevelRequest grid =
        confirmedUniformGrid(net, fewestCells(meets, {square, square}, {maxLevel, maxLevel}), tolerance, exact, maxLevel);
    return grid.u == 0 ? LevelRequest{square, square} : grid;
}

}  // namespace donut
