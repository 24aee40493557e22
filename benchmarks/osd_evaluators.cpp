#include "benchmarks/osd_evaluators.h"

#ifdef DONUT_BENCH_WITH_OPENSUBDIV
#include "passes/gl/gl.h"  // glad first: OpenSubdiv's GL headers include <GL/gl.h>, which glad then keeps out

#include "benchmarks/osd_patches.h"
#include "benchmarks/patch_major.h"
#include "engine/base/error.h"
#include "passes/gl/buffer.h"
#include "passes/gpu_limits.h"

#include <fmt/format.h>
#include <opensubdiv/far/error.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuPatchTable.h>
#include <opensubdiv/version.h>
#ifdef DONUT_OSD_HAS_OPENMP
#include <opensubdiv/osd/ompEvaluator.h>
#endif
#ifdef DONUT_OSD_HAS_GLSL_COMPUTE
#include <opensubdiv/osd/glComputeEvaluator.h>
#include <opensubdiv/osd/glPatchTable.h>
#endif

#include <optional>
#include <thread>
#endif

namespace donut::bench {

#ifdef DONUT_BENCH_WITH_OPENSUBDIV

namespace Osd = OpenSubdiv::Osd;

namespace {

constexpr int floatsPerSample = 3;  // OpenSubdiv's natural layout: packed xyz, one array per output
const Osd::BufferDescriptor packedXyz(0, floatsPerSample, floatsPerSample);

std::vector<float> packedPoints(const ControlNet& net) {
    std::vector<float> points;
    points.reserve(std::size_t(floatsPerSample * net.pointCount()));
    for (const glm::vec3& p : net.points()) points.insert(points.end(), {p.x, p.y, p.z});
    return points;
}

// OpenSubdiv's packed, patch-major outputs in donut's unique-vertex layout.
SurfaceSamples toSurfaceSamples(const SurfaceGrid& grid, const float* positions, const float* du, const float* dv) {
    SurfaceSamples samples;
    samples.resize(grid);
    const auto at = [](const float* xyz, std::size_t sample, float w) {
        const float* p = xyz + floatsPerSample * sample;
        return glm::vec4(p[0], p[1], p[2], w);
    };
    forEachOwnedSample(grid, [&](std::size_t unique, std::size_t sample) {
        samples.positions[unique] = at(positions, sample, 1.0f);
        samples.tangentsU[unique] = at(du, sample, 0.0f);  // d/ds, s = u
        samples.tangentsV[unique] = at(dv, sample, 0.0f);  // d/dt, t = v
    });
    return samples;
}

// What the three rows share: the Far patch table of the net's topology
// (rebuilt only when rows or cols change) and the grid.
class OsdEvaluatorBase : public SurfaceEvaluator {
public:
    std::size_t bytesWritten() const override {
        return patchMajorSampleCount(grid_) * 3 * floatsPerSample * sizeof(float);
    }

protected:
    // True when the topology changed (the patch table is new).
    bool preparePatches(const ControlNet& net, int level) {
        grid_ = SurfaceGrid{net.rows(), net.cols(), level};
        if (patches_ && patches_->rows == net.rows() && patches_->cols == net.cols()) return false;
        patches_.emplace(buildOsdPatches(net.rows(), net.cols()));
        return true;
    }

    std::optional<OsdPatches> patches_;
    SurfaceGrid grid_{};
};

// CpuEvaluator and OmpEvaluator: the same static EvalPatches on host arrays.
template <class Evaluator>
class OsdHostEvaluator final : public OsdEvaluatorBase {
public:
    void prepare(const ControlNet& net, int level) override {
        if (preparePatches(net, level)) table_.reset(Osd::CpuPatchTable::Create(patches_->table.get()));
        points_ = packedPoints(net);
        coords_ = osdPatchCoords(*patches_, level);
        for (auto* output : {&positions_, &du_, &dv_}) output->assign(floatsPerSample * coords_.size(), 0.0f);
        run();
    }

    void run() override {
        if (!Evaluator::EvalPatches(points_.data(), packedXyz, positions_.data(), packedXyz, du_.data(), packedXyz,
                                    dv_.data(), packedXyz, int(coords_.size()), coords_.data(),
                                    table_->GetPatchArrayBuffer(), table_->GetPatchIndexBuffer(),
                                    table_->GetPatchParamBuffer()))
            throw Error("OpenSubdiv's EvalPatches failed");
    }

    SurfaceSamples result() override { return toSurfaceSamples(grid_, positions_.data(), du_.data(), dv_.data()); }

private:
    std::unique_ptr<Osd::CpuPatchTable> table_;
    std::vector<float> points_;
    std::vector<Osd::PatchCoord> coords_;
    std::vector<float> positions_, du_, dv_;
};

#ifdef DONUT_OSD_HAS_OPENMP
std::unique_ptr<SurfaceEvaluator> createOmpEvaluator() {
    Osd::OmpEvaluator::SetNumThreads(int(std::max(1u, std::thread::hardware_concurrency())));
    return std::make_unique<OsdHostEvaluator<Osd::OmpEvaluator>>();
}
#endif

#ifdef DONUT_OSD_HAS_GLSL_COMPUTE
// GLComputeEvaluator's workgroup size (fixed in glComputeEvaluator.cpp). Its
// patch kernel has no bounds check, so every dispatch gets whole workgroups
// of valid coordinates and room for their outputs.
constexpr std::size_t osdWorkGroupSize = 64;

std::string& osdErrors() {
    static std::string messages;
    return messages;
}

void collectOsdError(OpenSubdiv::Far::ErrorType, const char* message) { osdErrors() += message; }

// Creating it runs OpenSubdiv's own GL loader (GLLoader::libraryInitializeGL:
// libGL.so.1 through glXGetProcAddressARB); under libglvnd those entry
// points dispatch to whatever context is current, here donut's EGL one.
std::unique_ptr<Osd::GLComputeEvaluator> createGlComputeEvaluator() {
    osdErrors().clear();
    OpenSubdiv::Far::SetErrorCallback(collectOsdError);
    std::unique_ptr<Osd::GLComputeEvaluator> evaluator(
        Osd::GLComputeEvaluator::Create(packedXyz, packedXyz, packedXyz, packedXyz));
    OpenSubdiv::Far::SetErrorCallback(nullptr);
    if (!evaluator)
        throw Error("OpenSubdiv's GLComputeEvaluator did not build its kernels on this context: " +
                    (osdErrors().empty() ? std::string("no message") : osdErrors()));
    return evaluator;
}

class OsdGlComputeEvaluator final : public OsdEvaluatorBase {
public:
    OsdGlComputeEvaluator()
        : evaluator_(createGlComputeEvaluator()),
          maxCoordsPerDispatch_(std::size_t(queryGpuLimits().maxWorkGroupsX) * osdWorkGroupSize) {}

    void prepare(const ControlNet& net, int level) override {
        if (preparePatches(net, level)) table_.reset(Osd::GLPatchTable::Create(patches_->table.get()));
        const std::vector<float> points = packedPoints(net);
        points_ = gl::Buffer({"osd control points", points.size() * sizeof(float), points.data(), GL_STATIC_DRAW});
        uploadCoords(osdPatchCoords(*patches_, level));
        run();
    }

    void run() override {
        // EvalPatches restores the program current before it; donut's RAII
        // programs may have deleted that one (an invalid name to restore).
        glUseProgram(0);
        // OpenSubdiv updates a GL_STATIC_DRAW buffer of its own each call, and
        // Mesa says so (a performance warning): not ours to change, so that
        // one kind of message is off inside this group (KHR_debug restores the
        // control state when the group ends). Errors still count.
        static constexpr char group[] = "OpenSubdiv GLComputeEvaluator::EvalPatches";
        glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 1, GLsizei(sizeof(group) - 1), group);
        glDebugMessageControl(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_PERFORMANCE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
        for (const Dispatch& d : dispatches_) {
            const Osd::BufferDescriptor out(int(floatsPerSample * d.first), floatsPerSample, floatsPerSample);
            if (!evaluator_->EvalPatches(points_.id(), packedXyz, positions_.id(), out, du_.id(), out, dv_.id(), out,
                                         int(d.count), d.coords.id(), table_->GetPatchArrays(),
                                         table_->GetPatchIndexBuffer(), table_->GetPatchParamBuffer()))
                throw Error("OpenSubdiv's GLComputeEvaluator::EvalPatches failed");
        }
        glPopDebugGroup();
        glFinish();
    }

    SurfaceSamples result() override {
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        return toSurfaceSamples(grid_, positions_.read<float>().data(), du_.read<float>().data(),
                                dv_.read<float>().data());
    }

private:
    struct Dispatch {
        std::size_t first = 0;  // first sample
        std::size_t count = 0;  // whole workgroups of samples
        gl::Buffer coords;
    };

    // Cut into dispatches within the workgroup-count limit, the last padded
    // to whole workgroups with copies of the last coordinate.
    void uploadCoords(std::vector<Osd::PatchCoord> coords) {
        const std::size_t samples = coords.size();
        coords.resize((samples + osdWorkGroupSize - 1) / osdWorkGroupSize * osdWorkGroupSize, coords.back());
        dispatches_.clear();
        for (std::size_t first = 0; first < coords.size(); first += maxCoordsPerDispatch_) {
            const std::size_t count = std::min(maxCoordsPerDispatch_, coords.size() - first);
            dispatches_.push_back({first, count,
                                   gl::Buffer({"osd patch coords", count * sizeof(Osd::PatchCoord),
                                               coords.data() + first, GL_STATIC_DRAW})});
        }
        const std::size_t bytes = coords.size() * floatsPerSample * sizeof(float);
        positions_ = gl::Buffer({"osd positions", bytes, nullptr, GL_DYNAMIC_COPY});
        du_ = gl::Buffer({"osd du", bytes, nullptr, GL_DYNAMIC_COPY});
        dv_ = gl::Buffer({"osd dv", bytes, nullptr, GL_DYNAMIC_COPY});
    }

    std::unique_ptr<Osd::GLComputeEvaluator> evaluator_;
    std::size_t maxCoordsPerDispatch_;
    std::unique_ptr<Osd::GLPatchTable> table_;
    gl::Buffer points_, positions_, du_, dv_;
    std::vector<Dispatch> dispatches_;
};
#endif

}  // namespace

#endif  // DONUT_BENCH_WITH_OPENSUBDIV

namespace {

#ifdef DONUT_BENCH_WITH_OPENSUBDIV
const std::string version = fmt::format("OpenSubdiv {}.{}.{}", OPENSUBDIV_VERSION_MAJOR, OPENSUBDIV_VERSION_MINOR,
                                        OPENSUBDIV_VERSION_PATCH);
#endif

}  // namespace

void addOpenSubdivEvaluators(std::vector<EvaluatorEntry>& entries) {
    const std::string perSample = "per sample: PatchParam, 16 B-spline weights and their s, t derivatives, weighted "
                                  "sums of the patch's control points through the patch index buffer";
    EvaluatorEntry cpu{"osd_cpu", "Osd::CpuEvaluator::EvalPatches, " + perSample + ", one thread", EvaluatorKind::cpu,
                       unlimitedVertices, nullptr};
    EvaluatorEntry omp{"osd_omp", "Osd::OmpEvaluator::EvalPatches, the same, OpenMP over the samples on every hardware "
                                  "thread",
                       EvaluatorKind::cpu, unlimitedVertices, nullptr};
    EvaluatorEntry glsl{"osd_glcompute", "Osd::GLComputeEvaluator::EvalPatches, the same, one GLSL compute invocation "
                                         "per sample (workgroups of 64), on donut's context",
                        EvaluatorKind::gpu, unlimitedVertices, nullptr};
#ifdef DONUT_BENCH_WITH_OPENSUBDIV
    cpu.create = [](const std::string&) -> std::unique_ptr<SurfaceEvaluator> {
        return std::make_unique<OsdHostEvaluator<Osd::CpuEvaluator>>();
    };
#ifdef DONUT_OSD_HAS_OPENMP
    omp.create = [](const std::string&) { return createOmpEvaluator(); };
#else
    omp.unavailable = version + " was built without OpenMP: it has no Osd::OmpEvaluator";
#endif
#ifdef DONUT_OSD_HAS_GLSL_COMPUTE
    glsl.create = [](const std::string&) -> std::unique_ptr<SurfaceEvaluator> {
        return std::make_unique<OsdGlComputeEvaluator>();
    };
#else
    glsl.unavailable = version + " was built without GLSL compute: it has no Osd::GLComputeEvaluator";
#endif
#else
    for (EvaluatorEntry* entry : {&cpu, &omp, &glsl}) entry->unavailable = DONUT_BENCH_OPENSUBDIV_MISSING;
#endif
    for (EvaluatorEntry* entry : {&cpu, &omp, &glsl}) entries.push_back(std::move(*entry));
}

std::string openSubdivSummary() {
#ifdef DONUT_BENCH_WITH_OPENSUBDIV
    return version + ": each net as a Far::TopologyRefiner of its closed quad mesh (vertices = control points), "
                     "adaptive level 0, one regular B-spline patch per face (checked); evaluated at the N x N (s, t) "
                     "of every patch (seams twice), position + du + dv as packed float3; patch coordinates built "
                     "outside the timing";
#else
    return std::string("OpenSubdiv rows skipped: ") + DONUT_BENCH_OPENSUBDIV_MISSING;
#endif
}

}  // namespace donut::bench
