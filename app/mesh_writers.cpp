#include "app/mesh_writers.h"

#include "app/version.h"
#include "engine/base/atomic_file.h"
#include "engine/base/error.h"
#include "engine/io/gltf_writer.h"
#include "engine/io/mtl_writer.h"
#include "engine/io/obj_writer.h"
#include "engine/io/ply_writer.h"
#include "engine/io/stl_writer.h"
#include "engine/mesh/texture_seam.h"
#include "engine/scene/pbr_material.h"

#include <fmt/format.h>

#if DONUT_WITH_REFERENCE
#include "reference/vtk_export.h"
#endif
#if DONUT_WITH_OCCT
#include "cad/cad_file.h"
#endif
#include "engine/io/net_file.h"

#include <algorithm>
#include <array>
#include <filesystem>

namespace donut::app {

namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// A file beside `path`: its stem and `suffix`, e.g. donut.gltf -> donut.bin.
std::string beside(const std::string& path, const std::string& suffix) {
    return (fs::path(path).parent_path() / (fs::path(path).stem().string() + suffix)).string();
}
std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

FileToStream bytesFile(const std::string& path, const std::string& bytes) {
    return {path, [&bytes](const ByteSink& write) { write(bytes); }};
}

// ---- The writers of the rows below ----

// Streamed: the file never exists as a whole in memory.
void writeStreamedObj(const MeshToWrite& in, WrittenMesh&) {
    streamFileAtomically(in.path, [&](const ByteSink& write) { writeObj(in.mesh, write, in.onProgress); });
}

void writeTexturedObj(const MeshToWrite& in, WrittenMesh& written) {
    const std::string mtl = beside(in.path, ".mtl"), bump = beside(in.path, "_bump.png"),
                      normal = beside(in.path, "_normal.png");
    const std::string material = "donut_gold";
    const MeshLook& look = in.look;
    const bool maps = !look.normalMapPng.empty() && !look.bumpPng.empty();
    const std::string mtlText = formatMtl(look.material, material,
                                          maps ? MtlMaps{fileName(bump), fileName(normal), look.bumpStrength} : MtlMaps{});
    const ObjTextures textures{in.seam, fileName(mtl), material};
    std::vector<FileToStream> files = {
        {in.path, [&](const ByteSink& write) { writeObj(in.mesh, write, in.onProgress, textures); }},
        bytesFile(mtl, mtlText)};
    if (maps) {
        files.push_back(bytesFile(bump, look.bumpPng));
        files.push_back(bytesFile(normal, look.normalMapPng));
    }
    streamFilesAtomically(files);
    for (const auto& f : files) written.files.push_back(f.path);
    written.repeatsTexCoordsOnly = true;
}

// OBJ: with its .mtl and maps unless --no-material.
void writeObjFiles(const MeshToWrite& in, WrittenMesh& written) {
    if (in.seam) writeTexturedObj(in, written);
    else writeStreamedObj(in, written);
}

void writePlyFile(const MeshToWrite& in, WrittenMesh&) {
    streamFileAtomically(in.path, [&](const ByteSink& write) { writePly(in.mesh, write, in.onProgress); });
}

void writeStlFile(const MeshToWrite& in, WrittenMesh&) {
    streamFileAtomically(in.path, [&](const ByteSink& write) {
        writeStl(in.mesh, in.look.stlMillimetresPerUnit, write, in.onProgress);
    });
}

GltfScene gltfScene(const MeshToWrite& in) {
    return {in.mesh,           *in.seam,      pbrFromPhong(in.look.material), in.look.normalMapPng,
            "donut " + versionString(), in.look.camera, in.look.wrap,        !in.look.closed};
}

void writeGlbFile(const MeshToWrite& in, WrittenMesh& written) {
    const GltfScene scene = gltfScene(in);
    streamFilesAtomically({{in.path, [&](const ByteSink& write) { writeGlb(scene, write, in.onProgress); }}});
    written.vertices = in.seam->vertexCount();
}

void writeGltfFiles(const MeshToWrite& in, WrittenMesh& written) {
    const GltfScene scene = gltfScene(in);
    const std::string bin = beside(in.path, ".bin"), png = beside(in.path, "_normal.png");
    const bool map = !in.look.normalMapPng.empty();
    const std::string json = gltfJson(scene, fileName(bin), map ? fileName(png) : "");
    std::vector<FileToStream> files = {
        bytesFile(in.path, json),
        {bin, [&](const ByteSink& write) { writeGltfBuffer(scene, write, in.onProgress); }}};
    if (map) files.push_back(bytesFile(png, in.look.normalMapPng));
    streamFilesAtomically(files);
    for (const auto& f : files) written.files.push_back(f.path);
    written.vertices = in.seam->vertexCount();
}

#if DONUT_WITH_REFERENCE
// VTK's XML writer makes the whole file in memory (reference/vtk_export.h).
void writeVtpFile(const MeshToWrite& in, WrittenMesh&) { reference::writeMesh(in.path, in.mesh); }
constexpr auto vtpWriter = &writeVtpFile;
#else
constexpr void (*vtpWriter)(const MeshToWrite&, WrittenMesh&) = nullptr;
#endif

#if DONUT_WITH_OCCT
// The exact surface through OpenCASCADE (cad/cad_file.h): STEP or IGES by the extension.
std::string writeCadNet(const NetToWrite& in) {
    const CadWritten w = writeCadFile(in.path, in.net, {in.millimetresPerUnit, "donut " + versionString()});
    const std::string face = fmt::format("one B-spline face of {} x {} poles", w.uPoles, w.vPoles);
    if (!w.solid) return face + " in an open shell";
    return fmt::format("{} in a closed shell and a solid of volume {:.10g} mm^3", face, w.volume);
}
constexpr auto cadWriter = &writeCadNet;
#else
constexpr std::string (*cadWriter)(const NetToWrite&) = nullptr;
#endif

using Look = MeshLookUse;

// ---- The registry: one row per format (docs/formats.md's table agrees; a test checks) ----
//  extension, note for --out's help, tangents, look, bumpFile, scale, streams, needsVtk, curvature, writer,
//  exact, net writer
constexpr std::array formats = {
    MeshFormat{".obj", "+ .mtl and PNGs", false, Look::unlessNoMaterial, true, false, true, false, false, &writeObjFiles, false, nullptr},
    MeshFormat{".ply", "binary", true, Look::none, false, false, true, false, true, &writePlyFile, false, nullptr},
    MeshFormat{".stl", "binary", false, Look::none, false, true, true, false, false, &writeStlFile, false, nullptr},
    MeshFormat{".glb", "", true, Look::always, false, false, true, false, false, &writeGlbFile, false, nullptr},
    MeshFormat{".gltf", "+ .bin and PNG", true, Look::always, false, false, true, false, false, &writeGltfFiles, false, nullptr},
    MeshFormat{".vtp", "", true, Look::none, false, false, false, true, true, vtpWriter, false, nullptr},
    MeshFormat{".step", "the exact surface, AP214", false, Look::none, false, true, false, false, false, nullptr, true, cadWriter},
    MeshFormat{".stp", "", false, Look::none, false, true, false, false, false, nullptr, true, cadWriter},
    MeshFormat{".iges", "the exact surface", false, Look::none, false, true, false, false, false, nullptr, true, cadWriter},
    MeshFormat{".igs", "", false, Look::none, false, true, false, false, false, nullptr, true, cadWriter},
};

std::string joined(const std::vector<std::string>& parts) {
    std::string text;
    for (const auto& part : parts) text += (text.empty() ? "" : ", ") + part;
    return text;
}

}  // namespace

std::span<const MeshFormat> meshFormats() { return formats; }

const MeshFormat* findMeshFormat(const std::string& path) {
    const std::string ext = lowerExtension(path);
    for (const MeshFormat& format : formats)
        if (format.extension == ext && format.inThisBuild()) return &format;
    return nullptr;
}

const MeshFormat& meshFormatOf(const std::string& path) {
    if (const MeshFormat* format = findMeshFormat(path)) return *format;
    const std::string ext = lowerExtension(path);
    for (const MeshFormat& format : formats)
        if (format.extension == ext && format.exact) throw Error(cadMissingMessage(fmt::format("cannot write '{}'", path)));
    throw Error(fmt::format("'{}': unknown mesh format '{}' (this build writes {})", path,
                            ext.empty() ? std::string("(no extension)") : ext, supportedMeshExtensions()));
}

void checkMeshFormat(const std::string& path) { meshFormatOf(path); }

std::string supportedMeshExtensions() {
    std::vector<std::string> extensions;
    for (const MeshFormat& format : formats)
        if (format.inThisBuild()) extensions.emplace_back(format.extension);
    return joined(extensions);
}

std::string meshFormatsHelp() {
    std::vector<std::string> everywhere, withVtk, withOcct;
    for (const MeshFormat& format : formats) {
        std::string entry(format.extension);
        if (!format.note.empty()) entry += fmt::format(" ({})", format.note);
        (format.exact ? withOcct : format.needsVtk ? withVtk : everywhere).push_back(entry);
    }
    std::string text = joined(everywhere);
    if (!withVtk.empty()) text += fmt::format(" (plus {} with VTK)", joined(withVtk));
    if (!withOcct.empty()) text += fmt::format(" (plus {} with OpenCASCADE)", joined(withOcct));
    return text;
}

bool meshFormatStoresTangents(const std::string& path) {
    const MeshFormat* format = findMeshFormat(path);
    return format && format->tangents;
}

bool meshFormatHasLook(const std::string& path, bool objMaterial) {
    const MeshFormat* format = findMeshFormat(path);
    return format && format->carriesLook(objMaterial);
}

std::string writeNetFile(const std::string& path, const ControlNet& net, double millimetresPerUnit) {
    const MeshFormat& format = meshFormatOf(path);
    if (!format.writeNet) throw Error(fmt::format("'{}': a mesh format, not one of the exact surface", path));
    return format.writeNet({path, net, millimetresPerUnit});
}

WrittenMesh writeMeshFile(const std::string& path, const SurfaceMesh& mesh, const MeshLook& look,
                          const std::function<void(double)>& onProgress) {
    const MeshFormat& format = meshFormatOf(path);
    if (!format.write) throw Error(fmt::format("'{}': the exact surface, not a mesh: write the net (writeNetFile)", path));
    WrittenMesh written;
    written.vertices = mesh.positions.size();
    try {
        requireFinite(mesh);
    } catch (const Error& e) {
        throw Error(fmt::format("cannot write '{}': {}", path, e.what()));
    }
    std::optional<TextureSeam> seam;
    if (format.carriesLook(look.objMaterial)) {
        if (look.texCoords.size() != mesh.positions.size())
            throw Error(fmt::format("cannot write '{}': {} texture coordinates for {} vertices", path,
                                    look.texCoords.size(), mesh.positions.size()));
        seam = splitTextureSeam(mesh, look.texCoords, look.wrap);
        written.seamRepeats = seam->repeats();
    }
    format.write({path, mesh, look, seam ? &*seam : nullptr, onProgress}, written);
    if (written.files.empty()) written.files = {path};
    return written;
}

}  // namespace donut::app
