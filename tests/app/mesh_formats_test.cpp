// The registry of export formats (app/mesh_writers.h): each row's writer does
// what the row says (it refuses non-finite numbers, a streamed one reports its
// progress), the CLI's lists come from it, and docs/formats.md's table agrees
// with it.
#include "app/mesh_writers.h"

#include "engine/base/atomic_file.h"
#include "engine/base/error.h"
#include "engine/mesh/surface_mesh.h"
#include "engine/mesh/texture_seam.h"
#include "engine/surface/control_net.h"
#include "engine/surface/cpu_evaluator.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

using namespace donut;
using namespace donut::app;

namespace {

struct Exportable {
    SurfaceMesh mesh;
    MeshLook look;
};

// The default donut at level `level`, as `donut export` prepares it for `format`.
Exportable exportable(const MeshFormat& format, int level) {
    CpuEvaluator evaluator;
    evaluator.evaluate(ControlNet::defaultDonut(), level);
    Exportable e{buildSurfaceMesh(evaluator.samples(), format.tangents ? MeshTangents::kept : MeshTangents::dropped), {}};
    if (format.carriesLook(true)) e.look.texCoords = gridTexCoords(evaluator.samples().grid);
    return e;
}

std::size_t filesIn(const std::filesystem::path& dir) {
    return std::size_t(std::distance(std::filesystem::directory_iterator(dir), {}));
}

std::string cell(const std::vector<std::string>& cells, std::size_t i) { return i < cells.size() ? cells[i] : ""; }

// A markdown table row's cells, trimmed: "| a | b |" -> {"a", "b"}.
std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line.substr(1));
    for (std::string c; std::getline(in, c, '|');) {
        const auto first = c.find_first_not_of(' '), last = c.find_last_not_of(' ');
        out.push_back(first == std::string::npos ? "" : c.substr(first, last - first + 1));
    }
    return out;
}

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

TEST_CASE("mesh formats: every format refuses a mesh holding a number that is not finite, and writes nothing",
          "[export][formats]") {
    const auto dir = test::scratchDir("mesh_formats_non_finite");
    for (const MeshFormat& format : meshFormats()) {
        if (!format.inThisBuild() || format.exact) continue;  // STEP, IGES write the net: tests/cad
        for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
            Exportable e = exportable(format, 5);
            e.mesh.positions[7].z = bad;
            const std::string path = (dir / fmt::format("donut{}", format.extension)).string();
            INFO(path << " " << bad);
            CHECK_THROWS_WITH(writeMeshFile(path, e.mesh, e.look),
                              Catch::StartsWith(fmt::format("cannot write '{}': the mesh holds a number that is not "
                                                            "finite (vertex 7: position (",
                                                            path)) &&
                                  Catch::EndsWith("refused, nothing written"));
            CHECK(filesIn(dir) == 0);
        }
    }
}

TEST_CASE("mesh formats: every streamed format reports its progress up to the whole file", "[export][formats]") {
    const auto dir = test::scratchDir("mesh_formats_progress");
    for (const MeshFormat& format : meshFormats()) {
        if (!format.inThisBuild() || format.exact) continue;
        const Exportable e = exportable(format, 9);
        const std::string path = (dir / fmt::format("donut{}", format.extension)).string();
        std::vector<double> progress;
        const WrittenMesh written = writeMeshFile(path, e.mesh, e.look, [&](double done) { progress.push_back(done); });
        INFO(path);
        REQUIRE(!written.files.empty());
        CHECK(written.files.front() == path);
        CHECK(std::filesystem::file_size(path) > 0);
        if (!format.streams) continue;
        REQUIRE(!progress.empty());
        CHECK(std::is_sorted(progress.begin(), progress.end()));
        CHECK(progress.front() >= 0.0);
        CHECK(progress.back() == 1.0);
    }
}

TEST_CASE("mesh formats: found by extension in any case, an unknown one refused naming this build's formats",
          "[export][formats]") {
    std::map<std::string_view, int> seen;
    for (const MeshFormat& format : meshFormats()) {
        ++seen[format.extension];
        CHECK(format.inThisBuild() == (format.exact ? DONUT_WITH_OCCT : !format.needsVtk || DONUT_WITH_REFERENCE));
        CHECK((format.write == nullptr || format.writeNet == nullptr));  // a mesh or the net, not both
    }
    for (const auto& [extension, count] : seen) CHECK(count == 1);
    REQUIRE(findMeshFormat("dir.d/Donut.PLY") != nullptr);
    CHECK(findMeshFormat("dir.d/Donut.PLY")->extension == ".ply");
    CHECK(findMeshFormat("donut.glb")->tangents);
    CHECK_FALSE(findMeshFormat("donut.obj")->tangents);
    CHECK(findMeshFormat("donut.ply.3mf") == nullptr);
    CHECK(findMeshFormat("donut") == nullptr);

    const std::string built = std::string(".obj, .ply, .stl, .glb, .gltf") + (DONUT_WITH_REFERENCE ? ", .vtp" : "") +
                              (DONUT_WITH_OCCT ? ", .step, .stp, .iges, .igs" : "");
    CHECK(supportedMeshExtensions() == built);
    CHECK_THROWS_WITH(checkMeshFormat("x.3mf"), fmt::format("'x.3mf': unknown mesh format '.3mf' (this build writes {})", built));
    CHECK_THROWS_WITH(meshFormatOf("x"), fmt::format("'x': unknown mesh format '(no extension)' (this build writes {})", built));
    CHECK(meshFormatsHelp() ==
          ".obj (+ .mtl and PNGs), .ply (binary), .stl (binary), .glb, .gltf (+ .bin and PNG) (plus .vtp with VTK) "
          "(plus .step (the exact surface, AP214), .stp, .iges (the exact surface), .igs with OpenCASCADE)");
    if (!DONUT_WITH_OCCT)
        CHECK_THROWS_WITH(checkMeshFormat("x.STEP"),
                          "cannot write 'x.STEP': STEP and IGES need OpenCASCADE, which this build of donut lacks "
                          "(install libocct-data-exchange-dev libocct-modeling-algorithms-dev, as scripts/setup does, "
                          "and build with DONUT_WITH_OCCT=ON)");
    CHECK(meshFormatHasLook("a.obj", true));
    CHECK_FALSE(meshFormatHasLook("a.obj", false));
    CHECK(meshFormatHasLook("a.GLTF", false));
    CHECK_FALSE(meshFormatHasLook("a.ply", true));
}

TEST_CASE("mesh formats: docs/formats.md's table has one row per format, saying what the registry says",
          "[export][formats]") {
    const std::string docs = readFile(test::sourcePath("docs/formats.md").string());
    // | extension | files | t_u, t_v | texture coordinates, material | streamed | carries | for |
    REQUIRE(docs.find("| extension | files | t_u, t_v | texture coordinates, material | streamed |") != std::string::npos);
    std::map<std::string, int> rows;
    std::istringstream lines(docs);
    for (std::string line; std::getline(lines, line);) {
        if (!startsWith(line, "| `.")) continue;
        const auto c = cells(line);
        INFO(line);
        std::string name = cell(c, 0);
        name.erase(std::remove(name.begin(), name.end(), '`'), name.end());
        const bool plainObj = name == ".obj --no-material";
        const std::string extension = plainObj ? ".obj" : name;
        const auto row = std::find_if(meshFormats().begin(), meshFormats().end(),
                                      [&](const MeshFormat& f) { return f.extension == extension; });
        REQUIRE(row != meshFormats().end());  // the docs name a format the registry lacks
        if (!plainObj) ++rows[extension];
        CHECK(startsWith(cell(c, 2), row->tangents ? "yes" : "no"));
        const std::string look = plainObj || row->look == MeshLookUse::none ? "no"
                                 : row->look == MeshLookUse::always      ? "yes"
                                                                         : "yes, unless `--no-material`";
        CHECK(cell(c, 3) == look);
        CHECK(startsWith(cell(c, 4), row->streams ? "yes" : "no"));
        CHECK((line.find("builds with VTK") != std::string::npos) == row->needsVtk);
        CHECK((line.find("builds with OpenCASCADE") != std::string::npos) == row->exact);
    }
    for (const MeshFormat& format : meshFormats()) {
        INFO(format.extension);
        CHECK(rows[std::string(format.extension)] == 1);
    }
}
