#include "bench_session.h"

#include <fmt/format.h>

#include <algorithm>

namespace donut::bench {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SurfaceEvaluator& BenchSession::evaluator(const EvaluatorEntry& entry) {
    auto& slot = evaluators[entry.name];
    if (!slot) slot = entry.create(shaderDir);
    return *slot;
}

BenchSession::Roof BenchSession::roof(EvaluatorKind kind, const SurfaceGrid& grid) {
    const std::string key = fmt::format("{}/{}x{}/{}", int(kind), grid.rows, grid.cols, grid.level);
    if (auto it = roofs.find(key); it != roofs.end()) return it->second;
    Roof best;
    double runsPerSecond = 0.0;
    if (kind == EvaluatorKind::gpu) {
        glRoof->prepare(grid);
        for (int pattern = 0; pattern < GlStoreRoof::patternCount; ++pattern) {
            const double rate = 1.0 / medianSeconds(roofRepetitions, [&] { glRoof->runPattern(pattern); });
            if (rate > runsPerSecond) {
                runsPerSecond = rate;
                best.pattern = pattern;
            }
        }
    } else {
        cpuRoof.prepare(grid.vertexCount());
        cpuRoof.run();
        runsPerSecond = 1.0 / medianSeconds(roofRepetitions, [&] { cpuRoof.run(); });
        cpuRoof.prepare(0);
    }
    best.bytesPerSecond = runsPerSecond * double(grid.vertexCount() * bytesPerSurfaceVertex);
    return roofs[key] = best;
}

BenchSession& session() {
    static BenchSession instance;
    return instance;
}

}  // namespace donut::bench
