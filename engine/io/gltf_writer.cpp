#include "engine/io/gltf_writer.h"

#include "engine/base/error.h"
#include "engine/base/piece_stream.h"
#include "engine/io/normal_map.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cstdint>
#include <limits>

namespace donut {

namespace {

using nlohmann::json;

constexpr int arrayBuffer = 34962, elementArrayBuffer = 34963;
constexpr int floatComponent = 5126, uint32Component = 5125;

glm::vec3 toGltfAxes(glm::vec3 v) { return {v.x, v.z, -v.y}; }

std::size_t padded4(std::size_t n) { return (n + 3) / 4 * 4; }

// Where each part of the binary buffer lies: the four vertex arrays, the
// indices, then (GLB only) the PNG.
struct BufferLayout {
    std::size_t vertices = 0, indices = 0;
    std::size_t positions = 0, normals = 0, tangents = 0, texCoords = 0, triangles = 0, image = 0, end = 0;
    std::size_t imageBytes = 0;

    BufferLayout(const GltfScene& scene, bool withImage) {
        vertices = scene.seam.vertexCount();
        indices = 3 * (2 * scene.seam.quads.size() + scene.seam.triangles.size());
        normals = positions + 12 * vertices;
        tangents = normals + 12 * vertices;
        texCoords = tangents + 16 * vertices;
        triangles = texCoords + 8 * vertices;
        image = triangles + 4 * indices;
        imageBytes = withImage ? scene.normalMapPng.size() : 0;
        end = padded4(image + imageBytes);
    }
};

void requireWritable(const GltfScene& scene) {
    requireFinite(scene.mesh);
    const std::size_t n = scene.mesh.positions.size();
    if (scene.mesh.normals.size() != n || scene.mesh.tangentsU.size() != n || scene.mesh.tangentsV.size() != n)
        throw Error("glTF needs the mesh's normals and tangents: refused, nothing written");
    if (scene.seam.meshVertices != n)
        throw Error(fmt::format("the texture seam is of a mesh of {} vertices, not {}: refused, nothing written",
                                scene.seam.meshVertices, n));
    if (scene.seam.vertexCount() > std::numeric_limits<std::uint32_t>::max())
        throw Error("the mesh has more vertices than uint32 indices reach: refused, nothing written");
}

json bufferView(std::size_t offset, std::size_t length, int target) {
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    if (target != 0) view["target"] = target;
    return view;
}

json vectorBounds(const std::vector<glm::vec3>& positions, bool maximum) {
    glm::vec3 bound = toGltfAxes(positions.front());
    for (const glm::vec3& p : positions) bound = maximum ? glm::max(bound, toGltfAxes(p)) : glm::min(bound, toGltfAxes(p));
    return json::array({double(bound.x), double(bound.y), double(bound.z)});
}

// Node 1, in the scene after the donut.
void addCamera(json& gltf, const GltfCamera& camera) {
    // Donut's world to glTF's: (x, y, z) -> (x, z, -y), as the vertices.
    const glm::mat4 axes(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 0, 1));
    const glm::mat4 m = axes * camera.cameraToWorld;
    json matrix = json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) matrix.push_back(double(m[c][r]));  // column-major, as glTF's
    gltf["nodes"].push_back({{"name", "donut camera"}, {"camera", 0}, {"matrix", matrix}});
    gltf["scenes"][0]["nodes"].push_back(1);
    gltf["cameras"] = json::array({{{"name", "donut camera"},
                                    {"type", "perspective"},
                                    {"perspective",
                                     {{"yfov", camera.yfovRadians},
                                      {"aspectRatio", camera.aspectRatio},
                                      {"znear", camera.znear},
                                      {"zfar", camera.zfar}}}}});
}

json document(const GltfScene& scene, const BufferLayout& layout, const std::string& bufferUri,
              const std::string& imageUri) {
    const std::size_t v = layout.vertices;
    json accessors = json::array({
        {{"bufferView", 0}, {"componentType", floatComponent}, {"count", v}, {"type", "VEC3"},
         {"min", vectorBounds(scene.mesh.positions, false)}, {"max", vectorBounds(scene.mesh.positions, true)}},
        {{"bufferView", 1}, {"componentType", floatComponent}, {"count", v}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", floatComponent}, {"count", v}, {"type", "VEC4"}},
        {{"bufferView", 3}, {"componentType", floatComponent}, {"count", v}, {"type", "VEC2"}},
        {{"bufferView", 4}, {"componentType", uint32Component}, {"count", layout.indices}, {"type", "SCALAR"}},
    });
    json views = json::array({
        bufferView(layout.positions, 12 * v, arrayBuffer),
        bufferView(layout.normals, 12 * v, arrayBuffer),
        bufferView(layout.tangents, 16 * v, arrayBuffer),
        bufferView(layout.texCoords, 8 * v, arrayBuffer),
        bufferView(layout.triangles, 4 * layout.indices, elementArrayBuffer),
    });
    const PbrMaterial& m = scene.material;
    json material = {{"name", "donut gold"},
                     {"pbrMetallicRoughness",
                      {{"baseColorFactor", {m.baseColor.r, m.baseColor.g, m.baseColor.b, 1.0}},
                       {"metallicFactor", m.metallic},
                       {"roughnessFactor", m.roughness}}}};
    if (scene.doubleSided) material["doubleSided"] = true;
    json gltf = {
        {"asset", {{"version", "2.0"}, {"generator", scene.generator}}},
        {"scene", 0},
        {"scenes", json::array({{{"name", "donut"}, {"nodes", {0}}}})},
        {"nodes", json::array({{{"name", "donut"}, {"mesh", 0}}})},
        {"meshes", json::array({{{"name", "donut"},
                                 {"primitives", json::array({{{"attributes",
                                                               {{"POSITION", 0}, {"NORMAL", 1}, {"TANGENT", 2},
                                                                {"TEXCOORD_0", 3}}},
                                                              {"indices", 4},
                                                              {"material", 0},
                                                              {"mode", 4}}})}}})},
    };
    if (scene.camera) addCamera(gltf, *scene.camera);
    if (!scene.normalMapPng.empty()) {
        material["normalTexture"] = {{"index", 0}};
        constexpr int repeat = 10497, clampToEdge = 33071;
        gltf["samplers"] = json::array({{{"magFilter", 9729},
                                         {"minFilter", 9987},
                                         {"wrapS", scene.wrap.s ? repeat : clampToEdge},
                                         {"wrapT", scene.wrap.t ? repeat : clampToEdge}}});
        gltf["textures"] = json::array({{{"sampler", 0}, {"source", 0}}});
        json image = {{"name", "donut normal map"}, {"mimeType", "image/png"}};
        if (imageUri.empty()) {
            image["bufferView"] = views.size();
            views.push_back(bufferView(layout.image, layout.imageBytes, 0));
        } else {
            image["uri"] = imageUri;
        }
        gltf["images"] = json::array({image});
    }
    json buffer = {{"byteLength", layout.end}};
    if (!bufferUri.empty()) buffer["uri"] = bufferUri;
    gltf["materials"] = json::array({material});
    gltf["accessors"] = accessors;
    gltf["bufferViews"] = views;
    gltf["buffers"] = json::array({buffer});
    return gltf;
}

// The buffer's bytes in BufferLayout's order.
void streamBuffer(const GltfScene& scene, const BufferLayout& layout, PieceStream& out) {
    static_assert(std::endian::native == std::endian::little, "glTF bytes are written in host order");
    const SurfaceMesh& mesh = scene.mesh;
    const TextureSeam& seam = scene.seam;
    const auto written = [&seam](std::size_t w) { return seam.meshVertex(std::uint32_t(w)); };
    for (std::size_t w = 0; w < layout.vertices; ++w, out.itemDone()) out.appendBytes(toGltfAxes(mesh.positions[written(w)]));
    for (std::size_t w = 0; w < layout.vertices; ++w, out.itemDone()) out.appendBytes(toGltfAxes(mesh.normals[written(w)]));
    for (std::size_t w = 0; w < layout.vertices; ++w, out.itemDone()) {
        const std::uint32_t i = written(w);
        const glm::vec4 t = vertexTangent(mesh.tangentsU[i], mesh.tangentsV[i], mesh.normals[i], mesh.orientation);
        out.appendBytes(glm::vec4(toGltfAxes(glm::vec3(t)), t.w));
    }
    for (std::size_t w = 0; w < layout.vertices; ++w, out.itemDone()) out.appendBytes(seam.texCoords[w]);
    // Quads split along their 0-2 diagonal, as enclosedVolume() does.
    for (const auto& q : seam.quads) {
        for (const std::uint32_t i : {q[0], q[1], q[2], q[0], q[2], q[3]}) out.appendBytes(i);
        out.itemDone();
    }
    for (const auto& t : seam.triangles) {
        for (const std::uint32_t i : t) out.appendBytes(i);
        out.itemDone();
    }
    if (layout.imageBytes > 0) out.appendBytes(std::string_view(scene.normalMapPng));
    for (std::size_t k = layout.image + layout.imageBytes; k < layout.end; ++k) out.appendBytes(std::uint8_t(0));
}

std::size_t itemCount(const BufferLayout& layout, const GltfScene& scene) {
    return 4 * layout.vertices + scene.seam.quads.size() + scene.seam.triangles.size();
}

}  // namespace

void writeGlb(const GltfScene& scene, const ByteSink& write, const std::function<void(double)>& onProgress) {
    requireWritable(scene);
    const BufferLayout layout(scene, true);
    std::string text = document(scene, layout, "", "").dump();
    text.append(padded4(text.size()) - text.size(), ' ');  // the JSON chunk is padded with spaces
    const std::size_t total = 12 + 8 + text.size() + 8 + layout.end;
    if (total > std::numeric_limits<std::uint32_t>::max())
        throw Error(fmt::format("a .glb holds at most 4 GiB; this one would be {} bytes: refused, nothing written", total));
    PieceStream out(write, onProgress, itemCount(layout, scene));
    const auto u32 = [&out](std::size_t n) { out.appendBytes(std::uint32_t(n)); };
    u32(0x46546C67);  // "glTF"
    u32(2);
    u32(total);
    u32(text.size());
    u32(0x4E4F534A);  // "JSON"
    out.appendBytes(std::string_view(text));
    u32(layout.end);
    u32(0x004E4942);  // "BIN"
    streamBuffer(scene, layout, out);
    out.finish();
}

std::string gltfJson(const GltfScene& scene, const std::string& bufferFile, const std::string& imageFile) {
    requireWritable(scene);
    return document(scene, BufferLayout(scene, false), fileUri(bufferFile), fileUri(imageFile)).dump(1) + "\n";
}

void writeGltfBuffer(const GltfScene& scene, const ByteSink& write, const std::function<void(double)>& onProgress) {
    requireWritable(scene);
    const BufferLayout layout(scene, false);
    PieceStream out(write, onProgress, itemCount(layout, scene));
    streamBuffer(scene, layout, out);
    out.finish();
}

std::string fileUri(const std::string& fileName) {
    std::string uri;
    for (const unsigned char c : fileName) {
        const bool unreserved = std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~';
        uri += unreserved ? std::string(1, char(c)) : fmt::format("%{:02X}", c);
    }
    return uri;
}

}  // namespace donut
