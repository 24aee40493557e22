#pragma once
// One way of evaluating the whole surface, as the benchmark times it:
// prepare() (untimed: buffers, uploads, the first run that JIT-compiles),
// then run() is one complete evaluation, finished when it returns (GL work
// waits on glFinish). result() gives the outputs in the SurfaceSamples
// layout, for the agreement checks.
#include "engine/surface/control_net.h"
#include "engine/surface/surface_samples.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace donut::bench {

class SurfaceEvaluator {
public:
    virtual ~SurfaceEvaluator() = default;
    virtual void prepare(const ControlNet& net, int level) = 0;
    virtual void run() = 0;
    virtual SurfaceSamples result() = 0;
    // Bytes one run() stores (seam vertices written twice count twice).
    virtual std::size_t bytesWritten() const = 0;
};

enum class EvaluatorKind { gpu, cpu };

inline constexpr std::size_t unlimitedVertices = std::size_t(-1);  // EvaluatorEntry::maxVertices: no limit

struct EvaluatorEntry {
    std::string name;         // benchmark name part, e.g. "gpu_production"
    std::string description;  // one line for the report
    EvaluatorKind kind;
    std::size_t maxVertices;  // larger grids are skipped (slow references)
    std::unique_ptr<SurfaceEvaluator> (*create)(const std::string& shaderDir);
    std::string unavailable = {};  // non-empty: why this build cannot run it (create is null; rows skipped)
};

// Every evaluator (GL ones need a current context to create), the
// unavailable ones included.
const std::vector<EvaluatorEntry>& evaluatorRegistry();

}  // namespace donut::bench
