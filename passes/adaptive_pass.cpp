#include "passes/adaptive_pass.h"

#include "engine/adaptive/adaptive_screen.h"
#include "engine/adaptive/adaptive_topology.h"
#include "engine/adaptive/span_curvature.h"
#include "engine/base/error.h"
#include "engine/mesh/adaptive_mesh.h"
#include "engine/mesh/net_mesh.h"
#include "engine/surface/spline_direction.h"
#include "passes/device_tuning.h"
#include "shaders/bindings.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace donut {

static_assert(localCells == ADAPTIVE_CURVATURE_CELLS && ADAPTIVE_CURVATURE_GROUP_SIZE == localCells * localCells,
              "adaptive_curvature.comp bounds the engine's sub-squares");

namespace {

gl::ProgramDesc computeProgram(const AdaptivePassDesc& desc, const char* file, int groupSize, std::string defines = {}) {
    defines += fmt::format("#define ADAPTIVE_GROUP_SIZE {}", groupSize);
    return {std::string("adaptive: ") + file, desc.shaderDir, {{GL_COMPUTE_SHADER, file, defines}}};
}

bool powerOfTwoUpTo(int value, int most) { return value >= 1 && value <= most && (value & (value - 1)) == 0; }

// The device's (passes/device_tuning.h's adaptiveTuning, with the reason).
int groupSizeFor(const AdaptivePassDesc& desc, const AdaptiveTuning& tuning) {
    const int size = desc.groupSize > 0 ? desc.groupSize : tuning.groupSize;
    if (!powerOfTwoUpTo(size, ADAPTIVE_CURVATURE_GROUP_SIZE))
        throw Error(fmt::format("adaptive workgroup size {} is not a power of two up to {}", size,
                                ADAPTIVE_CURVATURE_GROUP_SIZE));
    if (desc.patchLanes != 0 && !powerOfTwoUpTo(desc.patchLanes, size))
        throw Error(fmt::format("adaptive invocations per patch {} are not a power of two up to the workgroup size {}",
                                desc.patchLanes, size));
    return size;
}

gl::Buffer storage(const std::string& label, std::size_t bytes, const void* data = nullptr) {
    return gl::Buffer({label, std::max<std::size_t>(bytes, 16), data, GL_DYNAMIC_DRAW});
}

// shaders/adaptive_params.glsl's AdaptiveParams, std140.
struct ParamsBlock {
    glm::ivec2 grid{0};
    GLint maxLevel = 0;
    GLint flip = 0;
    glm::mat4 view{1.0f};
    float tolerancePerDepth = 0.0f;
    float nearPlane = 0.0f;
    float cornerCosine = 0.0f;
    GLint patchLanes = 1;
    glm::ivec2 open{0};
    glm::ivec2 padding{0};
};
static_assert(sizeof(ParamsBlock) == 112, "std140 layout of adaptive_params.glsl");

// adaptive_evaluate.comp's PatchLine, std430.
struct PatchLine {
    glm::mat4 basis{0.0f};
    glm::ivec4 points{0};
    glm::vec4 domain{0.0f};
};
static_assert(sizeof(PatchLine) == 96, "std430 layout of adaptive_evaluate.comp's PatchLine");

// Each patch row's (or col's) line: its basis, its four point rows (times `stride`) or cols, its domain.
std::vector<PatchLine> patchLines(const SplineDirection& direction, int points, const std::vector<int>& spans,
                                  int stride) {
    const std::vector<double> fractions = patchDomainFractions(direction, points);
    std::vector<PatchLine> lines;
    for (std::size_t k = 0; k < spans.size(); ++k) {
        PatchLine line;
        line.basis = bezierBasisMatrix(spanBasis(direction, points, spans[k]));
        for (int i = 0; i < 4; ++i)
            line.points[i] = (direction.closure == Closure::periodic ? (spans[k] + i) % points : spans[k] + i) * stride;
        line.domain = {float(fractions[k]), float(fractions[k + 1] - fractions[k]), 0.0f, 0.0f};
        lines.push_back(line);
    }
    return lines;
}

// Each patch's (r * cols + c) patches per unit of s and t, the inverse of the width its texture coordinates
// take (`lines`' domain.y, rows then cols): surface.frag's bump; none where the knots are evenly spaced
// (SurfacePass::setDomain's rule: the seed's rows, cols).
std::vector<glm::vec2> patchDensities(const ControlNet& net, const std::vector<PatchLine>& lines) {
    std::vector<glm::vec2> density;
    if (uniformlySpaced(net.uDirection(), net.rows()) && uniformlySpaced(net.vDirection(), net.cols())) return density;
    for (int r = 0; r < net.patchRows(); ++r)
        for (int c = 0; c < net.patchCols(); ++c)
            density.emplace_back(1.0f / lines[std::size_t(r)].domain.y,
                                 1.0f / lines[std::size_t(net.patchRows() + c)].domain.y);
    return density;
}

// The closures the levels must have on this net (adaptiveNetLevels'): open where clamped, unless welded.
bool levelsFit(const ControlNet& net, const AdaptiveLevels& levels) {
    const auto fits = [](bool open, Closure closure, bool welded) {
        return open == (closure == Closure::clamped) || (!open && welded);
    };
    return levels.rows == net.patchRows() && levels.cols == net.patchCols() &&
           fits(levels.openU, net.uDirection().closure, weldedU(net)) &&
           fits(levels.openV, net.vDirection().closure, weldedV(net)) &&
           (!levels.openU || int(levels.closingU.size()) == levels.cols) &&
           (!levels.openV || int(levels.closingV.size()) == levels.rows);
}

std::string describeLevels(const AdaptiveLevels& levels) {
    return fmt::format("{} x {} patches{}{}", levels.rows, levels.cols, levels.openU ? ", open in u" : "",
                       levels.openV ? ", open in v" : "");
}

bool sameLevels(const AdaptiveLevels& a, const AdaptiveLevels& b) {
    return a.rows == b.rows && a.cols == b.cols && a.openU == b.openU && a.openV == b.openV &&
           a.interiorU == b.interiorU && a.interiorV == b.interiorV && a.edgeU == b.edgeU && a.edgeV == b.edgeV &&
           a.closingU == b.closingU && a.closingV == b.closingV;
}

}  // namespace

AdaptivePass::AdaptivePass(const AdaptivePassDesc& desc) : AdaptivePass(desc, adaptiveTuning()) {}

std::vector<gl::ProgramDesc> AdaptivePass::programDescs(const AdaptivePassDesc& desc, const AdaptiveTuning& tuning) {
    const int group = groupSizeFor(desc, tuning);
    return {computeProgram(desc, "adaptive_curvature.comp", group),
            computeProgram(desc, "adaptive_levels.comp", group),
            computeProgram(desc, "adaptive_edges.comp", group),
            computeProgram(desc, "adaptive_scan.comp", group,
                           fmt::format("#define ADAPTIVE_SCAN_GROUP_SIZE {}\n", tuning.scanGroupSize)),
            computeProgram(desc, "adaptive_evaluate.comp", group),
            computeProgram(desc, "adaptive_index.comp", group),
            // Nets of any other kind (built when one comes).
            computeProgram(desc, "adaptive_scan.comp", group,
                           fmt::format("#define ADAPTIVE_SCAN_GROUP_SIZE {}\n#define ADAPTIVE_GENERAL_NET\n",
                                       tuning.scanGroupSize)),
            computeProgram(desc, "adaptive_evaluate.comp", group, "#define ADAPTIVE_GENERAL_NET\n"),
            computeProgram(desc, "adaptive_index.comp", group, "#define ADAPTIVE_GENERAL_NET\n")};
}

AdaptivePass::AdaptivePass(const AdaptivePassDesc& desc, const AdaptiveTuning& tuning)
    : AdaptivePass(desc, tuning, programDescs(desc, tuning)) {}

AdaptivePass::AdaptivePass(const AdaptivePassDesc& desc, const AdaptiveTuning& tuning,
                           const std::vector<gl::ProgramDesc>& programs)
    : memoryBudgetBytes_(desc.memoryBudgetBytes),
      groupSize_(groupSizeFor(desc, tuning)),
      targetWorkgroups_(tuning.targetWorkgroups),
      patchLanes_(desc.patchLanes),
      curvature_(programs[0]),
      levelsFromScreen_(programs[1]),
      edges_(programs[2]),
      scan_(programs[3]),
      evaluate_(programs[4]),
      index_(programs[5]),
      generalDescs_(programs.begin() + 6, programs.end()),
      openBuffer_(storage("adaptive open directions (ivec2)", sizeof(glm::ivec4), glm::value_ptr(glm::ivec4(0)))),
      command_(storage("adaptive draw command (DrawElementsIndirectCommand)", 5 * sizeof(std::uint32_t))),
      stats_(storage("adaptive totals (vertices, triangles, lowest, highest level)", sizeof(glm::uvec4))),
      changed_(storage("adaptive levels or net changed (uint)", sizeof(std::uint32_t))),
      params_(gl::Buffer({"adaptive kernel parameters (AdaptiveParams)", sizeof(ParamsBlock), nullptr, GL_DYNAMIC_DRAW})) {}

void AdaptivePass::bindParams(const ScreenView* screen, float orientation) const {
    ParamsBlock block;
    block.grid = {rows_, cols_};
    block.flip = orientation < 0.0f ? 1 : 0;
    block.patchLanes = patchLanes(rows_ * cols_);
    block.open = open_;
    if (screen != nullptr) {
        block.maxLevel = levelCap(rows_ * cols_);
        block.view = screen->view;
        block.tolerancePerDepth = float(tolerancePerDepth(*screen));
        block.nearPlane = screen->nearPlane;
        block.cornerCosine = float(cornerCosine(screen->projection));
    }
    params_.update(0, sizeof(block), &block);
    params_.bindBase(GL_UNIFORM_BUFFER, BINDING_ADAPTIVE_PARAMS);
}

void AdaptivePass::bindStorage() const {
    // Each at its own binding: one call serves every kernel.
    points_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_CONTROL_POINTS);
    curvatureBounds_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_CURVATURE);
    cells_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_CELLS);
    requests_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_REQUESTS);
    levels_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_LEVELS);
    changed_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_CHANGED);
    offsets_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_OFFSETS);
    command_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_COMMAND);
    stats_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_STATS);
    vertices_.bindStorage();
    indices_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_INDICES);
    trianglePatches_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_TRIANGLE_PATCHES);
    if (general_) lines_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_NURBS);
}

void AdaptivePass::setOpen(glm::ivec2 open) {
    if (open == open_) return;
    openBuffer_.update(0, sizeof(open), &open);
    open_ = open;
}

void AdaptivePass::setChanged(bool changed) const {
    const std::uint32_t value = changed ? 1u : 0u;
    changed_.update(0, sizeof(value), &value);
}

int AdaptivePass::levelCap(int patches) const { return screenLevelCap(patches, memoryBudgetBytes_); }

int AdaptivePass::patchLanes(int patches) const {
    return patchLanes_ > 0 ? patchLanes_ : adaptivePatchLanes(patches, groupSize_, targetWorkgroups_);
}

void AdaptivePass::dispatchPatches(const gl::Program& program, int entries) const {
    program.use();
    const std::int64_t perGroup = groupSize_ / patchLanes(rows_ * cols_);
    const std::int64_t groups = (std::int64_t(entries) + perGroup - 1) / perGroup;
    // Counted over x, then y (adaptive_packing.glsl); a dimension holds at most 65 535.
    const std::int64_t across = std::min<std::int64_t>(groups, 65535);
    glDispatchCompute(GLuint(across), GLuint((groups + across - 1) / across), 1);
}

void AdaptivePass::reserve(std::size_t vertices, std::size_t triangles) {
    if (vertices > vertexCapacity_ || !vertices_) {
        vertices_.allocate(vertices, "adaptive");
        vertexCapacity_ = vertices;
    }
    if (triangles > triangleCapacity_ || !indices_) {
        indices_ = {};
        trianglePatches_ = {};
        indices_ = storage("adaptive indices", triangles * 3 * sizeof(std::uint32_t));
        trianglePatches_ = storage("adaptive triangle patches", triangles * sizeof(std::uint32_t));
        triangleCapacity_ = triangles;
    }
}

void AdaptivePass::buildGeneralPrograms() {
    if (generalScan_) return;
    gl::Program scan(generalDescs_[0]), evaluate(generalDescs_[1]), index(generalDescs_[2]);
    generalScan_ = std::move(scan);
    generalEvaluate_ = std::move(evaluate);
    generalIndex_ = std::move(index);
}

void AdaptivePass::setNet(const ControlNet& net) {
    const bool general = !net.uniformPeriodic();
    if (general) buildGeneralPrograms();  // first: a kernel that fails to build leaves the pass as it was
    std::vector<glm::vec4> points;
    points.reserve(net.points().size());
    // The general kernels sum homogeneous points (s w P, s w: ControlNet::homogeneousPoint); the seed's takes (P, 1).
    for (int i = 0; i < net.pointCount(); ++i) points.push_back(general ? net.homogeneousPoint(i) : glm::vec4(net.point(i), 1.0f));
    const std::size_t bytes = points.size() * sizeof(glm::vec4);
    if (points_.size() == bytes) points_.update(0, bytes, points.data());
    else points_ = storage("adaptive control points", bytes, points.data());
    // Room for the closing blocks of both directions, whatever the levels' closures.
    const std::size_t patches = std::size_t(net.patchCount());
    const std::size_t entries = patches + std::size_t(net.patchRows() + net.patchCols() + 1) * (general ? 1 : 0);
    if (levels_.size() != entries * sizeof(glm::ivec4)) {
        levels_ = storage("adaptive patch levels", entries * sizeof(glm::ivec4));
        offsets_ = storage("adaptive patch offsets", entries * sizeof(glm::uvec4));
    }
    if (!general && curvatureBounds_.size() != patches * sizeof(glm::vec4)) {
        curvatureBounds_ = storage("adaptive patch curvature bounds", patches * sizeof(glm::vec4));
        // adaptive_curvature.comp's Cell: two vec4 per sub-square.
        cells_ = storage("adaptive sub-square bounds", patches * ADAPTIVE_CURVATURE_GROUP_SIZE * 2 * sizeof(glm::vec4));
        requests_ = storage("adaptive patch requests (n_u, n_v)", patches * sizeof(glm::ivec2));
    }
    spanBounds_.clear();
    bool unevenShares = false;
    if (general) {
        std::vector<PatchLine> lines = patchLines(net.uDirection(), net.rows(), [&] {
            std::vector<int> spans;
            for (int r = 0; r < net.patchRows(); ++r) spans.push_back(net.patchRowSpan(r));
            return spans;
        }(), net.cols());
        const std::vector<PatchLine> cols = patchLines(net.vDirection(), net.cols(), [&] {
            std::vector<int> spans;
            for (int c = 0; c < net.patchCols(); ++c) spans.push_back(net.patchColSpan(c));
            return spans;
        }(), 1);
        lines.insert(lines.end(), cols.begin(), cols.end());
        lines_ = storage("adaptive span bases (PatchLine)", lines.size() * sizeof(PatchLine), lines.data());
        const std::vector<glm::vec2> density = patchDensities(net, lines);
        if (!density.empty())
            patchDensity_ = storage("adaptive patch densities (patches per unit of s, t)",
                                    density.size() * sizeof(glm::vec2), density.data());
        unevenShares = !density.empty();
    }
    unevenShares_ = unevenShares;
    general_ = general;
    rows_ = net.patchRows();
    cols_ = net.patchCols();
    revision_.reset();
    screen_.reset();
    screenLevels_.reset();
}

void AdaptivePass::uploadLevels(const AdaptiveLevels& levels) {
    std::vector<glm::ivec4> packed;
    for (int p = 0; p < levels.patchCount(); ++p)
        packed.emplace_back(levels.interiorU[std::size_t(p)], levels.edgeU[std::size_t(p)],
                            levels.edgeV[std::size_t(p)], levels.interiorV[std::size_t(p)]);
    // The closing blocks (adaptive_layout.glsl): their one edge's level, 2 elsewhere (no vertex).
    if (levels.openU)
        for (const int m : levels.closingU) packed.emplace_back(2, m, 2, 2);
    if (levels.openV)
        for (const int m : levels.closingV) packed.emplace_back(2, 2, m, 2);
    if (levels.openU && levels.openV) packed.emplace_back(2, 2, 2, 2);
    levels_.update(0, packed.size() * sizeof(glm::ivec4), packed.data());
    entries_ = int(packed.size());
    setOpen({levels.openU ? 1 : 0, levels.openV ? 1 : 0});
}

void AdaptivePass::evaluate(const ControlNet& net, const AdaptiveLevels& levels, float orientation) {
    if (!levelsFit(net, levels))
        throw Error(fmt::format("adaptive levels for {} used on a net of {} x {} patches ({}{})", describeLevels(levels),
                                net.patchRows(), net.patchCols(),
                                net.uDirection().closure == Closure::clamped ? "clamped" : "periodic",
                                net.vDirection().closure == Closure::clamped ? " x clamped" : " x periodic"));
    // Only the totals, to size the buffers: the offsets themselves are the scan's.
    reserve(adaptiveVertexOffsets(levels).back(), adaptiveTriangleCount(levels));
    setNet(net);
    uploadLevels(levels);
    setChanged(true);
    bindStorage();
    bindParams(nullptr, orientation);
    build();
}

namespace {

// A general net's screen requests, per patch: the tolerance at its control
// points' nearest depth and widest angle to the view axis (the patch lies in
// their hull: weights are positive), the span bounds' fewest cells for it
// (tightestBoundedRequest, each direction its own); the cap where none does.
std::vector<LevelRequest> generalScreenRequests(const ControlNet& net, const std::vector<LocalCurvature>& bounds,
                                                const ScreenView& screen, int cap) {
    const double perDepth = tolerancePerDepth(screen), corner = cornerCosine(screen.projection);
    const glm::dmat4 view(screen.view);
    std::vector<LevelRequest> requests;
    for (int p = 0; p < net.patchCount(); ++p) {
        const PatchId patch = net.patch(p);
        double depth = std::numeric_limits<double>::infinity(), cosine = 1.0;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                const int row = net.patchRowSpan(patch.row) + i, col = net.patchColSpan(patch.col) + j;
                const glm::dvec3 eye(view * glm::dvec4(glm::dvec3(net.at(row, col)), 1.0));
                depth = std::min(depth, -eye.z);
                cosine = std::min(cosine, -eye.z > 0.0 ? -eye.z / glm::length(eye) : 0.0);
            }
        const double tolerance =
            perDepth * std::max(depth, double(screen.nearPlane)) * std::max(cosine, corner);
        const LevelRequest request = tightestBoundedRequest(bounds[std::size_t(p)], tolerance, cap);
        requests.push_back(request.u == 0 ? LevelRequest{cap, cap} : request);
    }
    return requests;
}

}  // namespace

bool AdaptivePass::evaluateGeneralForScreen(const ControlNet& net, std::uint64_t revision, const ScreenView& screen,
                                            float orientation) {
    const bool netChanged = !sameNet(net, revision) || !general_;
    if (netChanged) setNet(net);
    if (spanBounds_.empty())
        for (int p = 0; p < net.patchCount(); ++p) spanBounds_.push_back(spanLocalCurvature(net, net.patch(p)));
    const AdaptiveLevels levels =
        adaptiveNetLevels(net, generalScreenRequests(net, spanBounds_, screen, levelCap(net.patchCount())));
    screen_ = screen;
    revision_ = revision;
    if (!netChanged && screenLevels_ && sameLevels(*screenLevels_, levels)) return false;  // the mesh is as it was
    reserve(adaptiveVertexOffsets(levels).back(), adaptiveTriangleCount(levels));
    uploadLevels(levels);
    setChanged(true);
    bindStorage();
    bindParams(nullptr, orientation);
    build();
    screenLevels_ = levels;
    return true;
}

bool AdaptivePass::evaluate(const ControlNet& net, std::uint64_t revision, const ScreenView& screen,
                            float orientation) {
    tolerancePerDepth(screen);  // throws for a bad tolerance, viewport or near plane before anything changes
    const bool netChanged = !sameNet(net, revision);
    if (!netChanged && screen_ == screen) return false;
    if (!net.uniformPeriodic()) return evaluateGeneralForScreen(net, revision, screen, orientation);
    const int cap = levelCap(net.patchCount());
    const std::size_t slots = std::size_t(net.patchCount()) * std::size_t(cap - 1) * std::size_t(cap - 1);
    reserve(slots, 2 * slots);
    if (netChanged) setNet(net);
    entries_ = net.patchCount();
    setOpen({0, 0});
    // A new net is evaluated whatever its levels; else only levels that changed rebuild the mesh.
    setChanged(netChanged);
    bindStorage();
    bindParams(&screen, orientation);
    if (netChanged) {
        curvature_.use();
        glDispatchCompute(GLuint(cols_), GLuint(rows_), 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        revision_ = revision;
    }
    dispatchPatches(levelsFromScreen_, rows_ * cols_);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    edges_.use();
    glDispatchCompute(GLuint((net.patchCount() + groupSize_ - 1) / groupSize_), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    screen_ = screen;
    build();
    return true;
}

void AdaptivePass::build() {
    statsCache_.reset();
    (general_ ? *generalScan_ : scan_).use();
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    if (general_) {
        dispatchPatches(*generalEvaluate_, entries_);  // the closing blocks too
        dispatchPatches(*generalIndex_, rows_ * cols_);
    } else {
        dispatchPatches(evaluate_, rows_ * cols_);
        dispatchPatches(index_, rows_ * cols_);
    }
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_ELEMENT_ARRAY_BARRIER_BIT | GL_COMMAND_BARRIER_BIT |
                    GL_BUFFER_UPDATE_BARRIER_BIT);
}

AdaptiveStats AdaptivePass::stats() const {
    if (empty()) return {};
    if (!statsCache_) {
        const glm::uvec4 totals = stats_.read<glm::uvec4>().front();
        statsCache_ = AdaptiveStats{totals.x, totals.y, int(totals.z), int(totals.w)};
    }
    return *statsCache_;
}

void AdaptivePass::bindForDraw() const {
    vertices_.bindStorage();
    trianglePatches_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_TRIANGLE_PATCHES);
    openBuffer_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_OPEN);
    if (unevenShares_) patchDensity_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_ADAPTIVE_PATCH_DENSITY);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, command_.id());
}

}  // namespace donut
