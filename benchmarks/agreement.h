#pragma once
// Every evaluator against the exact formula and against the production
// compute pass, on small grids: run before any timing (and by ctest).
#include <string>

namespace donut::bench {

struct AgreementReport {
    bool ok = true;
    double worstAgainstExact = 0.0;       // relative to the net's extent
    double worstAgainstProduction = 0.0;  // relative to the net's extent
    int evaluators = 0;
    std::string summary;   // one line for the benchmark context
    std::string failures;  // one line per failing (evaluator, net, N)
};

// Needs a current GL context.
AgreementReport checkAgreement(const std::string& shaderDir);

}  // namespace donut::bench
