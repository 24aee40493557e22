// The normal map of every kind of net (issue 36 item 8), judged by the
// independent NURBS reference (reference/nurbs_reference.h: global
// parameters, full knot vectors): a texel's (s, t) is the point
// t_0 + s (t_S - t_0) of each knot domain, the frame there is the reference's
// derivatives made local (times the span's length), and the bump's chain rule
// is ds/du = span length / domain length. Then the glTF a viewer reads: the
// file's normal, tangent and texture coordinate at each vertex with the map's
// texel there give the bumped normal of the reference surface.
#include "tests/interchange/gltf_reader.h"
#include "tests/reference/nurbs_test_support.h"

#include "engine/base/worst_error.h"
#include "engine/io/gltf_writer.h"
#include "engine/io/normal_map.h"
#include "engine/mesh/net_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/scene/bump_gradient.h"
#include "engine/scene/pbr_material.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"
#include "testing/sample_nets.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

using namespace donut;

namespace {

constexpr double pi = 3.14159265358979323846;

// T = 0.5 + 0.25 sin(2 pi a x / W) cos(2 pi b y / H): as steep as the bump
// texture at a = W / 16, b = H / 16.
HeightField wavyField(int width, int height) {
    HeightField f{width, height, std::vector<float>(std::size_t(width) * std::size_t(height))};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            f.values[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
                float(0.5 + 0.25 * std::sin(2 * pi * (width / 16) * x / width) * std::cos(2 * pi * (height / 16) * y / height));
    return f;
}

// Where texture coordinate x in [0, 1] lies in a direction, by the reference's
// breakpoints: the global parameter and the local derivative's factor (the
// length of the span holding it) and ds/du_local (that length over the domain's).
struct KnotPoint {
    double parameter = 0.0, spanLength = 1.0, texturePerLocal = 1.0;
};

KnotPoint knotPoint(const reference::NurbsDirection& d, int points, double x) {
    const std::vector<double> t = reference::nurbsBreakpoints(d, points);
    const double domain = t.back() - t.front(), u = t.front() + x * domain;
    std::size_t s = 0;
    while (s + 2 < t.size() && !(u < t[s + 1] && t[s + 1] > t[s])) ++s;
    while (t[s + 1] == t[s]) ++s;  // an empty span holds nothing
    return {u, t[s + 1] - t[s], (t[s + 1] - t[s]) / domain};
}

struct ExpectedTexel {
    glm::dvec3 inFrame{0.0};  // the bumped normal in glTF's (T, B, N) at the point
    glm::dvec3 bumped{0.0};   // the same in space
    glm::dvec3 normal{0.0};   // unbumped, oriented
    glm::dvec3 position{0.0};
};

// Formula (4) at texture coordinate st on the reference surface, in double:
// N' = N + dT/du (N x t_v)^ - dT/dv (N x t_u)^ on the local tangents.
ExpectedTexel expectedTexel(const ControlNet& net, const reference::NurbsNet& ref, const HeightField& field,
                            float strength, double orientation, glm::dvec2 st) {
    const KnotPoint a = knotPoint(ref.u, ref.rows, st.x), b = knotPoint(ref.v, ref.cols, st.y);
    const reference::NurbsPoint p = reference::evaluateNurbs(ref, a.parameter, b.parameter);
    const glm::dvec3 tu = p.du * a.spanLength, tv = p.dv * b.spanLength;
    const glm::vec2 perUnit = bumpGradient(field, glm::vec2(st), 1, 1, strength);  // strength * dT/ds, dT/dt
    const double dTdu = perUnit.x * a.texturePerLocal, dTdv = perUnit.y * b.texturePerLocal;
    const glm::dvec3 N = glm::cross(tu, tv);
    ExpectedTexel e;
    e.bumped = orientation *
               glm::normalize(N + dTdu * glm::normalize(glm::cross(N, tv)) - dTdv * glm::normalize(glm::cross(N, tu)));
    e.normal = orientation * glm::normalize(N);
    e.position = p.position;
    // glTF's frame: T along t_u, B toward decreasing t (the image's up), N oriented.
    const glm::dvec3 T = glm::normalize(tu), B = -glm::normalize(tv - glm::dot(tv, T) * T);
    e.inFrame = {glm::dot(e.bumped, T), glm::dot(e.bumped, B), glm::dot(e.bumped, e.normal)};
    (void)net;
    return e;
}

struct MapJudgement {
    double worst = 0.0;
    int judged = 0, tilted = 0;
};

// Every texel of a lattice prime to the patches, decoded, against the reference.
MapJudgement judgeMap(const ControlNet& net, const HeightField& field, float strength, int stepX, int stepY) {
    const float orientation = buildNetMesh(net, evaluateNetGrid(net, 3)).orientation;
    const Image map = bakeNormalMap(net, bumpSlopes(field), strength, orientation);
    REQUIRE(map.width == field.width);
    REQUIRE(map.height == field.height);
    const reference::NurbsNet ref = test::asReference(net);
    MapJudgement j;
    for (int y = 1; y < map.height; y += stepY)
        for (int x = 2; x < map.width; x += stepX) {
            const glm::dvec2 st((x + 0.5) / map.width, (y + 0.5) / map.height);
            const ExpectedTexel e = expectedTexel(net, ref, field, strength, orientation, st);
            const glm::dvec3 decoded(decodeNormalTexel(map.pixel(x, y)));
            j.worst = worseError(j.worst, glm::length(decoded - e.inFrame));
            j.tilted += e.inFrame.z < 0.999;
            ++j.judged;
        }
    return j;
}

}  // namespace

TEST_CASE("normal map: a texel of every preset is formula (4) on the reference surface at its knot-domain point",
          "[interchange][nurbs]") {
    const HeightField field = wavyField(bumpWidth, bumpHeight);
    for (const char* name : {"torus", "tube", "sheet", "crease"}) {
        const MapJudgement j = judgeMap(presetNet(name).value(), field, 0.15f, 41, 37);
        INFO(name << ": worst difference " << j.worst << " over " << j.judged << " texels, " << j.tilted << " tilted");
        CHECK(j.tilted > j.judged / 4);  // the field does tilt the normals
        CHECK(j.worst < 2.0 / 255.0);     // within the 8-bit quantisation
    }
}

TEST_CASE("normal map: a texel of a random net of each of the 16 kinds is formula (4) on the reference surface",
          "[interchange][nurbs]") {
    const HeightField field = wavyField(256, 128);
    unsigned seed = 360;
    for (const NurbsKind& kind : allNurbsKinds()) {
        const ControlNet net = randomNurbsNet(kind, ++seed);
        const MapJudgement j = judgeMap(net, field, 0.15f, 7, 5);
        INFO("seed " << seed << " u " << (kind.u == Closure::periodic ? "periodic" : "clamped") << " v "
                     << (kind.v == Closure::periodic ? "periodic" : "clamped") << (kind.uniform ? " uniform" : " knots")
                     << (kind.rational ? " rational" : "") << ": worst " << j.worst << " over " << j.judged
                     << " texels, " << j.tilted << " tilted");
        CHECK(j.tilted > j.judged / 4);
        CHECK(j.worst < 2.0 / 255.0);
    }
}

TEST_CASE("normal map: the exact torus's unbumped map is its analytic outward normal", "[interchange][nurbs]") {
    // R = 4, r = 2 about +z (net_presets.h): the outward normal at p is p less
    // the nearest point of the centre circle, over r.
    const ControlNet net = presetNet("torus").value();
    const HeightField flat{bumpWidth, bumpHeight, std::vector<float>(std::size_t(bumpWidth) * bumpHeight, 0.3f)};
    const float orientation = buildNetMesh(net, evaluateNetGrid(net, 3)).orientation;
    const reference::NurbsNet ref = test::asReference(net);
    double worstDegrees = 0.0;
    for (int y = 3; y < bumpHeight; y += 29)
        for (int x = 5; x < bumpWidth; x += 31) {
            const ExpectedTexel e = expectedTexel(net, ref, flat, 0.15f, orientation,
                                                  {(x + 0.5) / bumpWidth, (y + 0.5) / bumpHeight});
            const glm::dvec3 centre = 4.0 * glm::normalize(glm::dvec3(e.position.x, e.position.y, 0.0));
            const glm::dvec3 outward = glm::normalize(e.position - centre);
            worstDegrees = worseError(worstDegrees, std::acos(std::clamp(glm::dot(outward, e.normal), -1.0, 1.0)) * 180 / pi);
        }
    INFO("worst " << worstDegrees << " deg");
    CHECK(worstDegrees < 1e-4);  // the preset's points and weights are floats
    // And the baked map of a flat bump is the unbumped normal everywhere.
    const Image map = bakeNormalMap(net, bumpSlopes(flat), 0.15f, orientation);
    for (int y = 0; y < map.height; y += 7)
        for (int x = 0; x < map.width; x += 7) {
            const std::uint8_t* p = map.pixel(x, y);
            INFO(int(p[0]) << " " << int(p[1]) << " " << int(p[2]) << " at " << x << ", " << y);
            CHECK((p[0] == 128 && p[1] == 128 && p[2] == 255 && p[3] == 255));
        }
}

TEST_CASE("normal map: a viewer's bumped normal from the .glb's normal, tangent, texture coordinate and texel is the "
          "reference's (torus, sheet)",
          "[interchange][nurbs]") {
    const HeightField field = wavyField(bumpWidth, bumpHeight);
    const float strength = 0.15f;
    for (const char* name : {"torus", "sheet"}) {
        const ControlNet net = presetNet(name).value();
        const SurfaceSamples samples = evaluateNetGrid(net, 9);
        const SurfaceMesh mesh = buildNetMesh(net, samples);
        const TextureSeam seam = splitTextureSeam(mesh, netTexCoords(net, samples.grid, mesh), netTextureWrap(net));
        const Image map = bakeNormalMap(net, bumpSlopes(field), strength, mesh.orientation);
        std::string bytes;
        writeGlb({mesh, seam, pbrFromPhong(Material{}), "", "donut test"},
                 [&bytes](std::string_view piece) { bytes += piece; });
        const test::Gltf gltf = test::parseGlb(bytes);
        const auto normals = gltf.accessor<float>(gltf.attribute("NORMAL"));
        const auto tangents = gltf.accessor<float>(gltf.attribute("TANGENT"));
        const auto uv = gltf.accessor<float>(gltf.attribute("TEXCOORD_0"));
        const reference::NurbsNet ref = test::asReference(net);
        double worstDegrees = 0.0;
        int tilted = 0;
        const std::size_t V = uv.size() / 2;
        for (std::size_t w = 0; w < V; ++w) {
            // glTF 2.0, 3.9.3: B = cross(N, T) * w; the texel's (x, y, z) in (T, B, N).
            const glm::dvec3 N(normals[3 * w], normals[3 * w + 1], normals[3 * w + 2]);
            const glm::dvec3 T(tangents[4 * w], tangents[4 * w + 1], tangents[4 * w + 2]);
            const glm::dvec3 B = glm::cross(N, T) * double(tangents[4 * w + 3]);
            const glm::dvec2 st(uv[2 * w], uv[2 * w + 1]);
            const int x = std::min(int(st.x * map.width), map.width - 1), y = std::min(int(st.y * map.height), map.height - 1);
            const glm::dvec3 texel(decodeNormalTexel(map.pixel(x, y)));
            const glm::dvec3 seen = glm::normalize(texel.x * T + texel.y * B + texel.z * N);
            const ExpectedTexel e = expectedTexel(net, ref, field, strength, mesh.orientation,
                                                  {(x + 0.5) / map.width, (y + 0.5) / map.height});
            const glm::dvec3 expected(e.bumped.x, e.bumped.z, -e.bumped.y);  // glTF's +Y up
            worstDegrees = worseError(worstDegrees, std::acos(std::clamp(glm::dot(seen, expected), -1.0, 1.0)) * 180 / pi);
            tilted += e.inFrame.z < 0.999;
        }
        // The texel's quantisation (2/255 rad, 0.45 deg) and the vertex's frame
        // half a texel from the texel's centre (the torus's tube turns pi/512
        // rad there, 0.35 deg): 0.8 deg; measured 0.71 (torus), 0.38 (sheet).
        INFO(name << ": worst " << worstDegrees << " deg over " << V << " vertices, " << tilted << " tilted");
        CHECK(tilted > int(V) / 4);
        CHECK(worstDegrees < 0.8);
    }
}
