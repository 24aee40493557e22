#include "benchmarks/cpu_evaluators.h"

#include "engine/surface/basis.h"
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/parallel_cpu_evaluator.h"
#ifdef DONUT_BENCH_WITH_REFERENCE
#include "reference/bspline_reference.h"
#endif

#include <optional>

namespace donut::bench {

void evaluateNaiveCpu(const ControlNet& net, int level, SurfaceSamples& out) {
    const SurfaceGrid grid{net.rows(), net.cols(), level};
    if (out.positions.size() != grid.vertexCount()) out.resize(grid);
    out.grid = grid;
    const int span = grid.span();
    for (int ring = 0; ring < grid.ringCount(); ++ring)
        for (int tube = 0; tube < grid.tubeCount(); ++tube) {
            const PatchId patch{ring / span, tube / span};
            const float u = float(ring % span) / float(span), v = float(tube % span) / float(span);
            const auto bu = cubicBSplineBasis(u), du = cubicBSplineDerivative(u);
            const auto bv = cubicBSplineBasis(v), dv = cubicBSplineDerivative(v);
            glm::vec3 position(0.0f), tangentU(0.0f), tangentV(0.0f);
            for (std::size_t i = 0; i < 4; ++i)
                for (std::size_t j = 0; j < 4; ++j) {
                    const glm::vec3& p = net.at(patch.row + int(i), patch.col + int(j));
                    position += bu[i] * bv[j] * p;
                    tangentU += du[i] * bv[j] * p;
                    tangentV += bu[i] * dv[j] * p;
                }
            const std::size_t index = grid.globalIndex(ring, tube);
            out.positions[index] = glm::vec4(position, 1.0f);
            out.tangentsU[index] = glm::vec4(tangentU, 0.0f);
            out.tangentsV[index] = glm::vec4(tangentV, 0.0f);
        }
}

namespace {

// Keeps the net and level; run() re-evaluates from scratch each time.
class CpuEvaluatorBase : public SurfaceEvaluator {
public:
    void prepare(const ControlNet& net, int level) override {
        net_.emplace(net);
        level_ = level;
        run();
    }
    std::size_t bytesWritten() const override {
        return SurfaceGrid{net_->rows(), net_->cols(), level_}.vertexCount() * bytesPerSurfaceVertex;
    }

protected:
    std::optional<ControlNet> net_;
    int level_ = 0;
};

class EngineCpu final : public CpuEvaluatorBase {
public:
    void run() override { evaluator_.evaluate(*net_, level_); }
    SurfaceSamples result() override { return evaluator_.samples(); }

private:
    CpuEvaluator evaluator_;
};

class ParallelCpu final : public CpuEvaluatorBase {
public:
    explicit ParallelCpu(int threads) : evaluator_({threads}) {}
    void run() override { evaluator_.evaluate(*net_, level_); }
    SurfaceSamples result() override { return evaluator_.samples(); }

private:
    ParallelCpuEvaluator evaluator_;
};

class NaiveCpu final : public CpuEvaluatorBase {
public:
    void run() override { evaluateNaiveCpu(*net_, level_, samples_); }
    SurfaceSamples result() override { return samples_; }

private:
    SurfaceSamples samples_;
};

#ifdef DONUT_BENCH_WITH_REFERENCE
class ReferenceCpu final : public CpuEvaluatorBase {
public:
    void run() override { samples_ = reference::referenceSamples(*net_, level_); }
    SurfaceSamples result() override { return samples_; }

private:
    SurfaceSamples samples_;
};
#endif

}  // namespace

std::unique_ptr<SurfaceEvaluator> createEngineCpuEvaluator() { return std::make_unique<EngineCpu>(); }
std::unique_ptr<SurfaceEvaluator> createParallelCpuEvaluator(int threads) {
    return std::make_unique<ParallelCpu>(threads);
}
std::unique_ptr<SurfaceEvaluator> createNaiveCpuEvaluator() { return std::make_unique<NaiveCpu>(); }

std::unique_ptr<SurfaceEvaluator> createReferenceEvaluator() {
#ifdef DONUT_BENCH_WITH_REFERENCE
    return std::make_unique<ReferenceCpu>();
#else
    return nullptr;
#endif
}

}  // namespace donut::bench
