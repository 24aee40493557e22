// STEP and IGES through OpenCASCADE: the shape of a net (one B-spline face,
// a shell, a solid where closed) and back. The translators' headers are
// heavy, so they live in this one file.
#include "cad/cad_file.h"

#include "cad/occt_surface.h"
#include "engine/base/atomic_file.h"
#include "engine/base/error.h"

#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <IGESData_IGESWriter.hxx>
#include <IGESSelect_WorkLibrary.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Precision.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <StepData_Protocol.hxx>
#include <StepData_StepModel.hxx>
#include <StepData_StepWriter.hxx>
#include <XSControl_WorkSession.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace donut {

namespace {

namespace fs = std::filesystem;

enum class CadKind { step, iges };

CadKind cadKindOf(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".step" || ext == ".stp") return CadKind::step;
    if (ext == ".iges" || ext == ".igs") return CadKind::iges;
    throw Error(fmt::format("'{}': not a CAD file name (.step, .stp, .iges, .igs)", path));
}

const char* kindName(CadKind kind) { return kind == CadKind::step ? "STEP" : "IGES"; }

// OCCT reports on stdout through its default messenger; donut's commands
// speak through their Logger and messages, so the printers go, once.
void quietOcct() {
    static const bool quiet = [] {
        Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
        return true;
    }();
    (void)quiet;
}

// ---- Writing ----

struct NetShape {
    TopoDS_Shape shape;
    bool solid = false;
    double volume = 0.0;
};

// One face on the whole surface (a periodic direction gets a seam edge); a
// closed net's shell is closed and bounds a solid, oriented outwards.
NetShape netShape(const ControlNet& net, double scale) {
    Handle(Geom_BSplineSurface) surface = toOcctSurface(net);
    if (scale != 1.0) surface->Scale(gp::Origin(), scale);
    BRepBuilderAPI_MakeFace face(surface, Precision::Confusion());
    if (!face.IsDone()) throw Error("OpenCASCADE made no face of the surface (BRepBuilderAPI_MakeFace)");
    BRep_Builder builder;
    TopoDS_Shell shell;
    builder.MakeShell(shell);
    builder.Add(shell, face.Face());
    const bool closed =
        net.uDirection().closure == Closure::periodic && net.vDirection().closure == Closure::periodic;
    shell.Closed(closed && BRep_Tool::IsClosed(shell));
    NetShape result{shell, false, 0.0};
    if (closed) {
        TopoDS_Solid solid = BRepBuilderAPI_MakeSolid(shell).Solid();
        BRepLib::OrientClosedSolid(solid);
        GProp_GProps props;
        BRepGProp::VolumeProperties(solid, props, 1e-9);  // adaptive, per knot span: 1e-9 relative
        result = {solid, true, props.Mass()};
    }
    if (!BRepCheck_Analyzer(result.shape).IsValid())
        throw Error("OpenCASCADE finds the shape of the net invalid (BRepCheck_Analyzer)");
    return result;
}

// Reals with 17 significant digits, so every double (a knot) and float (a
// point, a weight) reads back as itself; the writers' defaults keep 10 (IGES)
// or 12 decimals (STEP).
void exactReals(Interface_FloatWriter& writer) {
    writer.SetFormat("%.16E");  // resets the zero suppression, which drops an exponent of E-01
}

std::string stepBytes(const TopoDS_Shape& shape, const std::string& path, const CadWriteOptions& options) {
    STEPControl_Writer writer;
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    Interface_Static::SetCVal("write.step.unit", "MM");
    if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
        throw Error("OpenCASCADE's STEP writer did not take the shape");
    APIHeaderSection_MakeHeader header(writer.Model());
    header.SetName(new TCollection_HAsciiString(fs::path(path).filename().string().c_str()));
    header.SetOriginatingSystem(new TCollection_HAsciiString(options.originatingSystem.c_str()));
    header.SetDescriptionValue(1, new TCollection_HAsciiString("donut: the exact surface of a bicubic NURBS net"));
    // What STEPControl_Writer::Write does (StepSelect_WorkLibrary), to a stream and with exact reals.
    StepData_StepWriter stepWriter(writer.Model());
    exactReals(stepWriter.FloatWriter());
    stepWriter.SendModel(Handle(StepData_Protocol)::DownCast(writer.WS()->Protocol()));
    std::ostringstream out;
    if (!stepWriter.Print(out)) throw Error("OpenCASCADE's STEP writer failed");
    return out.str();
}

std::string igesBytes(const TopoDS_Shape& shape, const std::string& path, const CadWriteOptions& options) {
    IGESControl_Controller::Init();
    IGESControl_Writer writer("MM", 1);  // 1: BRep mode (faces, shells, solids), not bare surfaces
    if (!writer.AddShape(shape)) throw Error("OpenCASCADE's IGES writer did not take the shape");
    writer.ComputeModel();
    IGESData_GlobalSection global = writer.Model()->GlobalSection();
    global.SetFileName(new TCollection_HAsciiString(fs::path(path).filename().string().c_str()));
    global.SetSystemId(new TCollection_HAsciiString(options.originatingSystem.c_str()));
    writer.Model()->SetGlobalSection(global);
    // What IGESControl_Writer::Write does, with exact reals.
    IGESData_IGESWriter igesWriter(writer.Model());
    exactReals(igesWriter.FloatWriter());
    igesWriter.SendModel(IGESSelect_WorkLibrary::DefineProtocol());
    std::ostringstream out;
    if (!igesWriter.Print(out)) throw Error("OpenCASCADE's IGES writer failed");
    return out.str();
}

// ---- Reading ----

TopoDS_Shape readShape(const std::string& path, CadKind kind) {
    readFile(path);  // its message for a file that is missing or unreadable
    STEPControl_Reader step;
    IGESControl_Reader iges;
    XSControl_Reader& reader = kind == CadKind::step ? static_cast<XSControl_Reader&>(step) : iges;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        throw Error(fmt::format("not {} file OpenCASCADE can read", kind == CadKind::step ? "a STEP" : "an IGES"));
    reader.TransferRoots();
    if (reader.NbShapes() == 0)
        throw Error(fmt::format("OpenCASCADE finds no shape in it (an empty {0} file, or not {0})", kindName(kind)));
    return reader.OneShape();
}

// The face must be its surface's whole domain: a net has no trimming curves.
void checkUntrimmed(const TopoDS_Face& face, const Geom_BSplineSurface& surface) {
    double u0, u1, v0, v1, su0, su1, sv0, sv1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    surface.Bounds(su0, su1, sv0, sv1);
    const double tolerance = 1e-9 * std::max({1.0, su1 - su0, sv1 - sv0});
    if (std::abs(u0 - su0) > tolerance || std::abs(u1 - su1) > tolerance || std::abs(v0 - sv0) > tolerance ||
        std::abs(v1 - sv1) > tolerance)
        throw Error(fmt::format("the face is trimmed (u {:g} .. {:g}, v {:g} .. {:g} of its surface's {:g} .. {:g}, "
                                "{:g} .. {:g}): donut reads whole surfaces, as a net has no trimming curves",
                                u0, u1, v0, v1, su0, su1, sv0, sv1));
    TopTools_IndexedMapOfShape wires;
    TopExp::MapShapes(face, TopAbs_WIRE, wires);
    if (wires.Extent() != 1)
        throw Error(fmt::format("the face has {} boundary loops (holes): donut reads whole surfaces, as a net has "
                                "no trimming curves",
                                wires.Extent()));
}

// The face's surface as a bicubic B-spline facing as the face does (an
// analytic one converted by OCCT, a lower degree raised exactly).
Handle(Geom_BSplineSurface) cubicSurfaceOf(const TopoDS_Face& given, const std::string& where) {
    TopoDS_Face face = given;
    Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
    if (auto trimmed = Handle(Geom_RectangularTrimmedSurface)::DownCast(surface)) surface = trimmed->BasisSurface();
    Handle(Geom_BSplineSurface) bspline = Handle(Geom_BSplineSurface)::DownCast(surface);
    if (bspline.IsNull()) {
        const std::string type = surface->DynamicType()->Name();
        BRepBuilderAPI_NurbsConvert convert(face);
        if (convert.IsDone()) face = TopoDS::Face(convert.Shape());
        bspline = Handle(Geom_BSplineSurface)::DownCast(BRep_Tool::Surface(face));
        if (bspline.IsNull())
            throw Error(fmt::format("{}: a {} that OpenCASCADE does not convert to a B-spline surface", where, type));
    }
    checkUntrimmed(face, *bspline);
    Handle(Geom_BSplineSurface) cubic = elevatedToCubic(*bspline, where);
    if (face.Orientation() == TopAbs_REVERSED) cubic->UReverse();  // donut's t_u x t_v is the face's outside
    return cubic;
}

}  // namespace

CadWritten writeCadFile(const std::string& path, const ControlNet& net, const CadWriteOptions& options) {
    quietOcct();
    const CadKind kind = cadKindOf(path);
    if (!(options.millimetresPerUnit > 0.0) || !std::isfinite(options.millimetresPerUnit))
        throw Error(fmt::format("cannot write '{}': the scale {:g} is not a positive number", path,
                                options.millimetresPerUnit));
    try {
        const NetShape shape = netShape(net, options.millimetresPerUnit);
        const std::string bytes =
            kind == CadKind::step ? stepBytes(shape.shape, path, options) : igesBytes(shape.shape, path, options);
        writeFileAtomically(path, bytes);
        return {shape.solid, shape.volume, net.rows(), net.cols()};
    } catch (const Standard_Failure& e) {
        throw Error(fmt::format("cannot write '{}': OpenCASCADE: {}", path, e.GetMessageString()));
    } catch (const Error& e) {
        throw Error(fmt::format("cannot write '{}': {}", path, e.what()));
    }
}

ControlNet readCadFile(const std::string& path) {
    quietOcct();
    try {
        const CadKind kind = cadKindOf(path);
        const TopoDS_Shape shape = readShape(path, kind);
        TopTools_IndexedMapOfShape faces;
        TopExp::MapShapes(shape, TopAbs_FACE, faces);
        if (faces.Extent() != 1)
            throw Error(fmt::format("the file holds {} faces: donut reads one (a net is one surface; export the face "
                                    "you want alone)",
                                    faces.Extent()));
        return fromOcctSurface(*cubicSurfaceOf(TopoDS::Face(faces(1)), "face 1"), "face 1");
    } catch (const Standard_Failure& e) {
        throw Error(fmt::format("'{}': OpenCASCADE: {}", path, e.GetMessageString()));
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.find("'" + path + "'") != std::string::npos) throw;  // readFile's message names it already
        throw Error(fmt::format("'{}': {}", path, what));
    }
}

}  // namespace donut
