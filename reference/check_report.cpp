#include "reference/check_report.h"

#include "reference/nurbs_checks.h"
#include "reference/poly_data.h"

#include "engine/mesh/net_mesh.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/surface/net_presets.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace donut::reference {

bool Report::passed() const { return failedChecks().empty(); }

std::vector<std::string> Report::failedChecks() const {
    std::vector<std::string> failed;
    for (const auto& c : checks)
        if (!c.passed) failed.push_back(c.name);
    return failed;
}

namespace {

// Any other kind than the seed's: judged by the NURBS reference (nurbs_checks.h).
Report buildNurbsReport(const ControlNet& net, int level, const SampleSource& source, Tolerances tolerances,
                        const ReportProgress& onStep) {
    const auto step = [&onStep](double fraction, std::string_view name) {
        if (onStep) onStep(fraction, name);
    };
    tolerances.normalDegrees = std::max(tolerances.normalDegrees, nurbsNormalDegrees);
    Report report;
    report.rows = net.rows();
    report.cols = net.cols();
    report.level = level;
    report.extent = net.extent();
    step(0.0, "evaluating");
    const SurfaceSamples samples = source(net, level);
    step(0.1, "pointwise errors");
    report.checks = checkNurbsPointwise(net, samples, tolerances);
    step(0.3, "mesh topology");
    const SurfaceMesh mesh = buildNetMesh(net, samples);
    auto poly = toPolyData(mesh);
    auto merged = mergedPoints(poly);
    const bool closed = closedSurface(net);
    const int euler = expectedEulerCharacteristic(net);
    report.checks.push_back(closed ? checkClosedManifold(poly, euler)
                                   : checkBoundaryLoops(merged, expectedBoundaryLoops(net), euler));
    step(0.4, "orientation");
    report.checks.push_back(checkOrientation(merged, closed));
    report.checks.push_back(checkMeshNormals(net, mesh, level, tolerances));
    step(0.5, "Hausdorff distance");
    report.checks.push_back(checkNurbsHausdorff(net, poly, level, tolerances));
    if (net == *presetNet("torus")) report.checks.push_back(checkTorusDistance(mesh, 4.0, 2.0, report.extent));
    step(0.7, "convergence");
    report.convergence = checkNurbsConvergence(net, source, tolerances);
    report.checks.push_back(report.convergence.check);
    return report;
}

}  // namespace

Report buildReport(const ControlNet& net, int level, const SampleSource& source, const Tolerances& tolerances,
                   const ReportProgress& onStep) {
    if (!net.uniformPeriodic()) return buildNurbsReport(net, level, source, tolerances, onStep);
    // Rough shares of the time at N = 129 on the default net, for the progress line.
    const auto step = [&onStep](double fraction, std::string_view name) {
        if (onStep) onStep(fraction, name);
    };
    Report report;
    report.rows = net.rows();
    report.cols = net.cols();
    report.level = level;
    report.extent = net.extent();
    step(0.0, "evaluating");
    const SurfaceSamples samples = source(net, level);
    step(0.05, "pointwise errors");
    report.checks = checkPointwise(net, samples, tolerances);
    step(0.15, "closed and manifold");
    auto mesh = toPolyData(buildSurfaceMesh(samples));
    report.checks.push_back(checkClosedManifold(mesh));
    step(0.25, "orientation");
    report.checks.push_back(checkOrientation(mesh));
    step(0.3, "Hausdorff distance");
    report.checks.push_back(checkHausdorff(net, mesh, level, tolerances));
    step(0.6, "convergence");
    report.convergence = checkConvergence(net, source, tolerances);
    report.checks.push_back(report.convergence.check);
    step(0.9, "diagnosis");
    report.diagnosis = diagnose(net, samples, mesh, report.checks);
    return report;
}

std::string formatTable(const Report& report) {
    fmt::memory_buffer out;
    auto line = [&out](const std::string& s) { fmt::format_to(std::back_inserter(out), "{}\n", s); };
    line(fmt::format("donut check: {} x {} net, level N = {}, extent {:.6g}", report.rows, report.cols, report.level,
                     report.extent));
    line(fmt::format("{:<20} {:<6} {}", "check", "result", "details"));
    for (const auto& c : report.checks)
        line(fmt::format("{:<20} {:<6} {}", c.name, c.passed ? "pass" : "FAIL", c.summary));
    for (const auto& diagnosis : formatDiagnosis(report.diagnosis)) line(diagnosis);
    const Convergence& conv = report.convergence;
    if (conv.rows.empty()) return fmt::to_string(out);
    line("");
    if (conv.closed)
        line(fmt::format("convergence of area and volume (vtkMassProperties) to the exact area {:.10g} and volume {:.10g}",
                         conv.exact.area, conv.exact.volume));
    else
        line(fmt::format("convergence of the area (vtkMassProperties) to the exact area {:.10g} (an open surface: no "
                         "volume)",
                         conv.exact.area));
    line(fmt::format("{:>5} {:>16} {:>11} {:>7} {:>16} {:>11} {:>7}", "N", "area", "rel.error", "order", "volume",
                     "rel.error", "order"));
    for (const auto& r : conv.rows) {
        const auto order = [&](double o) {
            return &r == &conv.rows.front() ? std::string("-") : fmt::format("{:.3f}", o);
        };
        const std::string volume = conv.closed ? fmt::format(" {:>16.10g} {:>11.3e} {:>7}", r.volume, r.volumeError,
                                                             order(r.volumeOrder))
                                               : fmt::format(" {:>16} {:>11} {:>7}", "-", "-", "-");
        line(fmt::format("{:>5} {:>16.10g} {:>11.3e} {:>7}{}", r.level, r.area, r.areaError, order(r.areaOrder), volume));
    }
    return fmt::to_string(out);
}

namespace {

// JSON has no NaN or infinity: those become null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json locationJson(const SurfaceLocation& at) {
    return {{"patch", {at.patch.row, at.patch.col}},
            {"u", at.u},
            {"v", at.v},
            {"position", {number(at.position.x), number(at.position.y), number(at.position.z)}}};
}

// Lists are cut to a bounded length; the counts are whole.
nlohmann::json diagnosisJson(const Diagnosis& d) {
    constexpr std::size_t listed = 100;
    nlohmann::json singular = nlohmann::json::array(), touching = nlohmann::json::array(),
                   explanations = nlohmann::json::object();
    for (std::size_t i = 0; i < std::min(listed, d.singular.size()); ++i) singular.push_back(locationJson(d.singular[i]));
    for (std::size_t i = 0; i < std::min(listed, d.touching.size()); ++i)
        touching.push_back({locationJson(d.touching[i].first), locationJson(d.touching[i].second)});
    for (const auto& [check, why] : d.explanations) explanations[check] = why;
    return {{"singular_point_count", d.singular.size()},
            {"singular_points", singular},
            {"touching_pair_count", d.touching.size()},
            {"touching_pairs", touching},
            {"closed_as_built", d.closedAsBuilt()},
            {"as_built", {{"boundary_edges", d.boundaryEdgesAsBuilt},
                          {"non_manifold_edges", d.nonManifoldEdgesAsBuilt},
                          {"euler_characteristic", d.eulerAsBuilt}}},
            {"explanations", explanations}};
}

}  // namespace

std::string formatJson(const Report& report) {
    nlohmann::json doc;
    doc["rows"] = report.rows;
    doc["cols"] = report.cols;
    doc["level"] = report.level;
    doc["extent"] = number(report.extent);
    doc["passed"] = report.passed();
    doc["failed"] = report.failedChecks();
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& c : report.checks) {
        nlohmann::json figures = nlohmann::json::object();
        for (const auto& f : c.figures) figures[f.name] = number(f.value);
        checks.push_back({{"name", c.name}, {"passed", c.passed}, {"summary", c.summary}, {"figures", figures}});
    }
    doc["checks"] = checks;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : report.convergence.rows)
        rows.push_back({{"level", r.level},
                        {"area", number(r.area)},
                        {"area_error", number(r.areaError)},
                        {"area_order", number(r.areaOrder)},
                        {"volume", number(r.volume)},
                        {"volume_error", number(r.volumeError)},
                        {"volume_order", number(r.volumeOrder)}});
    doc["diagnosis"] = diagnosisJson(report.diagnosis);
    doc["convergence"] = {{"exact_area", number(report.convergence.exact.area)},
                          {"exact_volume", number(report.convergence.exact.volume)},
                          {"rows", rows}};
    return doc.dump(2) + "\n";
}

int runCheck(const ControlNet& net, int level, const SampleSource& source, bool json, std::ostream& out,
             const Tolerances& tolerances, const ReportProgress& onStep) {
    const Report report = buildReport(net, level, source, tolerances, onStep);
    out << (json ? formatJson(report) : formatTable(report));
    return finishReport(report.failedChecks(), json, out);
}

int finishReport(const std::vector<std::string>& failed, bool json, std::ostream& out) {
    if (failed.empty()) {
        if (!json) out << "all checks passed\n";
        return 0;
    }
    if (!json) {
        std::string names;
        for (const auto& name : failed) names += (names.empty() ? "" : ", ") + name;
        out << "FAILED: " << names << "\n";
    }
    return 1;
}

}  // namespace donut::reference
