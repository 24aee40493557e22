#include "reference/poly_data.h"

#include "reference/bspline_reference.h"

#include "engine/base/error.h"
#include "engine/surface/robust_normal.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTriangleFilter.h>

#include <vector>

namespace donut::reference {

namespace {

template <class Array>
vtkSmartPointer<Array> vectorArray(const char* name, int components, vtkIdType count) {
    auto array = vtkSmartPointer<Array>::New();
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(count);
    return array;
}

// In double no accepted net overflows; where t_u x t_v is zero the engine's rule
// gives the (finite) normal.
glm::dvec3 unitNormal(const ReferencePoint& p) {
    const glm::dvec3 n = glm::cross(p.tangentU, p.tangentV);
    const double length = glm::length(n);
    return length > 0.0 ? n / length : glm::dvec3(robustNormal(glm::vec3(p.tangentU), glm::vec3(p.tangentV), {}));
}

}  // namespace

ReferenceTessellation tessellate(const ControlNet& net, int level) {
    if (level < 2) throw Error(fmt::format("tessellation level {} is below the minimum 2", level));
    ReferenceTessellation out;
    out.grid = SurfaceGrid{net.rows(), net.cols(), level};
    out.orientation = integrate(net).orientation;
    const SurfaceGrid& grid = out.grid;
    const auto count = vtkIdType(grid.vertexCount());

    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(count);
    auto normals = vectorArray<vtkDoubleArray>("Normals", 3, count);
    auto tangentsU = vectorArray<vtkDoubleArray>(tangentUArray, 3, count);
    auto tangentsV = vectorArray<vtkDoubleArray>(tangentVArray, 3, count);
    auto patches = vectorArray<vtkIntArray>(patchArray, 1, count);
    auto uv = vectorArray<vtkDoubleArray>(patchUVArray, 2, count);

    std::vector<CubicWeights> weights;  // one per distinct parameter k / span
    for (int k = 0; k < grid.span(); ++k) weights.push_back(patchWeights(double(k) / grid.span()));
    for (int ring = 0; ring < grid.ringCount(); ++ring)
        for (int tube = 0; tube < grid.tubeCount(); ++tube) {
            const GridParameter at = gridParameter(grid, ring, tube);
            const ReferencePoint p = evaluate(net, at.patch, weights[std::size_t(ring % grid.span())],
                                              weights[std::size_t(tube % grid.span())]);
            const glm::dvec3 n = out.orientation * unitNormal(p);
            const auto id = vtkIdType(grid.globalIndex(ring, tube));
            points->SetPoint(id, p.position.x, p.position.y, p.position.z);
            normals->SetTuple3(id, n.x, n.y, n.z);
            tangentsU->SetTuple3(id, p.tangentU.x, p.tangentU.y, p.tangentU.z);
            tangentsV->SetTuple3(id, p.tangentV.x, p.tangentV.y, p.tangentV.z);
            patches->SetValue(id, at.patch.row * net.cols() + at.patch.col);
            uv->SetTuple2(id, at.u, at.v);
        }

    auto quads = vtkSmartPointer<vtkCellArray>::New();
    quads->AllocateExact(vtkIdType(grid.cellCount()), vtkIdType(grid.cellCount()) * 4);
    for (int a = 0; a < grid.ringCount(); ++a)
        for (int b = 0; b < grid.tubeCount(); ++b) {
            vtkIdType q[4] = {vtkIdType(grid.globalIndex(a, b)), vtkIdType(grid.globalIndex(a + 1, b)),
                              vtkIdType(grid.globalIndex(a + 1, b + 1)), vtkIdType(grid.globalIndex(a, b + 1))};
            if (out.orientation < 0) std::swap(q[1], q[3]);  // wind so the face normal points outward
            quads->InsertNextCell(4, q);
        }

    out.polyData = vtkSmartPointer<vtkPolyData>::New();
    out.polyData->SetPoints(points);
    out.polyData->SetPolys(quads);
    out.polyData->GetPointData()->SetNormals(normals);
    out.polyData->GetPointData()->AddArray(tangentsU);
    out.polyData->GetPointData()->AddArray(tangentsV);
    out.polyData->GetPointData()->AddArray(patches);
    out.polyData->GetPointData()->AddArray(uv);
    return out;
}

namespace {

vtkSmartPointer<vtkFloatArray> scalarArray(const char* name, const std::vector<float>& values) {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName(name);
    array->SetNumberOfValues(vtkIdType(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) array->SetValue(vtkIdType(i), values[i]);
    return array;
}

}  // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const SurfaceMesh& mesh) {
    const auto count = vtkIdType(mesh.positions.size());
    if (mesh.normals.size() != mesh.positions.size() || mesh.tangentsU.size() != mesh.positions.size() ||
        mesh.tangentsV.size() != mesh.positions.size())
        throw Error("surface mesh: positions, normals and tangents differ in number");
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(count);
    auto normals = vectorArray<vtkFloatArray>("Normals", 3, count);
    auto tangentsU = vectorArray<vtkFloatArray>(tangentUArray, 3, count);
    auto tangentsV = vectorArray<vtkFloatArray>(tangentVArray, 3, count);
    for (vtkIdType i = 0; i < count; ++i) {
        const auto k = std::size_t(i);
        const glm::vec3 &p = mesh.positions[k], &tu = mesh.tangentsU[k], &tv = mesh.tangentsV[k];
        points->SetPoint(i, p.x, p.y, p.z);
        normals->SetTuple3(i, mesh.normals[k].x, mesh.normals[k].y, mesh.normals[k].z);
        tangentsU->SetTuple3(i, tu.x, tu.y, tu.z);
        tangentsV->SetTuple3(i, tv.x, tv.y, tv.z);
    }
    auto quads = vtkSmartPointer<vtkCellArray>::New();
    quads->AllocateExact(vtkIdType(mesh.quads.size() + mesh.triangles.size()),
                         vtkIdType(mesh.quads.size()) * 4 + vtkIdType(mesh.triangles.size()) * 3);
    for (const auto& q : mesh.quads) {
        const vtkIdType ids[4] = {vtkIdType(q[0]), vtkIdType(q[1]), vtkIdType(q[2]), vtkIdType(q[3])};
        quads->InsertNextCell(4, ids);
    }
    for (const auto& t : mesh.triangles) {
        const vtkIdType ids[3] = {vtkIdType(t[0]), vtkIdType(t[1]), vtkIdType(t[2])};
        quads->InsertNextCell(3, ids);
    }
    auto polyData = vtkSmartPointer<vtkPolyData>::New();
    polyData->SetPoints(points);
    polyData->SetPolys(quads);
    polyData->GetPointData()->SetNormals(normals);
    polyData->GetPointData()->AddArray(tangentsU);
    polyData->GetPointData()->AddArray(tangentsV);
    if (mesh.gaussianCurvature.size() == mesh.positions.size() && mesh.meanCurvature.size() == mesh.positions.size()) {
        polyData->GetPointData()->AddArray(scalarArray(gaussianCurvatureArray, mesh.gaussianCurvature));
        polyData->GetPointData()->AddArray(scalarArray(meanCurvatureArray, mesh.meanCurvature));
    }
    return polyData;
}

vtkSmartPointer<vtkPolyData> triangulated(vtkPolyData* surface) {
    auto filter = vtkSmartPointer<vtkTriangleFilter>::New();
    filter->SetInputData(surface);
    filter->PassLinesOff();
    filter->PassVertsOff();
    filter->Update();
    return filter->GetOutput();
}

}  // namespace donut::reference
