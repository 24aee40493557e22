#pragma once
// Surface analysis on the GPU (docs/analysis.md): per vertex of the grid an
// EvaluatePass wrote (the same layout, netGrid), shaders/analysis_evaluate.comp
// evaluates the exact second derivatives and writes (K, H, k1, singular) into
// a buffer of its own, which surface.vert reads in the analysis modes. Built
// and allocated only when an analysis mode is shown: the production pass
// keeps its speed and memory. Any kind of net. Keyed by the net's revision
// as EvaluatePass is: an edit re-evaluates only the vertices of the patches
// that use the moved points (each vertex is computed alone, so bit for bit
// what a full pass writes there).
#include "engine/surface/control_net.h"
#include "engine/surface/crease_sides.h"
#include "engine/surface/edit_region.h"
#include "engine/surface/surface_grid.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"

#include <glm/vec4.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace donut {

class AnalysisPass {
public:
    // Throws donut::Error when the kernel does not compile.
    explicit AnalysisPass(const std::string& shaderDir);
    static gl::ProgramDesc programDesc(const std::string& shaderDir);

    // Evaluates `net` at `level` unless it is the net and level of the last
    // call; returns whether it dispatched. The level's range is the caller's
    // (the EvaluatePass it goes with checked it). `revision`
    // (engine/surface/net_revision.h): the last call's revision at the same
    // level returns at once, without looking at the net; a new one compares
    // with the last net only to find which points moved. 0: the net is compared.
    bool evaluate(const ControlNet& net, int level, std::uint64_t revision = 0);
    // Patches the last dispatch evaluated: all of them, or those an edit touched.
    int lastDispatchedPatches() const { return lastDispatchedPatches_; }

    const SurfaceGrid& grid() const { return grid_; }
    // Per vertex (K, H, k1, 1 where singular else 0); k2 = 2H - k1.
    const gl::Buffer& curvature() const { return curvature_; }
    // The grid's vertices (netGrid's layout).
    std::vector<glm::vec4> readBack() const;
    // A net with a crease: after the grid's, the values of its crease sides
    // (engine/surface/crease_sides.h, on the CPU), which surface.vert's crease variant reads.
    bool hasCreaseSides() const { return sideCount_ > 0; }
    std::vector<glm::vec4> readBackCreaseSides() const;
    // At BINDING_SURFACE_CURVATURE, for surface.vert.
    void bindForDraw() const;

private:
    void upload(const ControlNet& net);
    void writeCreaseSides(const ControlNet& net, const CreaseSides& sides);
    // The patch runs an edit from the last net touches; empty: a full pass
    // (no net yet, another size, knots, closures or weight scale).
    std::optional<std::vector<PatchRun>> partialRuns(const ControlNet& net, const std::vector<int>& moved) const;
    void uploadMovedPoints(const ControlNet& net, const std::vector<int>& moved);
    // One workgroup row per run (its patches' vertices, as the grid owns them).
    void dispatchRuns(const std::vector<PatchRun>& runs);

    gl::Program program_;
    gl::Buffer points_, bases_, dispatch_, regions_, curvature_;
    int rowStride_ = 0;
    std::optional<ControlNet> net_;
    std::uint64_t revision_ = 0;  // of net_, 0: unknown
    int lastDispatchedPatches_ = 0;
    std::size_t sideCount_ = 0;
    SurfaceGrid grid_{};
};

}  // namespace donut
