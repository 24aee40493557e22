#include "engine/mesh/mesh_curvature.h"

#include "engine/surface/curvature.h"
#include "engine/surface/nurbs_evaluator.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <vector>

namespace donut {

namespace {

// One direction's patch and local parameter at a grid line: its owner, and
// where the line is a patch edge with a patch before it, that patch at 1.
struct LineSides {
    int patch = 0;
    double local = 0.0;
    bool hasBefore = false;
    int before = 0;
};
LineSides sidesOf(int line, int patches, int span, bool periodic) {
    LineSides s;
    s.patch = std::min(line / span, patches - 1);
    s.local = double(line - s.patch * span) / double(span);
    s.hasBefore = line % span == 0 && (line > 0 || periodic) && s.local == 0.0;
    s.before = (line / span - 1 + patches) % patches;
    return s;
}

// H about the mesh's own normals (outward on a closed surface), as the file writes them.
void push(SurfaceMesh& mesh, const SurfaceCurvature& c) {
    mesh.gaussianCurvature.push_back(float(c.gaussian));
    mesh.meanCurvature.push_back(float(c.mean * double(mesh.orientation)));
}

}  // namespace

void addGridCurvature(SurfaceMesh& mesh, const ControlNet& net, const SurfaceGrid& grid) {
    const NetBases bases(net);
    const std::size_t count = mesh.positions.size();
    mesh.gaussianCurvature.clear();
    mesh.meanCurvature.clear();
    std::vector<bool> seen(grid.vertexCount(), false);
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = mesh.gridVertex.empty() ? k : mesh.gridVertex[k];
        const LineSides u = sidesOf(int(i / std::size_t(grid.tubeCount())), grid.rows, grid.span(), !grid.openRing);
        const LineSides v = sidesOf(int(i % std::size_t(grid.tubeCount())), grid.cols, grid.span(), !grid.openTube);
        const auto at = [&](bool beforeU, bool beforeV) {
            return evaluateNurbs(net, bases, {beforeU ? u.before : u.patch, beforeV ? v.before : v.patch},
                                 beforeU ? 1.0 : u.local, beforeV ? 1.0 : v.local);
        };
        if (!seen[i]) {  // the grid vertex itself, on its owner
            seen[i] = true;
            push(mesh, surfaceCurvature(at(false, false)));
            continue;
        }
        // A crease copy: the side before the crease whose normal it carries.
        SurfaceCurvature best;
        double bestDot = -2.0;
        for (const bool beforeU : {false, true})
            for (const bool beforeV : {false, true}) {
                if ((!beforeU && !beforeV) || (beforeU && !u.hasBefore) || (beforeV && !v.hasBefore)) continue;
                const SurfaceCurvature c = surfaceCurvature(at(beforeU, beforeV));
                const double d = glm::dot(c.normal * double(mesh.orientation), glm::dvec3(mesh.normals[k]));
                if (d > bestDot) {
                    bestDot = d;
                    best = c;
                }
            }
        push(mesh, best);
    }
}

void addAdaptiveCurvature(AdaptiveTessellation& t, const ControlNet& net) {
    const NetBases bases(net);
    SurfaceMesh& mesh = t.mesh;
    mesh.gaussianCurvature.clear();
    mesh.meanCurvature.clear();
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
        const AdaptiveVertex& a = t.vertices[t.layoutVertex(std::uint32_t(k))];
        push(mesh, surfaceCurvature(evaluateNurbs(net, bases, net.patch(a.patch), a.u, a.v)));
    }
}

}  // namespace donut
