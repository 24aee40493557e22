// `donut check`: the GPU compute pass against the VTK reference (built only
// with VTK; the report itself is reference/check_report.h), or with
// --deflection the adaptive mesh (reference/adaptive_check.h), or with
// --curvature the analysis pass's K and H (reference/curvature_checks.h).
#include "app/cli_common.h"
#include "app/commands.h"
#include "app/progress.h"
#include "passes/analysis_pass.h"
#include "passes/evaluate_pass.h"
#include "reference/adaptive_check.h"
#include "reference/check_report.h"
#include "reference/curvature_checks.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace donut::app {

namespace {

struct CheckOptions {
    CommonOptions common;
    bool json = false;
    double deflection = 0.0;  // > 0: check the adaptive mesh instead
    bool quiet = false;
    bool curvature = false;  // the analysis pass's K and H instead
};

// The GPU's curvature of the production grid (passes/analysis_pass.h) against the reference's.
int runCurvatureCheck(const CheckOptions& options, const ControlNet& net, const Logger& log) {
    const auto context = openHeadless(options.common, log);
    EvaluatePass evaluate({resolveShaderDir(options.common)});
    evaluate.evaluate(net, options.common.tessellation);  // a bad N fails here, before any report
    AnalysisPass pass(resolveShaderDir(options.common));
    const reference::CurvatureSource gpu = [&pass](const ControlNet& n, int level) {
        pass.evaluate(n, level);
        return pass.readBack();
    };
    const int code = reference::runCurvatureCheck(net, options.common.tessellation, gpu, options.json, std::cout);
    failOnGlProblems(*context);
    return code;
}

int runCheckCommand(const CheckOptions& options, const Logger& terminalLog) {
    // With --json stdout is the report alone: the log (a --gl-debug message) goes to stderr.
    const Logger log = options.json ? stderrLogger(terminalLog.threshold()) : terminalLog;
    const ControlNet net = loadNetOrDefault(options.common);
    if (options.curvature) return runCurvatureCheck(options, net, log);
    if (options.deflection > 0.0) return reference::runAdaptiveCheck(net, options.deflection, options.json, std::cout);
    const auto context = openHeadless(options.common, log);
    EvaluatePass pass({resolveShaderDir(options.common)});
    pass.evaluate(net, options.common.tessellation);  // a bad N fails here, before any report
    log.debug(fmt::format("checking on {}", context->info().renderer));
    const reference::SampleSource gpu = [&pass](const ControlNet& n, int level) {
        pass.evaluate(n, level);
        return pass.readBack();
    };
    Progress progress("check", !options.quiet);
    const int code = reference::runCheck(net, options.common.tessellation, gpu, options.json, std::cout, {},
                                         [&progress](double fraction, std::string_view step) { progress.update(fraction, step); });
    failOnGlProblems(*context);
    return code;
}

}  // namespace

void addCheckCommand(CLI::App& cli, CommandAction& chosen) {
    auto options = std::make_shared<CheckOptions>();
    CLI::App* command = cli.add_subcommand(
        "check", "Compare the GPU evaluation with the VTK reference tessellation; exits 1 naming failed checks");
    addNetOption(*command, options->common);
    addDeflectionOption(*command, addTessellationOption(*command, options->common), options->deflection);
    command->add_flag("--json", options->json, "Print the report as JSON");
    command
        ->add_flag("--curvature", options->curvature,
                   "Check the GPU's Gaussian and mean curvature of the --tess grid against the reference, and "
                   "Gauss-Bonnet")
        ->excludes(command->get_option("--deflection"));
    command->add_flag("--quiet", options->quiet, "No progress line (shown only when stderr is a terminal)");
    addGlOptions(*command, options->common);
    command->callback(
        [options, &chosen] { chosen = [options](const Logger& log) { return runCheckCommand(*options, log); }; });
}

}  // namespace donut::app
