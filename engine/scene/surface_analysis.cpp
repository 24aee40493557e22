#include "engine/scene/surface_analysis.h"

#include "engine/scene/scene_style.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace donut {

bool analysisMode(SurfaceShading mode) { return int(mode) >= MODE_FIRST_ANALYSIS; }

bool colourMapMode(SurfaceShading mode) { return int(mode) >= MODE_GAUSSIAN; }

double curvatureValue(SurfaceShading mode, glm::vec4 c, float orientation) {
    const double k1 = c.z, k2 = 2.0 * double(c.y) - double(c.z);
    const bool outward = orientation > 0.0f;
    switch (mode) {
    case SurfaceShading::gaussian: return c.x;
    case SurfaceShading::mean: return outward ? c.y : -c.y;
    case SurfaceShading::minCurvature: return outward ? k2 : -k1;
    case SurfaceShading::maxCurvature: return outward ? k1 : -k2;
    default: return 0.0;
    }
}

std::string analysisUnits(SurfaceShading mode) {
    switch (mode) {
    case SurfaceShading::gaussian: return "1/L^2";
    case SurfaceShading::draft: return "deg";
    default: return "1/L";
    }
}

std::string analysisSymbol(SurfaceShading mode) {
    switch (mode) {
    case SurfaceShading::gaussian: return "K";
    case SurfaceShading::mean: return "H";
    case SurfaceShading::minCurvature: return "k2";
    case SurfaceShading::maxCurvature: return "k1";
    case SurfaceShading::draft: return "draft";
    default: return "";
    }
}

AnalysisRange automaticRange(SurfaceShading mode, const std::vector<glm::vec4>& curvature, float orientation) {
    if (mode == SurfaceShading::draft) return {-90.0, 90.0};
    std::vector<double> magnitudes;
    for (const glm::vec4& c : curvature)
        if (c.w == 0.0f) magnitudes.push_back(std::abs(curvatureValue(mode, c, orientation)));
    double m = 0.0;
    if (!magnitudes.empty()) {
        const auto at = magnitudes.begin() + std::ptrdiff_t(double(magnitudes.size() - 1) * 0.99);
        std::nth_element(magnitudes.begin(), at, magnitudes.end());
        m = *at;
    }
    if (!(m > 1e-30) || !std::isfinite(m)) m = 1e-30;
    return {-m, m};
}

glm::vec3 colourMapColour(double t) {
    t = std::clamp(std::isfinite(t) ? t : 0.5, 0.0, 1.0);
    const double hue = (1.0 - t) * 2.0 / 3.0;  // 2/3 blue .. 0 red
    const auto channel = [hue](double offset) {
        return float(std::clamp(std::abs(std::fmod(hue * 6.0 + offset, 6.0) - 3.0) - 1.0, 0.0, 1.0));
    };
    return {channel(0.0), channel(4.0), channel(2.0)};
}

glm::vec3 analysisColour(double value, AnalysisRange range) {
    return colourMapColour((value - range.low) / (range.high - range.low));
}

bool zebraLight(glm::dvec3 n, glm::dvec3 view, glm::dvec3 axis, glm::dvec3 reference, int stripes, double width) {
    const glm::dvec3 r = view - 2.0 * glm::dot(view, n) * n;
    const double angle = std::atan2(glm::dot(r, glm::cross(axis, reference)), glm::dot(r, reference));
    const double phase = angle / (2.0 * std::numbers::pi) * double(stripes) * 0.5;
    return phase - std::floor(phase) < 1.0 - width;
}

bool isophoteLight(glm::dvec3 n, glm::dvec3 light, int bands) {
    const double value = std::clamp(glm::dot(n, light), -1.0, 1.0);
    const int band = std::min(int(std::floor((value + 1.0) * 0.5 * bands)), bands - 1);
    return band % 2 == 0;
}

glm::dvec3 zebraAxis(ZebraDirection direction) {
    return direction == ZebraDirection::vertical ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
}

glm::dvec3 zebraReference() { return {0.0, 0.0, 1.0}; }

}  // namespace donut
