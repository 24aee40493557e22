#pragma once
// The device-dependent choices of the production evaluation kernel
// (shaders/evaluate.comp through EvaluatePass), made here and nowhere else,
// each with its reason. donut-bench's tuning/ rows time the alternatives
// (scripts/bench-gpu runs them on an NVIDIA machine).
#include <cstdint>
#include <string>
#include <string_view>

namespace donut {

struct EvaluateTuning {
    int rowGroupSize = 32;        // invocations per workgroup (EVALUATE_ROW_GROUP_SIZE)
    int targetWorkgroups = 4096;  // workgroups per dispatch to aim for: sets the ring rows per workgroup
    std::string device;           // the rule that chose these
    std::string reason;           // why, in one line
};

// Ring rows per workgroup so that `rows` ring rows make about
// `targetWorkgroups` workgroups; at least 1, at most maxRows.
int rowsPerWorkgroup(std::int64_t rows, int targetWorkgroups, int maxRows);

// The choice for a driver, from its GL_VENDOR and GL_RENDERER strings.
EvaluateTuning evaluateTuningFor(std::string_view vendor, std::string_view renderer);
// The choice for the current context.
EvaluateTuning evaluateTuning();

}  // namespace donut
