#pragma once
// glTF 2.0 of the exported surface (docs/formats.md): one mesh, one
// triangle primitive with POSITION, NORMAL, TANGENT (the analytic t_u, w the
// handedness, normal_map.h), TEXCOORD_0 (the shaders' (s, t)) and uint32
// indices, its vertices those of TextureSeam (the seam's repeated); one
// metallic-roughness material, with a normalTexture when a normal map is
// given. glTF is +Y up: donut's (x, y, z) is written as (x, z, -y), so that
// importers that turn +Y up into their +Z up (Blender) get donut's axes back.
// Net units are written as metres, unscaled.
#include "engine/base/atomic_file.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/scene/pbr_material.h"

#include <glm/mat4x4.hpp>

#include <functional>
#include <optional>
#include <string>

namespace donut {

// A perspective camera node (glTF's camera looks down its -Z, +Y up, as
// donut's eye space does).
struct GltfCamera {
    glm::mat4 cameraToWorld{1.0f};  // donut's axes (inverse of OrbitCamera::view())
    float yfovRadians = 0.7f;
    float aspectRatio = 16.0f / 9.0f;
    float znear = 0.1f, zfar = 100.0f;
};

struct GltfScene {
    const SurfaceMesh& mesh;  // with its tangents
    const TextureSeam& seam;
    PbrMaterial material;
    std::string normalMapPng;  // the PNG file's bytes; empty: no normal map
    std::string generator;     // asset.generator, e.g. "donut 0.2.0"
    std::optional<GltfCamera> camera = std::nullopt;  // a second node, the view donut renders
    // The normal map's sampler repeats along a closed direction of s, t and
    // clamps along an open one (whose texture does not wrap).
    TextureWrap wrap{};
    // An open surface: the material is doubleSided, so viewers that cull
    // back faces (three.js, most engines) show its inside as donut does.
    bool doubleSided = false;
};

// Binary glTF (.glb): the JSON chunk, then one buffer with the mesh and the
// PNG, streamed to `write` in pieces. Throws donut::Error (nothing passed to
// `write`) for a mesh with a non-finite number or without its tangents.
void writeGlb(const GltfScene& scene, const ByteSink& write, const std::function<void(double)>& onProgress = {});

// Text glTF (.gltf): the JSON names its buffer and image by the relative
// file names given (percent-encoded as URIs); the buffer holds the mesh alone.
std::string gltfJson(const GltfScene& scene, const std::string& bufferFile, const std::string& imageFile);
void writeGltfBuffer(const GltfScene& scene, const ByteSink& write, const std::function<void(double)>& onProgress = {});

// A relative file name as a URI reference: RFC 3986's unreserved characters
// as they are, every other byte as %XX.
std::string fileUri(const std::string& fileName);

}  // namespace donut
