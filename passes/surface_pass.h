#pragma once
// Draws the evaluated surface: one index buffer for a single grid,
// glDrawElementsInstanced with one instance per patch, vertices pulled from
// the SurfaceBuffers an evaluator wrote, shaded with the seed's bump-mapped Phong.
// The drawn grid is the evaluated N x N one, or a sub-grid of it
// (engine/scene/draw_level.h). An open grid (a clamped direction) is drawn
// without wrapping, both sides lit (the one that faces the eye), nothing
// culled. Texture coordinates follow the knot domain (setDomain). Or the adaptive mesh an AdaptivePass computed, by
// its indirect command, shaded the same (surface.frag serves both). The
// pass's state goes to the GPU as one uniform block.
#include "engine/scene/bump_image.h"
#include "engine/scene/scene_style.h"
#include "engine/surface/control_net.h"
#include "engine/surface/surface_grid.h"
#include "passes/gl/buffer.h"
#include "passes/gl/program.h"
#include "passes/gl/texture.h"
#include "passes/surface_buffers.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>
#include <functional>
#include <optional>
#include <string>

namespace donut {

class AdaptivePass;
class AnalysisPass;

// The style (its level-of-detail choice, `exact`, is the caller's: SceneRenderer)
// and what the draw needs beyond it.
struct SurfaceDrawParams {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    SceneStyle style;
    glm::vec3 wireColour{0.1f, 0.1f, 0.1f};
    float orientation = 1.0f;  // outwardOrientation() of the surface
    int drawnLevel = 0;        // 2 .. N vertices per drawn patch edge; 0 draws every evaluated vertex
    // The surface is closed: its inside never shows, so the fill skips the
    // triangles facing away (about half). Wire alone keeps them (see-through).
    bool cullBackFaces = true;
    // The analysis modes (docs/analysis.md) read the per-vertex curvature of
    // this pass, evaluated on the grid drawn, and map values over this range
    // (the typed one or automaticRange: SceneRenderer resolves it).
    const AnalysisPass* analysis = nullptr;
    AnalysisRange analysisRange;
};

struct SurfacePassDesc {
    std::string shaderDir;
    // Patches one instance of the grid may draw on big nets
    // (engine/scene/draw_level.h's patchesPerInstance); 0: the device's
    // (DrawTuning::maxPatchesPerInstance).
    int maxPatchesPerInstance = 0;
};

class SurfacePass {
public:
    explicit SurfacePass(const SurfacePassDesc& desc);

    // Where the patches of `net` lie in its knot domain, for the texture
    // coordinates of the grids drawn next (engine/surface/spline_direction.h's
    // patchDomainFractions); evenly spaced knots keep the seed's formula. The
    // grid drawn must then have the net's patch rows and columns. Uploads only
    // what changed.
    void setDomain(const ControlNet& net);

    // nullptr (or an empty field) draws without bump. Takes the slopes once
    // (engine/scene/bump_gradient.h): the shader samples those.
    void setBumpMap(const HeightField* field);

    // Draws into the bound framebuffer with depth test on.
    void draw(const SurfaceBuffers& surface, const SurfaceGrid& grid, const SurfaceDrawParams& params);
    // The adaptive mesh (its triangles are wound outward, or t_u x t_v on an
    // open surface; drawnLevel is not used). `open`: the net has a clamped
    // direction, lit on both sides and not culled, as an open grid is.
    void drawAdaptive(const AdaptivePass& mesh, const SurfaceDrawParams& params, bool open = false);

    // The program the pass builds for a mesh and a mode (surface.frag's
    // SURFACE_MODE, shaders/shading_modes.h), and every one of them: what
    // program_test compiles. `knotShares`: an adaptive mesh of uneven knots
    // (AdaptivePass::unevenShares), its bump by each patch's share of the
    // domain (ADAPTIVE_KNOT_SHARES); the seed's and even knots' programs are
    // built without it, unchanged.
    // `creaseSides`: the grid of a net with a crease, whose vertices read the
    // crease sides (SurfaceBuffers::hasCreaseSides, SURFACE_CREASE_SIDES);
    // every other grid's program is built without it, unchanged.
    static gl::ProgramDesc programDesc(const std::string& shaderDir, bool adaptive, SurfaceShading mode,
                                       bool knotShares = false, bool creaseSides = false);
    static std::vector<gl::ProgramDesc> programDescs(const std::string& shaderDir);

    // Triangles of the grid drawn at `drawnLevel` (0: N), before culling.
    static std::size_t triangleCount(const SurfaceGrid& grid, int drawnLevel = 0) {
        const std::size_t cells = std::size_t(drawnLevel > 0 ? drawnLevel - 1 : grid.span());
        return cells * cells * 2 * std::size_t(grid.rows * grid.cols);
    }

private:
    // domainU_ then domainV_ into domain_ (a few zeros when both are empty).
    void uploadDomain();
    // The grid's indices at `level` for `patches` patches an instance.
    void ensureGridIndices(int level, int patches);
    struct ProgramState {
        gl::Program program;
        GLint gridLocation = -1;
        GLint openLocation = -1;  // uGridOpen (surface_grid.glsl)
    };
    // The surface's program for a mesh and a mode, linked on first use.
    const ProgramState& program(bool adaptive, SurfaceShading mode, bool knotShares = false, bool creaseSides = false);
    // The state block and the bump texture, shared by every program.
    // `open`: the grid has an open direction; `knotDomain`: the domain buffer is read.
    void upload(const SurfaceDrawParams& params, int drawnLevel, int patchesPerInstance, bool open, bool knotDomain) const;
    // The analysis modes' AnalysisBlock (analysis.glsl) and the curvature buffer.
    void uploadAnalysis(const SurfaceDrawParams& params);
    // The fill, then the wire, each by `drawCall`; `outwardFace` (GL_FRONT or
    // GL_BACK) faces out of the donut, and the other is culled from the fill.
    // `grid`: uGrid, (rows, cols, N); `open`: uGridOpen, and nothing is culled.
    // `knotShares`: the fill's program reads each patch's share (programDesc).
    void drawFillAndWire(bool adaptive, bool knotShares, bool creaseSides, const glm::ivec3& grid, const glm::ivec2& open,
                         const SurfaceDrawParams& params, GLenum outwardFace, const std::function<void()>& drawCall);

    std::string shaderDir_;
    std::array<std::optional<ProgramState>, SURFACE_MODE_COUNT> gridPrograms_, adaptivePrograms_,
        adaptiveKnotSharesPrograms_,  // the adaptive mesh of uneven knots (programDesc's knotShares)
        gridCreasePrograms_;          // the grid of a net with a crease (programDesc's creaseSides)
    gl::VertexArrayName vertexArray_;
    gl::Buffer gridIndices_;
    gl::Buffer block_;
    gl::Buffer analysisBlock_;  // created on the first analysis draw
    int maxPatchesPerInstance_ = 1;
    int groupPatchesAbove_ = 0;
    int indexedLevel_ = 0, indexedPatches_ = 0;
    GLsizei indexCount_ = 0;
    gl::Texture2D bumpSlopes_;
    // setDomain's fractions, u then v; empty: evenly spaced (the seed's formula).
    std::vector<float> domainU_, domainV_;
    gl::Buffer domain_;
};

}  // namespace donut
