#include "engine/io/ply_writer.h"

#include "engine/base/error.h"
#include "engine/base/piece_stream.h"

#include <fmt/format.h>

#include <bit>
#include <cstdint>

namespace donut {

void writePly(const SurfaceMesh& mesh, const std::function<void(std::string_view)>& write,
              const std::function<void(double)>& onProgress) {
    static_assert(std::endian::native == std::endian::little, "PLY bytes are written in host order");
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "a vec3 is written as its three floats");
    requireFinite(mesh);
    const std::size_t vertices = mesh.positions.size();
    const bool tangents = mesh.tangentsU.size() == vertices && mesh.tangentsV.size() == vertices;
    const bool curvature = mesh.gaussianCurvature.size() == vertices && mesh.meanCurvature.size() == vertices;
    if (mesh.normals.size() != vertices)
        throw Error(fmt::format("the mesh has {} normals for {} vertices: refused, nothing written", mesh.normals.size(),
                                vertices));
    PieceStream out(write, onProgress, vertices + mesh.quads.size() + mesh.triangles.size());
    fmt::format_to(std::back_inserter(out.buffer()),
                   "ply\nformat binary_little_endian 1.0\ncomment donut: bi-cubic B-spline surface\nelement vertex {}\n"
                   "property float x\nproperty float y\nproperty float z\n"
                   "property float nx\nproperty float ny\nproperty float nz\n{}{}"
                   "element face {}\nproperty list uchar int vertex_indices\nend_header\n",
                   vertices,
                   tangents ? "property float tux\nproperty float tuy\nproperty float tuz\n"
                              "property float tvx\nproperty float tvy\nproperty float tvz\n"
                            : "",
                   curvature ? "property float gaussian_curvature\nproperty float mean_curvature\n" : "",
                   mesh.quads.size() + mesh.triangles.size());
    for (std::size_t i = 0; i < vertices; ++i) {
        out.appendBytes(mesh.positions[i]);
        out.appendBytes(mesh.normals[i]);
        if (tangents) {
            out.appendBytes(mesh.tangentsU[i]);
            out.appendBytes(mesh.tangentsV[i]);
        }
        if (curvature) {
            out.appendBytes(mesh.gaussianCurvature[i]);
            out.appendBytes(mesh.meanCurvature[i]);
        }
        out.itemDone();
    }
    const auto face = [&out](const auto& indices) {
        out.appendBytes(std::uint8_t(indices.size()));
        for (const std::uint32_t index : indices) out.appendBytes(std::int32_t(index));
        out.itemDone();
    };
    for (const auto& q : mesh.quads) face(q);
    for (const auto& t : mesh.triangles) face(t);
    out.finish();
}

}  // namespace donut
