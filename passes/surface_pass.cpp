#include "passes/surface_pass.h"

#include "engine/base/error.h"
#include "engine/scene/bump_gradient.h"
#include "engine/scene/draw_level.h"
#include "engine/scene/shading.h"
#include "engine/surface/spline_direction.h"
#include "passes/adaptive_pass.h"
#include "passes/analysis_pass.h"
#include "passes/device_tuning.h"
#include "shaders/bindings.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include <fmt/format.h>

#include <vector>

namespace donut {

namespace {

// A grouped instance's indices stay within 4 MiB (a patch drawn fine has
// enough triangles that its instance costs nothing extra).
constexpr std::int64_t maxGridIndices = std::int64_t(1) << 20;

// shaders/surface_block.glsl, std140: vec4s and mat4s only, no padding rules.
struct SurfaceBlock {
    glm::mat4 view;
    glm::mat4 projection;
    glm::vec4 lightDirection;
    glm::vec4 ambientTerm, diffuseTerm, specularTerm;  // PhongTerms (engine/scene/shading.h); w: shininess
    glm::vec4 flatColour;
    glm::vec4 shape;  // orientation, bump strength, open (two-sided)
    glm::ivec4 draw;  // drawn level, patches an instance, knot-domain texture coordinates
};
static_assert(sizeof(SurfaceBlock) == 2 * 64 + 7 * 16, "SurfaceBlock must match surface_block.glsl");

// shaders/analysis.glsl's AnalysisBlock, std140 (vec4s only).
struct AnalysisBlock {
    glm::vec4 range;    // low, high
    glm::vec4 stripes;  // zebra stripes, dark share, isophote bands
    glm::vec4 zebraAxis, zebraReference, isophoteLight, pullDirection;  // eye space
};

// The modes of the adaptive mesh whose colour takes the bump, so each patch's share of the knot domain
// (ADAPTIVE_KNOT_SHARES); the analysis modes draw the grid only.
bool knotSharesMatter(SurfaceShading mode) { return mode != SurfaceShading::flatColour && !analysisMode(mode); }

}  // namespace

gl::ProgramDesc SurfacePass::programDesc(const std::string& shaderDir, bool adaptive, SurfaceShading mode,
                                         bool knotShares, bool creaseSides) {
    std::string defines = fmt::format("#define SURFACE_MODE {}", int(mode));
    if (adaptive) defines += "\n#define ADAPTIVE_MESH";
    if (adaptive && knotShares) defines += "\n#define ADAPTIVE_KNOT_SHARES";
    // Only the analysis modes' vertices fetch the curvature.
    std::string vertexDefines = !adaptive && analysisMode(mode) ? "#define SURFACE_ANALYSIS" : "";
    if (!adaptive && creaseSides) vertexDefines += "\n#define SURFACE_CREASE_SIDES";
    const char* mesh = adaptive ? (knotShares ? " (adaptive mesh, uneven knots)" : " (adaptive mesh)")
                                : (creaseSides ? " (crease sides)" : "");
    return {fmt::format("surface{}: {}", mesh, surfaceShadingModes[std::size_t(mode)].label),
            shaderDir,
            {{GL_VERTEX_SHADER, adaptive ? "adaptive_surface.vert" : "surface.vert", vertexDefines},
             {GL_FRAGMENT_SHADER, "surface.frag", defines}}};
}

std::vector<gl::ProgramDesc> SurfacePass::programDescs(const std::string& shaderDir) {
    std::vector<gl::ProgramDesc> all;
    for (const bool adaptive : {false, true})
        for (const SurfaceShadingMode& m : surfaceShadingModes) all.push_back(programDesc(shaderDir, adaptive, m.mode));
    // The adaptive mesh of uneven knots, in the modes drawAdaptive takes that read the bump.
    for (const SurfaceShadingMode& m : surfaceShadingModes)
        if (knotSharesMatter(m.mode)) all.push_back(programDesc(shaderDir, true, m.mode, true));
    for (const SurfaceShadingMode& m : surfaceShadingModes) all.push_back(programDesc(shaderDir, false, m.mode, false, true));
    return all;
}

const SurfacePass::ProgramState& SurfacePass::program(bool adaptive, SurfaceShading mode, bool knotShares,
                                                      bool creaseSides) {
    knotShares = adaptive && knotShares && knotSharesMatter(mode);
    creaseSides = !adaptive && creaseSides;
    auto& programs = adaptive ? (knotShares ? adaptiveKnotSharesPrograms_ : adaptivePrograms_)
                              : (creaseSides ? gridCreasePrograms_ : gridPrograms_);
    std::optional<ProgramState>& slot = programs[std::size_t(mode)];
    if (!slot) {
        gl::Program linked(programDesc(shaderDir_, adaptive, mode, knotShares, creaseSides));
        const GLint grid = linked.uniform("uGrid");
        const GLint open = linked.uniform("uGridOpen");  // -1 where unused (the adaptive mesh): glUniform ignores it
        slot = ProgramState{std::move(linked), grid, open};
    }
    return *slot;
}

SurfacePass::SurfacePass(const SurfacePassDesc& desc)
    : shaderDir_(desc.shaderDir),
      vertexArray_(gl::emptyVertexArray("surface (vertex pulling)")),
      block_({"surface pass state (SurfaceBlock)", sizeof(SurfaceBlock), nullptr, GL_DYNAMIC_DRAW}) {
    const DrawTuning device = drawTuning();
    maxPatchesPerInstance_ = desc.maxPatchesPerInstance > 0 ? desc.maxPatchesPerInstance : device.maxPatchesPerInstance;
    groupPatchesAbove_ = device.groupPatchesAbove;
    program(false, SurfaceShading::shaded);  // now: a shader that does not build fails at start-up
}

void SurfacePass::setBumpMap(const HeightField* field) {
    if (field == nullptr || field->empty()) {
        bumpSlopes_ = {};
        return;
    }
    const BumpSlopes slopes = bumpSlopes(*field);
    bumpSlopes_ = gl::Texture2D({"bump slopes (dT/ds, dT/dt)", slopes.width, slopes.height, GL_RG32F, GL_RG, GL_FLOAT,
                                 slopes.values.data(), GL_LINEAR, GL_REPEAT});
}

void SurfacePass::setDomain(const ControlNet& net) {
    const auto fractions = [](const SplineDirection& direction, int points) {
        std::vector<float> f;
        if (uniformlySpaced(direction, points)) return f;
        for (const double x : patchDomainFractions(direction, points)) f.push_back(float(x));
        return f;
    };
    std::vector<float> u = fractions(net.uDirection(), net.rows()), v = fractions(net.vDirection(), net.cols());
    // One direction evenly spaced and the other not: both are read from the buffer.
    if (u.empty() != v.empty()) {
        if (u.empty())
            for (int p = 0; p <= net.patchRows(); ++p) u.push_back(float(p) / float(net.patchRows()));
        else
            for (int p = 0; p <= net.patchCols(); ++p) v.push_back(float(p) / float(net.patchCols()));
    }
    if (domain_ && u == domainU_ && v == domainV_) return;
    domainU_ = std::move(u);
    domainV_ = std::move(v);
    uploadDomain();
}

void SurfacePass::uploadDomain() {
    std::vector<float> both = domainU_;
    both.insert(both.end(), domainV_.begin(), domainV_.end());
    if (both.empty()) both.assign(4, 0.0f);  // bound but never read (uDraw.z == 0)
    domain_ = gl::Buffer({"surface knot domain (patch fractions)", both.size() * sizeof(float), both.data(), GL_STATIC_DRAW});
}

void SurfacePass::ensureGridIndices(int level, int patches) {
    if (level == indexedLevel_ && patches == indexedPatches_) return;
    // One level x level grid per patch of the instance, vertex id
    // (patch * level + i) * level + j (i along u, j along v); triangles wound
    // (u, then v) so that t_u x t_v is their front.
    std::vector<std::uint32_t> indices;
    indices.reserve(std::size_t(patches) * std::size_t(level - 1) * std::size_t(level - 1) * 6);
    for (int patch = 0; patch < patches; ++patch) {
        const auto id = [level, patch](int i, int j) { return std::uint32_t((patch * level + i) * level + j); };
        for (int i = 0; i + 1 < level; ++i)
            for (int j = 0; j + 1 < level; ++j) {
                indices.insert(indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                indices.insert(indices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
            }
    }
    gridIndices_ = gl::Buffer({"surface grid indices", indices.size() * sizeof(std::uint32_t), indices.data(), GL_STATIC_DRAW});
    indexCount_ = GLsizei(indices.size());
    indexedLevel_ = level;
    indexedPatches_ = patches;
}

void SurfacePass::upload(const SurfaceDrawParams& p, int drawnLevel, int patchesPerInstance, bool open,
                         bool knotDomain) const {
    // The analysis modes judge the surface itself: no bump.
    const float bumpStrength = p.style.bump && bumpSlopes_ && !analysisMode(p.style.shading) ? p.style.bumpStrength : 0.0f;
    const PhongTerms terms = phongTerms(p.style.light, p.style.material);
    const SurfaceBlock block{p.view,
                             p.projection,
                             glm::vec4(terms.direction, 0.0f),
                             glm::vec4(terms.ambient, 0.0f),
                             glm::vec4(terms.diffuse, 0.0f),
                             glm::vec4(terms.specular, terms.shininess),
                             glm::vec4(p.wireColour, 1.0f),
                             glm::vec4(p.orientation, bumpStrength, open ? 1.0f : 0.0f, 0.0f),
                             glm::ivec4(drawnLevel, patchesPerInstance, knotDomain ? 1 : 0, 0)};
    block_.update(0, sizeof(block), &block);
    block_.bindBase(GL_UNIFORM_BUFFER, BINDING_SURFACE_BLOCK);
    // Without a bump map the shader samples nothing (uShape.y == 0), but the
    // unit is still set: no texture another pass left there (the state rule).
    if (bumpSlopes_) {
        bumpSlopes_.bind(TEXTURE_UNIT_BUMP);
    } else {
        glActiveTexture(GL_TEXTURE0 + TEXTURE_UNIT_BUMP);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
}

void SurfacePass::uploadAnalysis(const SurfaceDrawParams& p) {
    const AnalysisStyle& a = p.style.analysis;
    const glm::mat3 linear(p.view);  // rigid: directions keep their length
    const auto eye = [&](glm::vec3 world) { return glm::vec4(glm::normalize(linear * world), 0.0f); };
    const AnalysisBlock block{glm::vec4(float(p.analysisRange.low), float(p.analysisRange.high), 0.0f, 0.0f),
                              glm::vec4(float(a.zebraStripes), float(a.zebraWidth), float(a.isophoteBands), 0.0f),
                              glm::vec4(glm::vec3(zebraAxis(a.zebraDirection)), 0.0f),
                              glm::vec4(glm::vec3(zebraReference()), 0.0f),
                              glm::vec4(glm::normalize(a.isophoteLight), 0.0f),
                              eye(a.pullDirection)};
    if (!analysisBlock_)
        analysisBlock_ = gl::Buffer({"surface analysis state (AnalysisBlock)", sizeof(block), &block, GL_DYNAMIC_DRAW});
    else
        analysisBlock_.update(0, sizeof(block), &block);
    analysisBlock_.bindBase(GL_UNIFORM_BUFFER, BINDING_ANALYSIS_BLOCK);
    p.analysis->bindForDraw();
}

void SurfacePass::drawFillAndWire(bool adaptive, bool knotShares, bool creaseSides, const glm::ivec3& grid,
                                  const glm::ivec2& open, const SurfaceDrawParams& params, GLenum outwardFace,
                                  const std::function<void()>& drawCall) {
    const auto use = [&](SurfaceShading mode) {
        const ProgramState& state = program(adaptive, mode, knotShares, creaseSides);
        state.program.use();
        glUniform3i(state.gridLocation, grid.x, grid.y, grid.z);
        glUniform2i(state.openLocation, open.x, open.y);
    };
    glBindVertexArray(vertexArray_.id());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    // An open surface shows both of its sides.
    if (params.cullBackFaces && params.style.fill && open == glm::ivec2(0)) {
        glEnable(GL_CULL_FACE);
        glCullFace(outwardFace == GL_FRONT ? GL_BACK : GL_FRONT);
    }
    if (params.style.fill) {
        use(params.style.shading);
        // Push the fill back a little so wire lines on it win the depth test.
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
        drawCall();
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    if (params.style.wireframe) {
        use(SurfaceShading::flatColour);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        drawCall();
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    glDisable(GL_CULL_FACE);
    glBindVertexArray(0);
}

void SurfacePass::draw(const SurfaceBuffers& surface, const SurfaceGrid& grid, const SurfaceDrawParams& params) {
    if (params.drawnLevel != 0 && (params.drawnLevel < 2 || params.drawnLevel > grid.level))
        throw Error(fmt::format("drawn level {} is out of range (2 .. N = {})", params.drawnLevel, grid.level));
    const int drawnLevel = params.drawnLevel != 0 ? params.drawnLevel : grid.level;
    const int patches = grid.rows * grid.cols;
    const int perInstance = patchesPerInstance(patches, drawnLevel, maxPatchesPerInstance_, groupPatchesAbove_, maxGridIndices);
    ensureGridIndices(drawnLevel, perInstance);
    const bool knotDomain = !domainU_.empty();
    if (knotDomain && (int(domainU_.size()) != grid.rows + 1 || int(domainV_.size()) != grid.cols + 1))
        throw Error(fmt::format("the knot domain set for {} x {} patches does not fit the {} x {} patches drawn",
                                domainU_.size() - 1, domainV_.size() - 1, grid.rows, grid.cols));
    upload(params, drawnLevel, perInstance, !grid.closed(), knotDomain);
    if (params.style.fill && analysisMode(params.style.shading)) {
        const bool fits = params.analysis != nullptr && params.analysis->grid().vertexCount() == grid.vertexCount() &&
                          params.analysis->grid().level == grid.level &&
                          params.analysis->hasCreaseSides() == surface.hasCreaseSides();
        if (!fits)
            throw Error(fmt::format("the {} view needs the analysis pass evaluated on the grid drawn (N = {})",
                                    surfaceShadingModes[std::size_t(params.style.shading)].name, grid.level));
        uploadAnalysis(params);
    }
    surface.bindStorage();
    const bool creaseSides = surface.hasCreaseSides();
    if (creaseSides) surface.bindCreaseSides();
    if (!domain_) uploadDomain();
    domain_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_SURFACE_DOMAIN);
    const GLsizei instances = GLsizei(patches / perInstance);
    // Triangles are wound so that t_u x t_v is their front; the orientation
    // says whether that is the outside.
    drawFillAndWire(false, false, creaseSides, {grid.rows, grid.cols, grid.level},
                    {grid.openRing ? 1 : 0, grid.openTube ? 1 : 0},
                    params, params.orientation >= 0.0f ? GL_FRONT : GL_BACK, [&] {
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gridIndices_.id());
        glDrawElementsInstanced(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr, instances);
    });
}

void SurfacePass::drawAdaptive(const AdaptivePass& mesh, const SurfaceDrawParams& params, bool open) {
    if (params.style.fill && analysisMode(params.style.shading))
        throw Error(fmt::format("the {} view draws the uniform grid, not the adaptive mesh",
                                surfaceShadingModes[std::size_t(params.style.shading)].name));
    if (mesh.empty()) return;
    upload(params, 0, 1, open, false);
    // adaptive_index.comp winds every triangle outward. Uneven knots: each patch's share (surface.frag).
    drawFillAndWire(true, mesh.unevenShares(), false, {mesh.rows(), mesh.cols(), 0}, {open ? 1 : 0, 0}, params, GL_FRONT, [&] {
        mesh.bindForDraw();
        glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr);
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    });
}

}  // namespace donut
