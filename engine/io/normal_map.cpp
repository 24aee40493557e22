#include "engine/io/normal_map.h"

#include "engine/scene/shading.h"
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/nurbs_evaluator.h"
#include "engine/surface/robust_normal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>
#include <vector>

namespace donut {

namespace {

glm::vec3 perpendicularPart(glm::vec3 t, glm::vec3 normal) { return unitOrZero(t - glm::dot(t, normal) * normal); }

glm::vec3 anyPerpendicular(glm::vec3 normal) {
    const glm::vec3 a = std::abs(normal.x) < 0.6f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return unitOrZero(glm::cross(normal, a));
}

// c * 0.5 + 0.5 in 0..255 (glTF decodes texel / 255 * 2 - 1). A zero lies
// half-way between 127 and 128; rounding noise must not pick the side.
std::uint8_t encodeUnit(float c) {
    const float snapped = std::abs(c) < 1e-5f ? 0.0f : c;
    return std::uint8_t(std::lround(std::clamp(snapped * 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

glm::vec4 vertexTangent(glm::vec3 tangentU, glm::vec3 tangentV, glm::vec3 normal, float orientation) {
    glm::vec3 t = perpendicularPart(tangentU, normal);
    if (t == glm::vec3(0.0f)) t = perpendicularPart(orientation * glm::cross(tangentV, normal), normal);
    if (t == glm::vec3(0.0f)) t = anyPerpendicular(normal);
    return {t, -orientation};
}

BumpedFrame bumpedFrame(glm::vec3 tangentU, glm::vec3 tangentV, glm::vec2 gradient, float orientation) {
    // surface.frag's lines, with the same fallbacks for a singular point.
    const glm::vec3 unitU = unitOrZero(tangentU), unitV = unitOrZero(tangentV);
    const glm::vec3 regular = orientation * unitCrossDirection(unitU, unitV);
    const glm::vec3 normal = regular != glm::vec3(0.0f) ? regular
                                                        : orientation * robustNormal(tangentU, tangentV, {0, 0, 1});
    const glm::vec3 bumped = bumpedNormal(orientation * glm::cross(tangentU, tangentV), regular, normal, unitU, unitV,
                                          gradient.x, gradient.y);
    return {normal, bumped};
}

namespace {

// A texel of the bumped normal in glTF's tangent frame at a point with these
// local tangents (bumpedFrame, vertexTangent: the frame the file's vertices get).
void writeTexel(Image& image, int x, int y, glm::vec3 tu, glm::vec3 tv, glm::vec2 gradient, float orientation) {
    const BumpedFrame frame = bumpedFrame(tu, tv, gradient, orientation);
    const glm::vec4 tangent = vertexTangent(tu, tv, frame.normal, orientation);
    const glm::vec3 T(tangent), B = glm::cross(frame.normal, T) * tangent.w;
    const glm::vec3 local = unitOrZero(
        glm::vec3(glm::dot(frame.bumped, T), glm::dot(frame.bumped, B), glm::dot(frame.bumped, frame.normal)));
    std::uint8_t* texel = image.pixel(x, y);
    texel[0] = encodeUnit(local.x);
    texel[1] = encodeUnit(local.y);
    texel[2] = encodeUnit(local.z);
    texel[3] = 255;
}

// The seed's kind: patch r of rows covers s in [r, r + 1] / rows (its own path,
// so its map stays byte for byte what it was).
void bakeSeedRows(const ControlNet& net, const BumpSlopes& slopes, float strength, float orientation, int firstRow,
                  int endRow, Image& image) {
    const int rows = net.rows(), cols = net.cols();
    for (int y = firstRow; y < endRow; ++y)
        for (int x = 0; x < slopes.width; ++x) {
            const double s = (x + 0.5) / slopes.width, t = (y + 0.5) / slopes.height;
            const int r = std::min(int(s * rows), rows - 1), c = std::min(int(t * cols), cols - 1);
            const SurfacePoint p = evaluateSurface(net, {r, c}, s * rows - r, t * cols - c);
            const glm::vec2 st{float(s), float(t)};
            writeTexel(image, x, y, glm::vec3(p.tangentU), glm::vec3(p.tangentV),
                       sampleBumpSlopes(slopes, st, rows, cols, strength), orientation);
        }
}

// Where texture coordinate x of a direction lies: the patch whose share
// [f[p], f[p+1]] of the knot domain holds it (patchDomainFractions, as the
// export's texture coordinates and surface.vert), the local parameter there
// and the share's width (ds/du, the bump's chain rule).
struct DomainPoint {
    int patch = 0;
    double local = 0.0;
    double width = 1.0;
};

std::vector<DomainPoint> texelDomainPoints(const std::vector<double>& f, int texels) {
    std::vector<DomainPoint> points;
    for (int k = 0; k < texels; ++k) {
        const double x = (k + 0.5) / texels;
        const int p = int(std::upper_bound(f.begin() + 1, f.end() - 1, x) - f.begin()) - 1;
        const double width = f[std::size_t(p) + 1] - f[std::size_t(p)];
        points.push_back({p, (x - f[std::size_t(p)]) / width, width});
    }
    return points;
}

// Every other kind: the exact NURBS evaluation (local derivatives, the
// quotient rule) at the texel's (patch, local u, local v).
struct NurbsTexels {
    explicit NurbsTexels(const ControlNet& net, const BumpSlopes& slopes)
        : bases(net), s(texelDomainPoints(patchDomainFractions(net.uDirection(), net.rows()), slopes.width)),
          t(texelDomainPoints(patchDomainFractions(net.vDirection(), net.cols()), slopes.height)) {}
    NetBases bases;
    std::vector<DomainPoint> s, t;
};

void bakeNurbsRows(const ControlNet& net, const NurbsTexels& texels, const BumpSlopes& slopes, float strength,
                   float orientation, int firstRow, int endRow, Image& image) {
    for (int y = firstRow; y < endRow; ++y)
        for (int x = 0; x < slopes.width; ++x) {
            const DomainPoint& u = texels.s[std::size_t(x)];
            const DomainPoint& v = texels.t[std::size_t(y)];
            const NurbsSample p = evaluateNurbs(net, texels.bases, {u.patch, v.patch}, u.local, v.local);
            const glm::vec2 st{float((x + 0.5) / slopes.width), float((y + 0.5) / slopes.height)};
            const glm::vec2 perUnit = sampleBumpSlopes(slopes, st, 1, 1, strength);  // dT/ds, dT/dt
            writeTexel(image, x, y, glm::vec3(p.du), glm::vec3(p.dv),
                       perUnit * glm::vec2(float(u.width), float(v.width)), orientation);
        }
}

}  // namespace

Image bakeNormalMap(const ControlNet& net, const BumpSlopes& slopes, float strength, float orientation) {
    Image image{slopes.width, slopes.height, std::vector<std::uint8_t>(std::size_t(slopes.width) * slopes.height * 4)};
    // Half a million surface evaluations: bands of rows on every core (each
    // texel is written by one band, so the result does not depend on them).
    const bool seedKind = net.uniformPeriodic();
    const std::optional<NurbsTexels> texels = seedKind ? std::nullopt : std::optional<NurbsTexels>(std::in_place, net, slopes);
    const int bands = std::clamp(int(std::thread::hardware_concurrency()), 1, 16);
    std::vector<std::jthread> pool;
    for (int b = 0; b < bands; ++b)
        pool.emplace_back([&, b] {
            const int first = slopes.height * b / bands, end = slopes.height * (b + 1) / bands;
            if (seedKind) bakeSeedRows(net, slopes, strength, orientation, first, end, image);
            else bakeNurbsRows(net, *texels, slopes, strength, orientation, first, end, image);
        });
    pool.clear();  // joins
    return image;
}

glm::vec3 decodeNormalTexel(const std::uint8_t* rgb) {
    return unitOrZero(glm::vec3(rgb[0], rgb[1], rgb[2]) / 127.5f - 1.0f);
}

}  // namespace donut
