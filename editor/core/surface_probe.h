#pragma once
// The curvature probe of the analysis views (docs/analysis.md): the exact
// K, H, k1, k2, radii and principal directions at one surface point, on the
// CPU in double (evaluateNurbs and engine/surface/curvature.h: exact second
// derivatives, about the outward normal as the analysis pass's views are),
// under the pointer or else at the active control point's surface position
// (its Greville abscissae). No GL: the HUD prints probeLines(), the
// overlay draws principalSegments().
#include "editor/core/picking.h"

#include "engine/scene/orbit_camera.h"
#include "engine/surface/control_net.h"
#include "engine/surface/curvature.h"
#include "engine/surface/net_refine.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace donut::editor {

class Editor;

struct SurfaceProbe {
    PatchId patch;
    double u = 0.0, v = 0.0;  // the patch's local parameters, [0, 1]
    glm::dvec3 position{0.0};
    SurfaceCurvature curvature;  // about the outward normal (netOrientation)
    bool underPointer = false;   // else at the active point
    int point = -1;              // the active point it was taken for
};

// At patch `patch`'s local (u, v); `orientation` is netOrientation(net): -1
// turns the curvature to the outward normal (n, H, k1,2 and L, M, N negated,
// k1 <-> k2 and their directions swapped: (d1, d2, n) stays right-handed).
SurfaceProbe probeAt(const ControlNet& net, PatchId patch, double u, double v, float orientation);
// At control point `point`'s Greville abscissae (the average of the three
// knots its basis function spans, in each direction).
SurfaceProbe probeAtPoint(const ControlNet& net, int point, float orientation);
// The Greville abscissa of row (rows) or column (cols) `index`: a global parameter.
double grevilleParameter(const ControlNet& net, RefineDirection direction, int index);

// The HUD's lines: where, K and H, k1 and k2, the radii 1/|k| ("inf" where
// k = 0), or "singular" in place of the numbers.
std::vector<std::string> probeLines(const SurfaceProbe& probe);

struct ProbeSegment {
    glm::vec3 a{0.0f}, b{0.0f};
};
// The two principal directions through the probe's point, `length` long
// each: [0] along k1's direction, [1] along k2's. None where singular.
std::vector<ProbeSegment> principalSegments(const SurfaceProbe& probe, double length);
// World units that `pixels` pixels span at `point`'s depth (the pinhole model).
double worldLength(const OrbitCamera& camera, const Viewport& viewport, const glm::dvec3& point, double pixels);

// The probe as the editor stands: under the pointer (SelectionController's
// hover) when it is on the surface, else at the active point, else none;
// computed again only when the net, the pointer, the camera, the viewport
// or the active point changed.
class ProbeTracker {
public:
    const std::optional<SurfaceProbe>& update(const Editor& editor);
    const std::optional<SurfaceProbe>& probe() const { return probe_; }

private:
    struct Key {
        std::uint64_t netRevision = 0;
        std::optional<glm::vec2> pointer;
        std::optional<int> active;
        glm::mat4 view{1.0f};
        float fov = 0.0f;
        Viewport viewport;
        bool operator==(const Key&) const = default;
    };
    std::optional<Key> key_;
    std::optional<SurfaceProbe> probe_;
    std::uint64_t orientationRevision_ = 0;
    float orientation_ = 1.0f;
};

}  // namespace donut::editor
