#pragma once
// OpenCASCADE as donut-bench's measured peer (issue 38), built only where
// DONUT_HAVE_OCCT: the net as OCCT's exact surface (cad/occt_surface.h's
// toOcctSurface, whose parameters are donut's knots), evaluated by
// Geom_BSplineSurface::D1 per vertex, and meshed by BRepMesh_IncrementalMesh.
// This header names no OCCT type (few translation units see OCCT's headers).
#include "benchmarks/surface_evaluator.h"
#include "engine/mesh/adaptive_mesh.h"
#include "engine/surface/control_net.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace donut::bench {

// Where parameter (x, y) of the knot domain lies: the patch of the non-empty
// spans holding it and its local (u, v) in [0, 1] (clamped to the domain).
std::pair<PatchId, glm::dvec2> locateInPatch(const ControlNet& net, glm::dvec2 knotParameter);
// The knot-domain parameter of (patch, u, v), and the spans' lengths there
// (a local derivative is the global one times its span's length).
struct KnotParameter {
    glm::dvec2 at{0.0};
    glm::dvec2 spanLength{1.0};
};
KnotParameter knotParameter(const ControlNet& net, PatchId patch, double u, double v);

struct OcctPoint {
    glm::dvec3 position{0.0};
    glm::dvec3 du{0.0};  // in the patch's local parameters, as donut's tangents
    glm::dvec3 dv{0.0};
};

// The net's OCCT surface, evaluated one point at a time.
class OcctSurface {
public:
    explicit OcctSurface(const ControlNet& net);
    ~OcctSurface();
    // LocalD1 on the patch's span: its own one-sided tangents at its edges, as donut's.
    OcctPoint at(PatchId patch, double u, double v) const;
    // Plain D1 (occt_d1's call): the same except at an edge, where OCCT takes the span after it
    // (a crease's other side), so only for the owning patch's parameter (netGrid's rule).
    OcctPoint atOwner(PatchId patch, double u, double v) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// occt_d1 (threads 1) and occt_d1_parallel (0: every hardware thread): D1 at
// every vertex of netGrid(net, level), the owning patch's parameter (as
// evaluateNetGrid), into the SurfaceSamples layout.
std::unique_ptr<SurfaceEvaluator> createOcctD1Evaluator(int threads);
void addOcctEvaluators(std::vector<EvaluatorEntry>& entries);

// BRepMesh_IncrementalMesh of the surface's face at linear deflection D
// (absolute, the angular one OCCT's default 0.5 rad), in parallel: the
// triangles with each node's position and knot-domain parameter.
struct ParameterMesh {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec2> parameters;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};
ParameterMesh occtBRepMesh(const ControlNet& net, double deflection);

// A mesh's deviation from the reference surface by `donut check
// --deflection`'s sampler (reference::addTriangleDeviation, each sample's
// knot parameter located in its patch), and how many triangles have a
// sample beyond `tolerance`.
// The sampler measures to the surface point at the sample's parameter (an
// upper bound of the distance to the surface); on the triangles it finds
// over D each sample is also taken to its closest surface point (Gauss-Newton
// from that parameter), which says whether the mesh truly leaves D.
struct MeshDeviation {
    Deviation deviation;
    std::size_t trianglesOver = 0;
    std::size_t trianglesOverClosest = 0;  // of those, the ones with a sample over D from its closest point
    double worstClosest = 0.0;             // the largest closest-point distance on them (0: none over)
};
MeshDeviation meshDeviation(const ControlNet& net, const ParameterMesh& mesh, double tolerance);
// donut's adaptive mesh by the same sampler (reference::checkDeviation, what `donut check --deflection` reports).
Deviation adaptiveDeviation(const ControlNet& net, const AdaptiveTessellation& tessellation);

// "OpenCASCADE 7.6.3": for the benchmark context.
std::string occtVersion();

}  // namespace donut::bench
