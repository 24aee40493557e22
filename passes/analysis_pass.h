#pragma once
// Surface analysis on the GPU (docs/analysis.md): per vertex of the grid an
// EvaluatePass wrote (the same layout, netGrid), shaders/analysis_evaluate.comp
// evaluates the exact second derivatives and writes (K, H, k1, singular) into
// a buffer of its own, which surface.vert reads in the analysis modes. Built
// and allocated only when an analysis mode is shown: the production pass
// keeps its speed and memory. Any kind of net.
#include "engine/surface/control_net.h"
#include "engine/surface/surface_grid.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"

#include <glm/vec4.hpp>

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
    // (the EvaluatePass it goes with checked it).
    bool evaluate(const ControlNet& net, int level);

    const SurfaceGrid& grid() const { return grid_; }
    // Per vertex (K, H, k1, 1 where singular else 0); k2 = 2H - k1.
    const gl::Buffer& curvature() const { return curvature_; }
    std::vector<glm::vec4> readBack() const { return curvature_.read<glm::vec4>(); }
    // At BINDING_SURFACE_CURVATURE, for surface.vert.
    void bindForDraw() const;

private:
    void upload(const ControlNet& net);

    gl::Program program_;
    gl::Buffer points_, bases_, dispatch_, curvature_;
    int rowStride_ = 0;
    std::optional<ControlNet> net_;
    SurfaceGrid grid_{};
};

}  // namespace donut
