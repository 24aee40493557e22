#include "editor/core/analysis_view.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace donut::editor {

namespace {

const std::vector<SurfaceShading>& chosenModes() {
    static const std::vector<SurfaceShading> modes = [] {
        std::vector<SurfaceShading> chosen;
        for (const SurfaceShadingMode& m : surfaceShadingModes)
            if (m.chosen) chosen.push_back(m.mode);
        return chosen;
    }();
    return modes;
}

std::string rangeText(SurfaceShading mode, const AnalysisStyle& style, std::optional<AnalysisRange> shown) {
    const std::optional<AnalysisRange> range = style.range ? style.range : shown;
    if (!range) return fmt::format("{} [{}] (range: after the first draw)", analysisSymbol(mode), analysisUnits(mode));
    return fmt::format("{}  {:.3g} .. {:.3g} {} ({})", analysisSymbol(mode), range->low, range->high, analysisUnits(mode),
                       style.range ? "typed" : "automatic");
}

}  // namespace

SurfaceShading cycledShading(SurfaceShading mode, int step) {
    const std::vector<SurfaceShading>& modes = chosenModes();
    const auto at = std::find(modes.begin(), modes.end(), mode);
    if (at == modes.end()) return modes.front();
    const int n = int(modes.size());
    const int next = ((int(at - modes.begin()) + (step > 0 ? 1 : step < 0 ? -1 : 0)) % n + n) % n;
    return modes[std::size_t(next)];
}

std::string pullName(const glm::vec3& pull) {
    static constexpr const char* axes = "xyz";
    for (int k = 0; k < 3; ++k)
        if (std::abs(pull[k]) == 1.0f && pull[(k + 1) % 3] == 0.0f && pull[(k + 2) % 3] == 0.0f)
            return fmt::format("{}{}", pull[k] > 0.0f ? '+' : '-', axes[k]);
    return fmt::format("({:.3g}, {:.3g}, {:.3g})", pull.x, pull.y, pull.z);
}

std::string analysisLine(SurfaceShading mode, const AnalysisStyle& style, std::optional<AnalysisRange> shown) {
    switch (mode) {
    case SurfaceShading::zebra:
        return fmt::format("zebra {} stripes {}, width {:.2g}", style.zebraStripes,
                           style.zebraDirection == ZebraDirection::vertical ? "vertical" : "horizontal", style.zebraWidth);
    case SurfaceShading::isophotes: return fmt::format("isophotes {} bands", style.isophoteBands);
    case SurfaceShading::draft: return fmt::format("{}, pull {}", rangeText(mode, style, shown), pullName(style.pullDirection));
    default: return colourMapMode(mode) ? rangeText(mode, style, shown) : std::string();
    }
}

std::string setTypedRange(AnalysisStyle& style, double low, double high) {
    if (!std::isfinite(low) || !std::isfinite(high) || !(low < high))
        return fmt::format("colour range {:g} .. {:g} refused: expected two finite numbers with low < high", low, high);
    style.range = AnalysisRange{low, high};
    return {};
}

glm::vec3 lightFromAngles(float yawDegrees, float pitchDegrees) {
    const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

glm::vec2 lightAngles(const glm::vec3& light) {
    const glm::vec3 l = glm::normalize(light);
    return {glm::degrees(std::atan2(l.x, l.z)), glm::degrees(std::asin(std::clamp(l.y, -1.0f, 1.0f)))};
}

AnalysisRange symmetricRange(AnalysisRange range) {
    const double m = std::max(std::abs(range.low), std::abs(range.high));
    return {-m, m};
}

double asRangeFieldShows(double value) {
    std::array<char, 64> text{};
    std::snprintf(text.data(), text.size(), rangeFieldFormat, value);
    return std::strtod(text.data(), nullptr);
}

AnalysisRange rangeAsFieldsShow(AnalysisRange range) { return {asRangeFieldShows(range.low), asRangeFieldShows(range.high)}; }

}  // namespace donut::editor
