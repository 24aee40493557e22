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

// vtkPLYWriter (VTK 9.1) writes neither normals nor other point data: the
// PLY is the engine's (writePly), the bytes the editor's export streams.
std::string plyBytes(const SurfaceMesh& mesh) {
    std::string out;
    writePly(mesh, [&out](std::string_view piece) { out += piece; });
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
