// The interchange formats' bytes (glTF, STL, textured OBJ + MTL), the texture
// seam, the baked normal map and the multi-file atomic write, checked against
// expectations computed here from the surface and the file specifications.
#include "tests/interchange/gltf_reader.h"
#include "tests/support/scratch_dir.h"

#include "engine/base/atomic_file.h"
#include "engine/base/error.h"
#include "engine/base/worst_error.h"
#include "engine/io/gltf_writer.h"
#include "engine/io/mtl_writer.h"
#include "engine/io/normal_map.h"
#include "engine/io/obj_writer.h"
#include "engine/io/stl_writer.h"
#include "engine/mesh/adaptive_mesh.h"
#include "engine/mesh/net_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/scene/bump_gradient.h"
#include "engine/scene/pbr_material.h"
#include "engine/surface/cpu_evaluator.h"
#include "engine/surface/net_presets.h"
#include "engine/surface/nurbs_grid.h"

#include <catch2/catch.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace donut;

namespace {

constexpr double pi = 3.14159265358979323846;

struct UniformMesh {
    SurfaceGrid grid;
    SurfaceMesh mesh;
};

UniformMesh uniformMesh(const ControlNet& net, int level) {
    CpuEvaluator cpu;
    cpu.evaluate(net, level);
    return {cpu.samples().grid, buildSurfaceMesh(cpu.samples())};
}

std::string collect(const std::function<void(const ByteSink&)>& produce) {
    std::string bytes;
    produce([&bytes](std::string_view piece) { bytes += piece; });
    return bytes;
}

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The texture's extent of a face in s and t.
glm::vec2 faceSpan(const std::vector<glm::vec2>& st, const auto& corners) {
    glm::vec2 low(1e9f), high(-1e9f);
    for (const std::uint32_t v : corners) {
        low = glm::min(low, st[v]);
        high = glm::max(high, st[v]);
    }
    return high - low;
}

// A height field as steep as the bump texture: T = 0.5 + 0.25 sin(128 pi x / W) cos(64 pi y / H).
HeightField wavyField() {
    HeightField f{bumpWidth, bumpHeight, std::vector<float>(std::size_t(bumpWidth) * bumpHeight)};
    for (int y = 0; y < bumpHeight; ++y)
        for (int x = 0; x < bumpWidth; ++x)
            f.values[std::size_t(y) * bumpWidth + std::size_t(x)] =
                float(0.5 + 0.25 * std::sin(2 * pi * 64 * x / bumpWidth) * std::cos(2 * pi * 32 * y / bumpHeight));
    return f;
}

}  // namespace

TEST_CASE("seam: the uniform grid repeats one ring, one tube circle and their crossing, nothing else", "[interchange]") {
    const UniformMesh u = uniformMesh(ControlNet::defaultDonut(), 5);
    const TextureSeam seam = splitTextureSeam(u.mesh, gridTexCoords(u.grid));
    const int R = u.grid.ringCount(), C = u.grid.tubeCount();
    CHECK(seam.repeats() == std::size_t(R + C + 1));
    CHECK(seam.vertexCount() == std::size_t((R + 1) * (C + 1)));
    for (std::size_t w = 0; w < seam.vertexCount(); ++w) {
        const glm::vec2 st = seam.texCoords[w];
        CHECK((st.x >= 0.0f && st.x <= 1.0f && st.y >= 0.0f && st.y <= 1.0f));
        if (w >= seam.meshVertices) CHECK((st.x == 1.0f || st.y == 1.0f));  // only the seam is repeated
    }
    // Every quad covers exactly one cell of the (R x C) texture grid.
    for (const auto& q : seam.quads) {
        const glm::vec2 span = faceSpan(seam.texCoords, q);
        CHECK(span.x == Approx(1.0 / R).epsilon(1e-5));
        CHECK(span.y == Approx(1.0 / C).epsilon(1e-5));
    }
}

TEST_CASE("seam: the adaptive mesh's faces stay within their patch in texture space", "[interchange]") {
    const ControlNet net = ControlNet::defaultDonut();
    const AdaptiveChoice choice = chooseAdaptive(net, 0.02);
    const auto& t = choice.tessellation;
    const TextureSeam seam = splitTextureSeam(t.mesh, adaptiveTexCoords(t.vertices, net.rows(), net.cols()));
    CHECK(seam.repeats() > 0);
    const auto within = [&](const auto& faces) {
        for (const auto& f : faces) {
            const glm::vec2 span = faceSpan(seam.texCoords, f);
            CHECK(span.x <= 1.0f / float(net.rows()) + 1e-6f);
            CHECK(span.y <= 1.0f / float(net.cols()) + 1e-6f);
        }
    };
    within(seam.quads);
    within(seam.triangles);
    for (std::size_t k = 0; k < seam.repeats(); ++k) {
        const glm::vec2 st = seam.texCoords[seam.meshVertices + k], own = seam.texCoords[seam.repeatOf[k]];
        CHECK((st.x == 1.0f || st.y == 1.0f));
        CHECK(own.x == st.x - std::floor(st.x));
    }
}

TEST_CASE("normal map: without slopes every texel is the unbumped normal", "[interchange]") {
    const ControlNet net = ControlNet::defaultDonut();
    const HeightField flat{bumpWidth, bumpHeight, std::vector<float>(std::size_t(bumpWidth) * bumpHeight, 0.3f)};
    const Image map = bakeNormalMap(net, bumpSlopes(flat), 0.15f, netOrientation(net));
    REQUIRE(map.width == bumpWidth);
    REQUIRE(map.height == bumpHeight);
    for (int y = 0; y < map.height; y += 7)
        for (int x = 0; x < map.width; x += 7) {
            const std::uint8_t* p = map.pixel(x, y);
            INFO(int(p[0]) << " " << int(p[1]) << " " << int(p[2]) << " " << int(p[3]));
            CHECK((p[0] == 128 && p[1] == 128 && p[2] == 255 && p[3] == 255));
        }
}

TEST_CASE("normal map: a texel decoded in glTF's tangent frame is formula (4) at the texel's centre", "[interchange]") {
    const ControlNet net = ControlNet::defaultDonut();
    const float orientation = netOrientation(net), strength = 0.15f;
    const HeightField field = wavyField();
    const Image map = bakeNormalMap(net, bumpSlopes(field), strength, orientation);
    double worst = 0.0;
    int tilted = 0;
    for (int y = 3; y < map.height; y += 37)
        for (int x = 5; x < map.width; x += 41) {
            const double s = (x + 0.5) / map.width, t = (y + 0.5) / map.height;
            const int r = int(s * net.rows()), c = int(t * net.cols());
            const SurfacePoint p = evaluateSurface(net, {r, c}, s * net.rows() - r, t * net.cols() - c);
            // Formula (4) in double, from the seed: N' = N + dT/du (N x t_v)^ - dT/dv (N x t_u)^, outward.
            const glm::vec2 g = bumpGradient(field, glm::vec2(float(s), float(t)), net.rows(), net.cols(), strength);
            const glm::dvec3 N = glm::cross(p.tangentU, p.tangentV);
            const glm::dvec3 bumped = double(orientation) * glm::normalize(N + double(g.x) * glm::normalize(glm::cross(N, p.tangentV)) -
                                                                       double(g.y) * glm::normalize(glm::cross(N, p.tangentU)));
            // glTF's frame: T along t_u, B toward decreasing t (the image's up), N outward.
            const glm::dvec3 n = double(orientation) * glm::normalize(N), T = glm::normalize(p.tangentU);
            const glm::dvec3 B = -glm::normalize(p.tangentV - glm::dot(p.tangentV, T) * T);
            const glm::dvec3 expected(glm::dot(bumped, T), glm::dot(bumped, B), glm::dot(bumped, n));
            const glm::dvec3 decoded(decodeNormalTexel(map.pixel(x, y)));
            worst = worseError(worst, glm::length(decoded - expected));
            tilted += expected.z < 0.999;
        }
    INFO("worst difference " << worst);
    CHECK(tilted > 20);          // the field does tilt the normals
    CHECK(worst < 2.0 / 255.0);  // within the 8-bit quantisation
}

TEST_CASE("pbr: the seed's gold in glTF's terms", "[interchange]") {
    // Blinn-Phong exponent 4 n, Beckmann width sqrt(2 / (4n + 2)), roughness its square root.
    CHECK(roughnessFromPhong(51.2f) == Approx(std::pow(2.0 / 206.8, 0.25)).epsilon(1e-6));
    CHECK(srgbToLinear(0.0f) == 0.0f);
    CHECK(srgbToLinear(1.0f) == Approx(1.0f));
    CHECK(srgbToLinear(0.5f) == Approx(0.214041f).epsilon(1e-4));
    const PbrMaterial gold = pbrFromPhong(Material{});
    CHECK(gold.metallic == 1.0f);
    CHECK(gold.baseColor.r == Approx(srgbToLinear(0.75164f)));
}

TEST_CASE("glTF: the .glb holds the surface, its seam, tangents and a gold material with a normal map", "[interchange]") {
    const UniformMesh u = uniformMesh(ControlNet::defaultDonut(), 5);
    const SurfaceMesh& mesh = u.mesh;
    const TextureSeam seam = splitTextureSeam(mesh, gridTexCoords(u.grid));
    const GltfScene scene{mesh, seam, pbrFromPhong(Material{}), std::string("\x89PNG fake", 9), "donut test"};
    const std::string bytes = collect([&](const ByteSink& w) { writeGlb(scene, w); });
    const test::Gltf gltf = test::parseGlb(bytes);
    const auto& json = gltf.json;
    CHECK(json["asset"]["version"] == "2.0");
    CHECK(json["asset"]["generator"] == "donut test");
    const auto& material = json["materials"][0];
    CHECK(material["pbrMetallicRoughness"]["metallicFactor"] == 1.0);
    CHECK(material["normalTexture"]["index"] == 0);
    // The image is the PNG's bytes, in the buffer.
    const auto& imageView = json["bufferViews"][json["images"][0]["bufferView"].get<int>()];
    CHECK(gltf.bin.substr(imageView["byteOffset"].get<std::size_t>(), imageView["byteLength"].get<std::size_t>()) ==
          std::string("\x89PNG fake", 9));

    const auto positions = gltf.accessor<float>(gltf.attribute("POSITION"));
    const auto normals = gltf.accessor<float>(gltf.attribute("NORMAL"));
    const auto tangents = gltf.accessor<float>(gltf.attribute("TANGENT"));
    const auto uv = gltf.accessor<float>(gltf.attribute("TEXCOORD_0"));
    const auto indices = gltf.accessor<std::uint32_t>(json["meshes"][0]["primitives"][0]["indices"].get<int>());
    const std::size_t V = seam.vertexCount();
    REQUIRE(positions.size() == 3 * V);
    REQUIRE(tangents.size() == 4 * V);
    REQUIRE(uv.size() == 2 * V);
    REQUIRE(indices.size() == 6 * mesh.quads.size());
    const auto vec3At = [](const std::vector<float>& a, std::size_t i) { return glm::dvec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); };
    // +Y up: donut's (x, y, z) is (x, z, -y).
    for (std::size_t w = 0; w < V; ++w) {
        const glm::dvec3 p(mesh.positions[seam.meshVertex(std::uint32_t(w))]);
        CHECK(vec3At(positions, w) == glm::dvec3(p.x, p.z, -p.y));
        const glm::dvec3 n = vec3At(normals, w), t(tangents[4 * w], tangents[4 * w + 1], tangents[4 * w + 2]);
        CHECK(glm::length(n) == Approx(1.0).margin(1e-6));
        CHECK(glm::length(t) == Approx(1.0).margin(1e-6));
        CHECK(std::abs(glm::dot(n, t)) < 1e-5);
        CHECK(std::abs(tangents[4 * w + 3]) == 1.0f);
    }
    // Outward: positive volume with glTF's counter-clockwise front faces;
    // the rotation to +Y up keeps it.
    double volume = 0.0;
    for (std::size_t k = 0; k < indices.size(); k += 3) {
        REQUIRE(std::max({indices[k], indices[k + 1], indices[k + 2]}) < V);
        volume += glm::dot(vec3At(positions, indices[k]),
                           glm::cross(vec3At(positions, indices[k + 1]), vec3At(positions, indices[k + 2])));
    }
    CHECK(volume / 6.0 == Approx(enclosedVolume(mesh)).epsilon(1e-6));
    CHECK(volume > 0.0);
    // The POSITION bounds are exact.
    const auto& a = json["accessors"][gltf.attribute("POSITION")];
    for (int c = 0; c < 3; ++c) {
        float low = 1e30f, high = -1e30f;
        for (std::size_t w = 0; w < V; ++w) {
            low = std::min(low, positions[3 * w + std::size_t(c)]);
            high = std::max(high, positions[3 * w + std::size_t(c)]);
        }
        CHECK(a["min"][c].get<double>() == double(low));
        CHECK(a["max"][c].get<double>() == double(high));
    }
}

TEST_CASE("glTF: the tangent frame's bitangent points where t decreases", "[interchange]") {
    const UniformMesh u = uniformMesh(ControlNet::defaultDonut(), 5);
    const SurfaceMesh& m = u.mesh;
    for (std::size_t i = 0; i < m.positions.size(); i += 5) {
        const glm::vec4 t = vertexTangent(m.tangentsU[i], m.tangentsV[i], m.normals[i], m.orientation);
        const glm::vec3 B = glm::cross(m.normals[i], glm::vec3(t)) * t.w;
        CHECK(glm::dot(B, m.tangentsV[i]) < 0.0f);
        CHECK(glm::dot(glm::vec3(t), m.tangentsU[i]) > 0.0f);
    }
}

TEST_CASE("glTF: no normal map, no texture, the .gltf names its buffer by URI", "[interchange]") {
    const UniformMesh u = uniformMesh(ControlNet::defaultDonut(), 3);
    const TextureSeam seam = splitTextureSeam(u.mesh, gridTexCoords(u.grid));
    const GltfScene plain{u.mesh, seam, pbrFromPhong(Material{}), "", "donut test"};
    const auto json = nlohmann::json::parse(gltfJson(plain, "my donut.bin", ""));
    CHECK(json["buffers"][0]["uri"] == "my%20donut.bin");
    CHECK(!json["materials"][0].contains("normalTexture"));
    CHECK(!json.contains("images"));
    const std::string bin = collect([&](const ByteSink& w) { writeGltfBuffer(plain, w); });
    CHECK(bin.size() == json["buffers"][0]["byteLength"].get<std::size_t>());
    CHECK(bin.size() == seam.vertexCount() * (12 + 12 + 16 + 8) + 4 * 6 * u.mesh.quads.size());
}

TEST_CASE("glTF: a mesh without tangents or with a NaN is refused before a byte is written", "[interchange]") {
    UniformMesh u = uniformMesh(ControlNet::defaultDonut(), 3);
    const TextureSeam seam = splitTextureSeam(u.mesh, gridTexCoords(u.grid));
    std::string bytes;
    const ByteSink sink = [&bytes](std::string_view p) { bytes += p; };
    SurfaceMesh bare = u.mesh;
    bare.tangentsU.clear();
    CHECK_THROWS_WITH(writeGlb({bare, seam, {}, "", "x"}, sink), Catch::Contains("tangents"));
    u.mesh.positions[7].y = std::nanf("");
    CHECK_THROWS_WITH(writeGlb({u.mesh, seam, {}, "", "x"}, sink), Catch::Contains("not finite"));
    CHECK(bytes.empty());
}

TEST_CASE("STL: binary, two triangles a quad, wound outward, scaled to millimetres", "[interchange]") {
    const UniformMesh u = uniformMesh(ControlNet::defaultDonut(), 5);
    const double scale = 25.4;
    const std::string bytes = collect([&](const ByteSink& w) { writeStl(u.mesh, scale, w); });
    REQUIRE(bytes.size() >= 84);
    const std::uint32_t count = test::u32At(bytes, 80);
    CHECK(count == 2 * u.mesh.quads.size());
    REQUIRE(bytes.size() == 84 + 50 * std::size_t(count));
    double volume = 0.0;
    int facingIn = 0;
    for (std::size_t k = 0; k < count; ++k) {
        float f[12];
        std::memcpy(f, bytes.data() + 84 + 50 * k, sizeof(f));
        const glm::dvec3 n(f[0], f[1], f[2]), a(f[3], f[4], f[5]), b(f[6], f[7], f[8]), c(f[9], f[10], f[11]);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
        facingIn += glm::dot(glm::cross(b - a, c - a), n) < 0.0;
        CHECK(glm::length(n) == Approx(1.0).margin(1e-5));
    }
    CHECK(facingIn == 0);
    CHECK(volume == Approx(enclosedVolume(u.mesh) * scale * scale * scale).epsilon(1e-5));
    std::string ignored;
    CHECK_THROWS_WITH(writeStl(u.mesh, -1.0, [&](std::string_view p) { ignored += p; }), Catch::Contains("--scale"));
    CHECK_THROWS_WITH(writeStl(u.mesh, 1e38, [&](std::string_view p) { ignored += p; }), Catch::Contains("float"));
    CHECK(ignored.empty());
}

TEST_CASE("OBJ: texture coordinates per seam vertex, positions shared, and the material named", "[interchange]") {
    const UniformMesh u = uniformMesh(ControlNet::defaultDonut(), 3);
    const TextureSeam seam = splitTextureSeam(u.mesh, gridTexCoords(u.grid));
    const std::string text = collect([&](const ByteSink& w) { writeObj(u.mesh, w, {}, {&seam, "d.mtl", "gold"}); });
    std::istringstream in(text);
    std::string line;
    std::map<std::string, std::size_t> counts;
    std::vector<glm::vec2> vt;
    bool mtllib = false, usemtl = false;
    int faceErrors = 0;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string key;
        words >> key;
        ++counts[key];
        if (key == "mtllib") mtllib = line == "mtllib d.mtl";
        if (key == "usemtl") usemtl = line == "usemtl gold";
        if (key == "vt") {
            glm::vec2 t;
            words >> t.x >> t.y;
            vt.push_back(t);
        }
        if (key == "f") {
            std::string corner;
            glm::vec2 low(1e9f), high(-1e9f);
            while (words >> corner) {
                int v = 0, t = 0, n = 0;
                char slash1 = 0, slash2 = 0;
                std::istringstream c(corner);
                c >> v >> slash1 >> t >> slash2 >> n;
                faceErrors += v != n || slash1 != '/' || slash2 != '/' || t < 1 || std::size_t(t) > vt.size();
                if (t >= 1 && std::size_t(t) <= vt.size()) {
                    low = glm::min(low, vt[std::size_t(t - 1)]);
                    high = glm::max(high, vt[std::size_t(t - 1)]);
                }
            }
            faceErrors += (high.x - low.x) > 0.5f || (high.y - low.y) > 0.5f;
        }
    }
    CHECK(mtllib);
    CHECK(usemtl);
    CHECK(counts["v"] == u.mesh.positions.size());
    CHECK(counts["vn"] == u.mesh.positions.size());
    CHECK(counts["vt"] == seam.vertexCount());
    CHECK(counts["f"] == u.mesh.quads.size());
    CHECK(faceErrors == 0);
}

TEST_CASE("MTL: the Phong gold as given, and the maps only with the bump", "[interchange]") {
    Material m;
    m.shininess = 12.5f;
    const std::string plain = formatMtl(m, "gold", {});
    CHECK_THAT(plain, Catch::Contains("newmtl gold\n") && Catch::Contains("Kd 0.75164 0.60648 0.22648\n") &&
                          Catch::Contains("Ns 12.5\n") && Catch::Contains("Ka 0.24725 0.1995 0.0745\n"));
    CHECK_THAT(plain, !Catch::Contains("map_Bump") && !Catch::Contains("norm"));
    const std::string bumped = formatMtl(m, "gold", {"b.png", "n.png", 0.15f});
    CHECK_THAT(bumped, Catch::Contains("map_Bump -bm 0.15 b.png\n") && Catch::Contains("norm n.png\n"));
}

TEST_CASE("atomic files: all appear together, or none changes", "[interchange]") {
    const auto dir = test::scratchDir("atomic_files");
    const std::string a = (dir / "a.txt").string(), b = (dir / "b.txt").string();
    writeFileAtomically(a, "old a");
    const auto text = [](const char* t) { return [t](const ByteSink& w) { w(t); }; };
    // A failure while producing the second file: the first is untouched.
    CHECK_THROWS_WITH(streamFilesAtomically({{a, text("new a")},
                                             {b, [](const ByteSink&) { throw Error("b failed"); }}}),
                      "b failed");
    CHECK(readText(a) == "old a");
    CHECK(!std::filesystem::exists(b));
    // The second rename fails (a directory is in the way): the first is put back.
    std::filesystem::create_directories(dir / "b.txt" / "in the way");
    CHECK_THROWS_WITH(streamFilesAtomically({{a, text("new a")}, {b, text("new b")}}),
                      Catch::Contains("cannot write '" + b + "'"));
    CHECK(readText(a) == "old a");
    std::filesystem::remove_all(dir / "b.txt");
    // A new file that was made before the failing one is removed again.
    const std::string c = (dir / "c.txt").string();
    std::filesystem::create_directories(dir / "b.txt" / "in the way");
    CHECK_THROWS(streamFilesAtomically({{c, text("new c")}, {b, text("new b")}}));
    CHECK(!std::filesystem::exists(c));
    std::filesystem::remove_all(dir / "b.txt");
    streamFilesAtomically({{a, text("new a")}, {b, text("new b")}});
    CHECK(readText(a) == "new a");
    CHECK(readText(b) == "new b");
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
    CHECK(files == 2);  // no temporary or kept file left
}

TEST_CASE("glTF: an open net (the crease) has no texture seam: every vertex once, s and t in [0, 1] reaching both ends",
          "[interchange]") {
    const ControlNet crease = *presetNet("crease");
    const SurfaceSamples samples = evaluateNetGrid(crease, 5);
    const SurfaceMesh mesh = buildNetMesh(crease, samples);
    const TextureSeam seam = splitTextureSeam(mesh, netTexCoords(crease, samples.grid, mesh), netTextureWrap(crease));
    const std::string bytes = collect([&](const ByteSink& w) { writeGlb({mesh, seam, pbrFromPhong(Material{}), "", "t"}, w); });
    const test::Gltf gltf = test::parseGlb(bytes);
    const auto uv = gltf.accessor<float>(gltf.attribute("TEXCOORD_0"));
    const auto normals = gltf.accessor<float>(gltf.attribute("NORMAL"));
    const auto indices = gltf.accessor<std::uint32_t>(gltf.json["meshes"][0]["primitives"][0]["indices"].get<int>());
    // 4 x 2 patches of 4 x 4 cells: 17 x 9 grid vertices and the ridge's 9 copies, none repeated for a seam.
    REQUIRE(uv.size() == 2 * (17 * 9 + 9));
    CHECK(indices.size() == 6 * std::size_t(16 * 8));
    glm::vec2 low(1.0f), high(0.0f);
    for (std::size_t w = 0; w < uv.size() / 2; ++w) {
        low = glm::min(low, glm::vec2(uv[2 * w], uv[2 * w + 1]));
        high = glm::max(high, glm::vec2(uv[2 * w], uv[2 * w + 1]));
    }
    CHECK(low == glm::vec2(0.0f));
    CHECK(high == glm::vec2(1.0f));
    // No triangle stretches across the texture: each spans one cell, 1/16 by 1/8.
    for (std::size_t k = 0; k < indices.size(); k += 3) {
        const std::array<std::uint32_t, 3> t = {indices[k], indices[k + 1], indices[k + 2]};
        std::vector<glm::vec2> st;
        for (const std::uint32_t v : t) st.emplace_back(uv[2 * v], uv[2 * v + 1]);
        const glm::vec2 span = faceSpan(st, std::array<std::uint32_t, 3>{0, 1, 2});
        CHECK(span.x <= 1.0f / 16 + 1e-6f);
        CHECK(span.y <= 1.0f / 8 + 1e-6f);
    }
    // The ridge's two sides: the same position, normals about 79 degrees apart (+Y up in the file).
    const auto positions = gltf.accessor<float>(gltf.attribute("POSITION"));
    std::map<std::array<float, 3>, std::vector<glm::dvec3>> byPosition;
    for (std::size_t w = 0; w < positions.size() / 3; ++w)
        byPosition[{positions[3 * w], positions[3 * w + 1], positions[3 * w + 2]}].emplace_back(
            normals[3 * w], normals[3 * w + 1], normals[3 * w + 2]);
    int ridge = 0;
    for (const auto& [p, ns] : byPosition)
        if (ns.size() == 2) {
            ++ridge;
            CHECK(std::acos(glm::dot(ns[0], ns[1])) * 180.0 / pi == Approx(79.0).margin(2.0));
        }
    CHECK(ridge == 9);
}
