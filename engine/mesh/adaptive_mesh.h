#pragma once
// Adaptive tessellation, step three: the surface evaluated at the adaptive
// levels (on the CPU, in double, rounded to float as written), its chordal
// deviation measured by sampling, and the levels for a tolerance: the bound's
// levels (adaptive_levels.h), confirmed by sampling against the exact surface.
// No GL in here; docs/adaptive.md.
#include "engine/adaptive/adaptive_sampling.h"
#include "engine/adaptive/adaptive_topology.h"
#include "engine/mesh/surface_mesh.h"

#include <glm/vec2.hpp>

#include <glm/vec3.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace donut {

// The exact surface point of (patch, u, v): the engine's evaluateSurface, or
// the independent Cox-de Boor reference of reference/.
using ExactSurface = std::function<glm::dvec3(PatchId, double u, double v)>;
ExactSurface engineSurface(const ControlNet& net);

struct AdaptiveTessellation {
    AdaptiveLevels levels;
    std::vector<std::uint32_t> offsets;    // packed layout, adaptive_topology.h
    std::vector<AdaptiveVertex> vertices;  // (patch, u, v) of each mesh vertex
    SurfaceMesh mesh;                      // closed, wound and normalled outward as buildSurfaceMesh's
    // Vertices offsets.back() on (chooseAdaptive's only) are copies at creases, with the far side's
    // normal: creaseCopyOf[k] is the vertex that offsets.back() + k copies, at its position bit for bit.
    std::vector<std::uint32_t> creaseCopyOf;

    std::size_t triangleCount() const { return 2 * mesh.quads.size() + mesh.triangles.size(); }
    // The vertex of the packed layout that mesh vertex i is (itself, or the one a crease copy copies).
    std::uint32_t layoutVertex(std::uint32_t i) const {
        return i < offsets.back() ? i : creaseCopyOf[i - offsets.back()];
    }
};

// The net's levels for these requests: open where a direction is clamped,
// except a welded one (net_mesh.h: its first and last rows of points and
// weights the same), which is closed: its ends share one edge of vertices,
// evaluated at the first patch's parameter 0 (watertight).
AdaptiveLevels adaptiveNetLevels(const ControlNet& net, const std::vector<LevelRequest>& requested);

// Every vertex evaluated once (in double, rounded to float), faces wound
// outward (an open surface: about t_u x t_v, its front), normals by
// robust_normal.h's rule (at a singular vertex the direction of the faces
// around it). The vertices are the packed layout's, no more (the GPU's). `levels` are open where the net is clamped, or closed where it
// is welded.
AdaptiveTessellation tessellateAdaptive(const ControlNet& net, const AdaptiveLevels& levels);

// (s, t) of each vertex along the knot domain (patchDomainFractions): in
// [0, 1) around a closed direction, [0, 1] along an open one (netTexCoords's
// rule, net_mesh.h). The seed's kind gives adaptiveTexCoords exactly.
std::vector<glm::vec2> adaptiveNetTexCoords(const ControlNet& net, const AdaptiveTessellation& tessellation);

// The largest distance from a sampled point of a face to the exact surface at
// the same parameter (an upper bound of its distance to the surface). Each
// triangle is sampled at the barycentric points (i, j, k) / density,
// i + j + k = density; each quad on both of its diagonals, since a reader may
// split it either way.
struct Deviation {
    double worst = 0.0;
    PatchId patch;
    double u = 0.0, v = 0.0;   // where it is worst
    std::size_t samples = 0;
    std::vector<double> perPatch;  // worst per patch
};
inline constexpr int defaultSampleDensity = 4;
Deviation measureDeviation(const AdaptiveTessellation& tessellation, const ExactSurface& exact,
                           int density = defaultSampleDensity);

// The same for the uniform level-N grid (today's export), from its float samples.
Deviation measureUniformDeviation(const ControlNet& net, int level, const ExactSurface& exact,
                                  int density = defaultSampleDensity);

struct AdaptiveChoice {
    AdaptiveTessellation tessellation;
    Deviation deviation;            // measured on the result, at sampledDensity
    std::size_t boundedTriangles = 0;  // at the bound's levels, before lowering
    int raisedBySampling = 0;       // patch raises the whole mesh's samples needed after the lowering
};

// What an export's levels guarantee, in one line (export and check print it).
std::string sampledGuarantee(double tolerance);

// Levels whose faces meet `tolerance` by the bound (each direction its own),
// each patch then lowered while its uniform grid's dense samples stay within
// it (adaptive_sampling.h), and the whole mesh sampled at sampledDensity: a
// patch whose samples exceed it (a transition strip, a shared edge a
// neighbour's lowering made coarser, float rounding) is raised in both
// directions until none does. Then, where a triple knot (a crease) turns
// the normal by more than creaseDegrees (net_mesh.h), the faces on the far
// side of it from a vertex's owner get a copy of the vertex, at the same
// position bit for bit, with their own patch's tangents and normal
// (creaseCopyOf). Throws donut::Error for a tolerance that is not positive,
// or one that needs a level above maxLevel.
AdaptiveChoice chooseAdaptive(const ControlNet& net, double tolerance, int maxLevel = maxAdaptiveLevel,
                              const ExactSurface& exact = {});

// The coarsest uniform N whose samples are within `tolerance`: searched
// patch by patch (N meets it when every patch does) on the lattice sampler
// at sampledDensity, the density the adaptive levels are chosen at (the same
// samples: a fair comparison), then confirmed against `exact` (the reference,
// for donut check) and raised while it misses there; at most maxLevel, 0 when
// none meets it.
int coarsestUniformLevel(const ControlNet& net, double tolerance, const ExactSurface& exact,
                         int maxLevel = maxAdaptiveLevel);

// The coarsest uniform grid N_u x N_v (fewest cells) for every patch, found
// and confirmed the same way, searched from the square level `square`
// (coarsestUniformLevel's); {0, 0} when square is 0.
LevelRequest coarsestUniformGrid(const ControlNet& net, double tolerance, const ExactSurface& exact, int square,
                                 int maxLevel = maxAdaptiveLevel);

}  // namespace donut
