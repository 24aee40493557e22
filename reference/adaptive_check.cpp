#include "adaptive_check.h"

#include "bspline_reference.h"
#include "check_report.h"
#include "poly_data.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace donut::reference {

ExactSurface referenceSurface(const ControlNet& net) {
    return [&net](PatchId patch, double u, double v) { return evaluate(net, patch, u, v).position; };
}

bool AdaptiveReport::passed() const {
    for (const auto& c : checks)
        if (!c.passed) return false;
    return true;
}

namespace {

CheckResult deviationCheck(const AdaptiveReport& r) {
    const Deviation& d = r.deviation;
    return {"adaptive.deviation",
            d.worst <= r.tolerance,
            fmt::format("{} samples, worst {:.4g} (tolerance {:.4g}) at patch ({}, {}), u = {:.4f}, v = {:.4f}",
                        d.samples, d.worst, r.tolerance, d.patch.row, d.patch.col, d.u, d.v),
            {{"max_deviation", d.worst}, {"tolerance", r.tolerance}, {"samples", double(d.samples)}}};
}

}  // namespace

AdaptiveReport buildAdaptiveReport(const ControlNet& net, double tolerance) {
    AdaptiveReport report;
    report.rows = net.rows();
    report.cols = net.cols();
    report.tolerance = tolerance;
    const ExactSurface exact = referenceSurface(net);
    const AdaptiveChoice choice = chooseAdaptive(net, tolerance);
    const AdaptiveTessellation& t = choice.tessellation;
    report.minLevel = t.levels.minLevel();
    report.maxLevel = t.levels.maxLevel();
    report.triangles = t.triangleCount();
    report.vertices = t.mesh.positions.size();
    report.raisedBySampling = choice.raisedBySampling;
    report.boundedTriangles = choice.boundedTriangles;
    report.guarantee = sampledGuarantee(tolerance);
    report.deviation = measureDeviation(t, exact, checkSampleDensity);
    report.uniformLevel = coarsestUniformLevel(net, tolerance, exact);
    const auto triangles = [&](LevelRequest n) {
        return std::size_t(net.patchCount()) * 2 * std::size_t(std::max(n.u - 1, 0)) * std::size_t(std::max(n.v - 1, 0));
    };
    report.uniformTriangles = triangles({report.uniformLevel, report.uniformLevel});
    report.uniformGrid = coarsestUniformGrid(net, tolerance, exact, report.uniformLevel);
    report.uniformGridTriangles = triangles(report.uniformGrid);
    report.checks.push_back(deviationCheck(report));
    const auto polyData = toPolyData(t.mesh);
    report.checks.push_back(checkClosedManifold(polyData));
    report.checks.push_back(checkOrientation(polyData));
    return report;
}

std::string formatAdaptiveTable(const AdaptiveReport& r) {
    fmt::memory_buffer out;
    const auto line = [&out](const std::string& s) { fmt::format_to(std::back_inserter(out), "{}\n", s); };
    line(fmt::format("donut check: {} x {} net, adaptive for deflection {:.4g}", r.rows, r.cols, r.tolerance));
    line(fmt::format("levels {} .. {}, {} vertices, {} triangles ({} at the bound's levels; {} patch raises after "
                     "the lowering)",
                     r.minLevel, r.maxLevel, r.vertices, r.triangles, r.boundedTriangles, r.raisedBySampling));
    line(fmt::format("levels {}", r.guarantee));
    if (r.uniformLevel > 0) {
        line(fmt::format("coarsest uniform level meeting it: N = {}, {} triangles (adaptive / uniform = {:.3f})",
                         r.uniformLevel, r.uniformTriangles, double(r.triangles) / double(r.uniformTriangles)));
        line(fmt::format("coarsest uniform grid meeting it: N_u x N_v = {} x {}, {} triangles (adaptive / uniform = "
                         "{:.3f})",
                         r.uniformGrid.u, r.uniformGrid.v, r.uniformGridTriangles,
                         double(r.triangles) / double(r.uniformGridTriangles)));
    } else
        line(fmt::format("no uniform level up to {} meets it", maxAdaptiveLevel));
    line(fmt::format("{:<20} {:<6} {}", "check", "result", "details"));
    for (const auto& c : r.checks) line(fmt::format("{:<20} {:<6} {}", c.name, c.passed ? "pass" : "FAIL", c.summary));
    return fmt::to_string(out);
}

std::string formatAdaptiveJson(const AdaptiveReport& r) {
    nlohmann::json doc;
    doc["rows"] = r.rows;
    doc["cols"] = r.cols;
    doc["deflection"] = r.tolerance;
    doc["passed"] = r.passed();
    doc["levels"] = {{"min", r.minLevel}, {"max", r.maxLevel}};
    doc["triangles"] = r.triangles;
    doc["vertices"] = r.vertices;
    doc["raised_by_sampling"] = r.raisedBySampling;
    doc["bounded_triangles"] = r.boundedTriangles;
    doc["guarantee"] = r.guarantee;
    doc["max_deviation"] = r.deviation.worst;
    doc["samples"] = r.deviation.samples;
    doc["uniform"] = {{"level", r.uniformLevel}, {"triangles", r.uniformTriangles}};
    doc["uniform_grid"] = {{"level_u", r.uniformGrid.u},
                           {"level_v", r.uniformGrid.v},
                           {"triangles", r.uniformGridTriangles}};
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& c : r.checks) checks.push_back({{"name", c.name}, {"passed", c.passed}, {"summary", c.summary}});
    doc["checks"] = checks;
    return doc.dump(2) + "\n";
}

int runAdaptiveCheck(const ControlNet& net, double tolerance, bool json, std::ostream& out) {
    const AdaptiveReport report = buildAdaptiveReport(net, tolerance);
    out << (json ? formatAdaptiveJson(report) : formatAdaptiveTable(report));
    std::vector<std::string> failed;
    for (const auto& c : report.checks)
        if (!c.passed) failed.push_back(c.name);
    return finishReport(failed, json, out);
}

}  // namespace donut::reference
