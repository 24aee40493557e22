// STEP and IGES (cad/cad_file.h), judged apart from donut's reader: each file
// written is read back by OpenCASCADE's own readers here, its face's surface
// evaluated by OCCT (D0) against the independent NURBS reference
// (reference/nurbs_reference.h), a closed net's solid measured by BRepGProp
// against the reference's quadrature (reference::integrateNurbs, donut
// check's exact volume); donut's reader gives back the same net; other
// surfaces come in converted or raised exactly; the rest is refused in one line.
#include "cad/cad_file.h"
#include "cad/occt_surface.h"

#include "engine/base/atomic_file.h"
#include "engine/base/error.h"
#include "engine/io/net_file.h"
#include "engine/surface/net_presets.h"
#include "reference/nurbs_checks.h"
#include "reference/nurbs_reference.h"
#include "testing/sample_nets.h"
#include "tests/support/scratch_dir.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <tuple>

namespace donut {
namespace {

bool isStep(const std::string& path) { return path.ends_with(".step") || path.ends_with(".stp"); }

// OpenCASCADE's reading of a file, without donut's reader.
TopoDS_Shape occtRead(const std::string& path) {
    STEPControl_Reader step;
    IGESControl_Reader iges;
    XSControl_Reader& reader = isStep(path) ? static_cast<XSControl_Reader&>(step) : iges;
    REQUIRE(reader.ReadFile(path.c_str()) == IFSelect_RetDone);
    reader.TransferRoots();
    REQUIRE(reader.NbShapes() > 0);
    return reader.OneShape();
}

int countOf(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind) {
    TopTools_IndexedMapOfShape found;
    TopExp::MapShapes(shape, kind, found);
    return found.Extent();
}

void occtWrite(const TopoDS_Shape& shape, const std::string& path) {
    if (isStep(path)) {
        STEPControl_Writer writer;
        REQUIRE(writer.Transfer(shape, STEPControl_AsIs) == IFSelect_RetDone);
        REQUIRE(writer.Write(path.c_str()) == IFSelect_RetDone);
    } else {
        IGESControl_Writer writer("MM", 1);
        REQUIRE(writer.AddShape(shape));
        writer.ComputeModel();
        REQUIRE(writer.Write(path.c_str()));
    }
}

std::vector<double> sampleParameters(const std::vector<double>& t) {
    std::vector<double> s;
    for (std::size_t k = 0; k + 1 < t.size(); ++k)
        for (double f : {0.0, 0.3, 0.7}) s.push_back(t[k] + f * (t[k + 1] - t[k]));
    s.push_back(t.back());
    return s;
}

// The largest distance, over the extent, of the surface OCCT read from the
// reference's at the same parameters.
double surfaceDeviation(const Geom_Surface& surface, const ControlNet& net) {
    const reference::NurbsNet judge = reference::toNurbsNet(net);
    double worst = 0.0;
    for (double u : sampleParameters(breakpoints(net.uDirection(), net.rows())))
        for (double v : sampleParameters(breakpoints(net.vDirection(), net.cols()))) {
            const gp_Pnt p = surface.Value(u, v);
            const double e = glm::length(glm::dvec3(p.X(), p.Y(), p.Z()) - reference::evaluateNurbs(judge, u, v).position);
            if (!(e <= worst)) worst = e;
        }
    return worst / net.extent();
}

const std::vector<std::string> extensions = {".step", ".stp", ".iges", ".igs"};

TEST_CASE("cad files: OpenCASCADE reads every preset's STEP and IGES back as the net's surface, a closed net as a "
          "solid of the reference's volume") {
    const auto dir = test::scratchDir("cad_presets");
    for (const NetPreset& preset : netPresets())
        for (const std::string& extension : extensions) {
            const ControlNet net = preset.build();
            const std::string path = (dir / (std::string(preset.name) + extension)).string();
            INFO(path);
            const CadWritten written = writeCadFile(path, net, {1.0, "donut test"});
            const TopoDS_Shape shape = occtRead(path);
            CHECK(BRepCheck_Analyzer(shape).IsValid());
            REQUIRE(countOf(shape, TopAbs_FACE) == 1);
            TopTools_IndexedMapOfShape faces;
            TopExp::MapShapes(shape, TopAbs_FACE, faces);
            const Handle(Geom_Surface) surface = BRep_Tool::Surface(TopoDS::Face(faces(1)));
            CHECK(!Handle(Geom_BSplineSurface)::DownCast(surface).IsNull());
            CHECK(surfaceDeviation(*surface, net) <= 1e-9);
            const bool closed =
                net.uDirection().closure == Closure::periodic && net.vDirection().closure == Closure::periodic;
            CHECK(written.solid == closed);
            CHECK(countOf(shape, TopAbs_SOLID) == (closed ? 1 : 0));
            CHECK(countOf(shape, TopAbs_SHELL) == 1);
            if (!closed) continue;
            const double expected = reference::integrateNurbs(net).volume;
            GProp_GProps props;
            BRepGProp::VolumeProperties(shape, props, 1e-9);
            CHECK(std::abs(props.Mass() - expected) <= 1e-6 * expected);
            CHECK(std::abs(written.volume - expected) <= 1e-6 * expected);
        }
}

// The same net: size, closures and points and weights exactly (they are
// float in a net, double in the file), breakpoints within 1e-12.
bool sameNet(const ControlNet& a, const ControlNet& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols() || a.points() != b.points() || a.weights() != b.weights())
        return false;
    for (const auto& [da, db, n] : {std::tuple{a.uDirection(), b.uDirection(), a.rows()},
                                    std::tuple{a.vDirection(), b.vDirection(), a.cols()}}) {
        if (da.closure != db.closure) return false;
        const auto ta = breakpoints(da, n), tb = breakpoints(db, n);
        for (std::size_t k = 0; k < ta.size(); ++k)
            if (!(std::abs(ta[k] - tb[k]) <= 1e-12 * std::max(1.0, std::abs(ta[k])))) return false;
    }
    return true;
}

// `back` is `net` the other way along u (what a closed net facing in comes
// back as: its solid faces out, so the face is reversed): the same points
// at u mirrored in the domain, within 1e-9 of the extent.
bool mirroredInU(const ControlNet& back, const ControlNet& net) {
    const auto t = breakpoints(net.uDirection(), net.rows()), tb = breakpoints(back.uDirection(), back.rows());
    if (std::abs(t.front() - tb.front()) > 1e-12 || std::abs(t.back() - tb.back()) > 1e-12) return false;
    const reference::NurbsNet a = reference::toNurbsNet(net), b = reference::toNurbsNet(back);
    for (double u : sampleParameters(t))
        for (double v : sampleParameters(breakpoints(net.vDirection(), net.cols())))
            if (glm::length(reference::evaluateNurbs(a, u, v).position -
                            reference::evaluateNurbs(b, t.front() + t.back() - u, v).position) > 1e-9 * net.extent())
                return false;
    return true;
}

TEST_CASE("cad files: a round trip through STEP and IGES gives the same net") {
    const auto dir = test::scratchDir("cad_round_trip");
    std::vector<ControlNet> nets;
    for (const NetPreset& preset : netPresets()) nets.push_back(preset.build());
    for (const NurbsKind kind : allNurbsKinds())
        for (unsigned seed = 1; seed <= 3; ++seed) nets.push_back(randomNurbsNet(kind, seed));
    int same = 0, mirrored = 0;
    for (std::size_t index = 0; index < nets.size(); ++index) {
        const ControlNet& net = nets[index];
        const bool closed =
            net.uDirection().closure == Closure::periodic && net.vDirection().closure == Closure::periodic;
        for (const std::string& extension : extensions) {
            const std::string path = (dir / fmt::format("net{}{}", index, extension)).string();
            INFO(path << (closed ? " (closed)" : " (open)"));
            writeCadFile(path, net);
            const ControlNet back = readCadFile(path);
            if (index < netPresets().size()) CHECK(back == net);  // every preset exactly, as it faces out
            const bool isSame = sameNet(back, net), isMirrored = !isSame && closed && mirroredInU(back, net);
            CHECK((isSame || isMirrored));
            same += isSame, mirrored += isMirrored;
        }
    }
    INFO(same << " the same, " << mirrored << " mirrored");
    CHECK(same > 3 * mirrored);  // the tangled random nets face either way
}

TEST_CASE("cad files: --scale is millimetres per net unit, the solid's volume the cube of it") {
    const auto dir = test::scratchDir("cad_scale");
    const ControlNet net = ControlNet::defaultDonut();
    const std::string path = (dir / "donut.step").string();
    const CadWritten written = writeCadFile(path, net, {2.5, "donut test"});
    const double expected = reference::integrateNurbs(net).volume * 2.5 * 2.5 * 2.5;
    CHECK(std::abs(written.volume - expected) <= 1e-6 * expected);
    const ControlNet back = readCadFile(path);
    for (int i = 0; i < net.pointCount(); ++i) CHECK(back.point(i) == net.point(i) * 2.5f);
}

// A single Bezier patch of degree (du, dv) on integer poles times 9, so the
// exactly elevated poles (thirds of thirds) are integers too (float holds them).
Handle(Geom_BSplineSurface) lowDegreePatch(int du, int dv) {
    TColgp_Array2OfPnt poles(1, du + 1, 1, dv + 1);
    for (int i = 1; i <= du + 1; ++i)
        for (int j = 1; j <= dv + 1; ++j)
            poles.SetValue(i, j, gp_Pnt(9.0 * i, 9.0 * j, 9.0 * double((i * j) % 3)));
    TColStd_Array1OfReal knots(1, 2);
    knots.SetValue(1, 0.0);
    knots.SetValue(2, 1.0);
    TColStd_Array1OfInteger um(1, 2), vm(1, 2);
    um.Init(du + 1);
    vm.Init(dv + 1);
    return new Geom_BSplineSurface(poles, knots, knots, um, vm, du, dv);
}

TEST_CASE("cad files: lower degrees are raised exactly, the surface unchanged") {
    const auto dir = test::scratchDir("cad_degree");
    for (const auto& [du, dv] : {std::pair{1, 1}, {2, 2}, {1, 3}, {2, 3}}) {
        const Handle(Geom_BSplineSurface) surface = lowDegreePatch(du, dv);
        const std::string path = (dir / fmt::format("patch{}{}.step", du, dv)).string();
        occtWrite(BRepBuilderAPI_MakeFace(surface, 1e-7).Face(), path);
        const ControlNet net = readCadFile(path);
        INFO(path);
        CHECK(net.rows() == 4);
        CHECK(net.cols() == 4);
        CHECK(surfaceDeviation(*surface, net) <= 1e-12);
    }
}

TEST_CASE("cad files: analytic faces (OCCT's torus, a cylinder's side) come in as B-splines on that surface") {
    const auto dir = test::scratchDir("cad_analytic");
    const std::string torusPath = (dir / "torus.step").string();
    occtWrite(BRepPrimAPI_MakeTorus(10.0, 3.0).Shape(), torusPath);
    const ControlNet torus = readCadFile(torusPath);
    const reference::NurbsNet judge = reference::toNurbsNet(torus);
    double worst = 0.0;
    const auto tu = breakpoints(torus.uDirection(), torus.rows()), tv = breakpoints(torus.vDirection(), torus.cols());
    for (double u : sampleParameters(tu))
        for (double v : sampleParameters(tv))
            worst = std::max(worst, reference::torusDistance(reference::evaluateNurbs(judge, u, v).position, 10.0, 3.0));
    CHECK(worst <= 1e-6 * torus.extent());  // the poles and weights in float

    BRepPrimAPI_MakeCylinder cylinder(2.0, 5.0);
    const std::string cylinderPath = (dir / "cylinder.igs").string();
    occtWrite(cylinder.Face(), cylinderPath);  // the side alone: a net is one face
    const ControlNet side = readCadFile(cylinderPath);
    const reference::NurbsNet sideJudge = reference::toNurbsNet(side);
    worst = 0.0;
    double lowest = 1e9, highest = -1e9;
    for (double u : sampleParameters(breakpoints(side.uDirection(), side.rows())))
        for (double v : sampleParameters(breakpoints(side.vDirection(), side.cols()))) {
            const glm::dvec3 p = reference::evaluateNurbs(sideJudge, u, v).position;
            worst = std::max(worst, std::abs(std::hypot(p.x, p.y) - 2.0));
            lowest = std::min(lowest, p.z), highest = std::max(highest, p.z);
        }
    CHECK(worst <= 1e-6 * side.extent());
    CHECK(lowest == Approx(0.0).margin(1e-6));
    CHECK(highest == Approx(5.0).epsilon(1e-6));
}

TEST_CASE("cad files: refused in one line naming the file and why") {
    const auto dir = test::scratchDir("cad_refused");
    const auto path = [&](const std::string& name) { return (dir / name).string(); };
    occtWrite(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape(), path("box.step"));
    CHECK_THROWS_WITH(readCadFile(path("box.step")),
                      fmt::format("'{}': the file holds 6 faces: donut reads one (a net is one surface; export the "
                                  "face you want alone)",
                                  path("box.step")));
    const Handle(Geom_BSplineSurface) patch = lowDegreePatch(3, 3);
    occtWrite(BRepBuilderAPI_MakeFace(patch, 0.0, 0.5, 0.0, 1.0, 1e-7).Face(), path("trimmed.step"));
    CHECK_THROWS_WITH(readCadFile(path("trimmed.step")),
                      Catch::StartsWith(fmt::format("'{}': the face is trimmed (u 0 .. 0.5, v 0 .. 1", path("trimmed.step"))));
    occtWrite(BRepBuilderAPI_MakeFace(lowDegreePatch(4, 3), 1e-7).Face(), path("quartic.igs"));
    CHECK_THROWS_WITH(readCadFile(path("quartic.igs")),
                      Catch::StartsWith(fmt::format("'{}': face 1: a B-spline surface of degree 4 x 3: donut holds "
                                                    "degree 3",
                                                    path("quartic.igs"))));
    writeFileAtomically(path("junk.step"), "ISO-10303-21;\nnot really\n");
    CHECK_THROWS_WITH(readCadFile(path("junk.step")), fmt::format("'{}': not a STEP file OpenCASCADE can read", path("junk.step")));
    CHECK_THROWS_WITH(readCadFile(path("missing.igs")), Catch::StartsWith(fmt::format("cannot read '{}'", path("missing.igs"))));
    CHECK_THROWS_WITH(writeCadFile(path("donut.3mf"), ControlNet::defaultDonut()),
                      Catch::Contains("not a CAD file name"));
    CHECK_FALSE(std::filesystem::exists(path("donut.3mf")));
}

TEST_CASE("cad files: loadNet hands STEP and IGES to the installed reader (the app installs readCadFile)") {
    const auto dir = test::scratchDir("cad_load_net");
    const std::string path = (dir / "Torus.STEP").string();
    writeCadFile(path, exactTorus(4.0, 2.0));
    installCadNetReader(&readCadFile);
    CHECK(loadNet(path) == exactTorus(4.0, 2.0));
    installCadNetReader(nullptr);
    CHECK_THROWS_WITH(loadNet(path), Catch::Contains("STEP and IGES need OpenCASCADE"));
}

}  // namespace
}  // namespace donut
