#include "vtk_export.h"

#include "poly_data.h"

#include "engine/error.h"

#include <fmt/format.h>

#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <filesystem>

namespace donut::reference {

MeshFormat meshFormatFor(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".vtp") return MeshFormat::vtp;
    if (ext == ".ply") return MeshFormat::ply;
    throw Error(fmt::format("cannot write '{}': unknown mesh format '{}' (VTK export writes .vtp or .ply)", path, ext));
}

bool isVtkMeshPath(const std::string& path) {
    try {
        meshFormatFor(path);
        return true;
    } catch (const Error&) {
        return false;
    }
}

namespace {

std::string vtpBytes(vtkPolyData* polyData) {
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetInputData(polyData);
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToZLib();
    writer->WriteToOutputStringOn();
    if (writer->Write() != 1) throw Error("vtkXMLPolyDataWriter failed");
    return writer->GetOutputString();
}

// vtkPLYWriter (VTK 9.1) writes neither normals nor other point data, so the
// PLY is written here: binary little-endian, x y z, nx ny nz (read by
// vtkPLYReader, MeshLab, Blender), then the tangents tux tuy tuz tvx tvy tvz.
std::string plyBytes(const SurfaceMesh& mesh) {
    static_assert(std::endian::native == std::endian::little, "PLY bytes are written in host order");
    std::string out = fmt::format(
        "ply\nformat binary_little_endian 1.0\ncomment donut: bi-cubic B-spline surface\nelement vertex {}\n"
        "property float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "property float tux\nproperty float tuy\nproperty float tuz\n"
        "property float tvx\nproperty float tvy\nproperty float tvz\n"
        "element face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.positions.size(), mesh.quads.size() + mesh.triangles.size());
    const auto append = [&out](const auto& value) { out.append(reinterpret_cast<const char*>(&value), sizeof(value)); };
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        for (const glm::vec3* v :
             {&mesh.positions[i], &mesh.normals.at(i), &mesh.tangentsU.at(i), &mesh.tangentsV.at(i)})
            for (int k = 0; k < 3; ++k) append(float((*v)[k]));
    for (const auto& q : mesh.quads) {
        append(std::uint8_t(4));
        for (const std::uint32_t index : q) append(std::int32_t(index));
    }
    for (const auto& t : mesh.triangles) {
        append(std::uint8_t(3));
        for (const std::uint32_t index : t) append(std::int32_t(index));
    }
    return out;
}

}  // namespace

void writeMesh(const std::string& path, const SurfaceMesh& mesh, const AtomicWriteHooks& hooks) {
    const MeshFormat format = meshFormatFor(path);
    std::string bytes;
    try {
        requireFinite(mesh);
        bytes = format == MeshFormat::vtp ? vtpBytes(toPolyData(mesh)) : plyBytes(mesh);
        if (bytes.empty()) throw Error("the VTK writer produced no output");
    } catch (const Error& e) {
        throw Error(fmt::format("cannot write '{}': {}", path, e.what()));
    }
    writeFileAtomically(path, bytes, hooks);
}

void writeMesh(const std::string& path, const SurfaceSamples& samples, const AtomicWriteHooks& hooks) {
    writeMesh(path, buildSurfaceMesh(samples), hooks);
}

}  // namespace donut::reference
