#pragma once
// The adaptive mesh on the GPU (docs/adaptive.md), compute only; SurfacePass
// draws it (drawAdaptive) as it draws the uniform grid. Per-patch levels
// come from the CPU (export's, the tests') or are chosen on the GPU for the
// screen; then compute dispatches and one GPU-driven draw, no per-patch CPU
// work:
//   adaptive_curvature.comp each patch's sub-squares' bounds (when the net changes);
//   adaptive_levels.comp    each patch's level for a pixel tolerance on
//                           screen (engine/adaptive/adaptive_screen.h, per camera);
//   adaptive_edges.comp     the shared edges' levels, and whether any changed;
//   adaptive_scan.comp      prefix sums of each patch's vertex and triangle
//                           counts, the draw's indirect command, the totals;
//   adaptive_evaluate.comp  every packed vertex (position, t_u, t_v, the bump
//                           texture's coordinates), each shared-edge vertex once;
//   adaptive_index.comp     the triangles (interior quads, transition strips)
//                           and each one's patch.
// The levels, evaluate and index kernels give each patch patchLanes()
// invocations, several small patches to a workgroup on a big net
// (shaders/adaptive_packing.glsl; the rule is passes/device_tuning.h's).
// With levels given, the CPU sizes the buffers from them
// (adaptive_topology.h); with the screen's, they are sized once per net
// shape for the level cap (engine/adaptive/adaptive_screen.h), so nothing is read
// back to draw.
// Nets of any other kind than the seed's (clamped, non-uniform, rational):
// the same plan as the engine's (adaptive_topology.h: the patches are the
// non-empty spans, an open direction's closing blocks after them, a welded
// one closed), built by the scan, evaluate and index kernels compiled with
// ADAPTIVE_GENERAL_NET (span bases in Bezier form, homogeneous points, the
// closing blocks as entries past the patches: adaptive_layout.glsl). Their
// screen levels are chosen on the CPU per camera (the hull's nearest depth
// and widest angle for the whole patch, the span bounds' search of
// tightestBoundedRequest: sound, coarser than the seed's squares) and uploaded.
#include "engine/adaptive/adaptive_levels.h"
#include "engine/adaptive/adaptive_screen.h"
#include "engine/surface/control_net.h"
#include "passes/device_tuning.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"
#include "passes/surface_buffers.h"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace donut {

struct AdaptivePassDesc {
    std::string shaderDir;
    // For the screen's levels: the buffers of a whole net at the level cap
    // fit in this (engine/adaptive/adaptive_screen.h's screenLevelCap).
    std::int64_t memoryBudgetBytes = 128ll << 20;
    // Invocations per workgroup of the kernels (a power of two up to 64);
    // 0: the device's (passes/device_tuning.h's adaptiveTuning).
    int groupSize = 0;
    // Invocations per patch in the levels, evaluate and index kernels (a
    // power of two up to groupSize); 0: the device's rule for the net's size
    // (adaptivePatchLanes). Any gives the same mesh, bit for bit.
    int patchLanes = 0;
};

// What the last evaluation made.
struct AdaptiveStats {
    std::size_t vertices = 0, triangles = 0;
    int lowestLevel = 0, highestLevel = 0;  // of interiors and edges
};

class AdaptivePass {
public:
    explicit AdaptivePass(const AdaptivePassDesc& desc);  // with the current context's adaptiveTuning()
    AdaptivePass(const AdaptivePassDesc& desc, const AdaptiveTuning& tuning);
    // The programs it builds with `tuning`, in the order of its kernels (program_test compiles them).
    static std::vector<gl::ProgramDesc> programDescs(const AdaptivePassDesc& desc, const AdaptiveTuning& tuning);

    // Evaluates `net` at `levels` (adaptiveNetLevels' shape: open where the
    // net is clamped, closed where periodic or welded); `orientation` is
    // netOrientation(net) (the triangles are wound outward). Throws
    // donut::Error for levels of another net.
    void evaluate(const ControlNet& net, const AdaptiveLevels& levels, float orientation);

    // Evaluates `net` at levels the GPU chooses for `screen` (at most
    // levelCap()), when the net's revision or the screen changed since the
    // last call; returns whether it dispatched. Throws donut::Error for a
    // tolerance that is not positive or a screen with no size.
    bool evaluate(const ControlNet& net, std::uint64_t revision, const ScreenView& screen, float orientation);
    // True when that call would return at once.
    bool upToDate(const ControlNet& net, std::uint64_t revision, const ScreenView& screen) const {
        return sameNet(net, revision) && screen_ == screen;
    }

    // The screen's cap on a patch level for a net of this many patches.
    int levelCap(int patches) const;
    // Invocations per patch of the per-patch kernels on a net of this many patches.
    int patchLanes(int patches) const;

    // Read back from the scan's totals (waits for the GPU) the first time
    // after an evaluation.
    AdaptiveStats stats() const;
    int rows() const { return rows_; }  // patch rows and cols (the net's non-empty spans)
    int cols() const { return cols_; }

    // The storage buffers (BINDING_POSITIONS, _TANGENTS_U, _TANGENTS_V,
    // _ADAPTIVE_TRIANGLE_PATCHES, _ADAPTIVE_OPEN, _ADAPTIVE_PATCH_DENSITY where
    // unevenShares()), the element and the indirect buffers, for
    // glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr).
    void bindForDraw() const;
    bool empty() const { return rows_ == 0; }
    // The net's knots are not evenly spaced (SurfacePass::setDomain's rule): each patch takes its own share of
    // the knot domain, and bindForDraw binds BINDING_ADAPTIVE_PATCH_DENSITY for surface.frag's bump
    // (SurfacePass draws with ADAPTIVE_KNOT_SHARES); else every patch takes 1 / rows, 1 / cols.
    bool unevenShares() const { return unevenShares_; }

    // Read-backs for tests (wait for the GPU). Positions and indices are
    // those of the last evaluation only up to stats().vertices / .triangles.
    std::vector<glm::vec4> readPositions() const { return vertices_.positions().read<glm::vec4>(); }
    std::vector<glm::vec4> readTangentsU() const { return vertices_.tangentsU().read<glm::vec4>(); }
    std::vector<glm::vec4> readTangentsV() const { return vertices_.tangentsV().read<glm::vec4>(); }
    std::vector<std::uint32_t> readIndices() const { return indices_.read<std::uint32_t>(); }
    std::vector<std::uint32_t> readTrianglePatches() const { return trianglePatches_.read<std::uint32_t>(); }
    std::vector<std::uint32_t> readCommand() const { return command_.read<std::uint32_t>(); }
    // (interiorU, edgeU, edgeV, interiorV) per patch; on other nets than the seed's then the closing
    // blocks' (closingU[c] in .y, closingV[r] in .z; adaptive_layout.glsl).
    std::vector<glm::ivec4> readLevels() const { return levels_.read<glm::ivec4>(); }

private:
    void reserve(std::size_t vertices, std::size_t triangles);
    void setNet(const ControlNet& net);
    void uploadLevels(const AdaptiveLevels& levels);
    // The general kernels (scan, evaluate, index), built on the first net that needs them.
    void buildGeneralPrograms();
    bool evaluateGeneralForScreen(const ControlNet& net, std::uint64_t revision, const ScreenView& screen,
                                  float orientation);
    void build();  // scan, evaluate, index (buffers and parameters bound)
    // Writes and binds the kernels' AdaptiveParams block (screen: the levels
    // kernel's view and tolerance; none when the levels come from the CPU).
    void bindParams(const ScreenView* screen, float orientation) const;
    void setChanged(bool changed) const;
    void setOpen(glm::ivec2 open);  // open_, and the draw's copy of it
    // The bound program over every patch, patchLanes() invocations each (adaptive_packing.glsl).
    AdaptivePass(const AdaptivePassDesc& desc, const AdaptiveTuning& tuning, const std::vector<gl::ProgramDesc>& programs);
    void dispatchPatches(const gl::Program& program, int entries) const;
    void bindStorage() const;  // every buffer at its binding (shaders/bindings.h)
    bool sameNet(const ControlNet& net, std::uint64_t revision) const {
        return revision_ == revision && rows_ == net.patchRows() && cols_ == net.patchCols();
    }

    std::int64_t memoryBudgetBytes_;
    int groupSize_;
    int targetWorkgroups_;
    int patchLanes_;  // the desc's, or 0: the device's rule
    gl::Program curvature_, levelsFromScreen_, edges_, scan_, evaluate_, index_;
    std::vector<gl::ProgramDesc> generalDescs_;
    std::optional<gl::Program> generalScan_, generalEvaluate_, generalIndex_;
    glm::ivec2 open_{0};     // of the levels evaluated (general nets)
    gl::Buffer openBuffer_;  // open_, for adaptive_surface.vert's texture coordinates
    gl::Buffer lines_;  // the general kernels' span bases, point offsets and domains (adaptive_evaluate.comp)
    gl::Buffer patchDensity_;   // per patch, 1 / its share of s and t (where unevenShares_)
    bool unevenShares_ = false;
    gl::Buffer points_, curvatureBounds_, cells_, requests_, levels_, offsets_, indices_, trianglePatches_, command_, stats_, changed_, params_;
    SurfaceBuffers vertices_;
    int rows_ = 0, cols_ = 0;
    bool general_ = false;  // the net is not of the seed's kind
    int entries_ = 0;       // patches, then closing blocks
    std::vector<LocalCurvature> spanBounds_;  // general nets' per patch, for the screen's levels
    std::optional<AdaptiveLevels> screenLevels_;  // the last the CPU chose for the screen (general nets)
    std::size_t vertexCapacity_ = 0, triangleCapacity_ = 0;
    std::optional<std::uint64_t> revision_;  // of the net in points_ and curvatureBounds_
    std::optional<ScreenView> screen_;   // of the levels, when the GPU chose them
    mutable std::optional<AdaptiveStats> statsCache_;
};

}  // namespace donut
