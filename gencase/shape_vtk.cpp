#include "gencase/shape_vtk.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeUInt64Array.h>
#include <vtkUnsignedShortArray.h>

#include "core/error.hpp"
#include "vtk/vtp_writer.hpp"

namespace sph::gencase {

void write_shapes_vtp(const std::string& path, const std::vector<ShapeRecord>& shapes, bool dp) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedShortArray> mk;
  mk->SetName("mk");
  for (const ShapeRecord& s : shapes) {
    const TriangleMesh& m = dp && !s.dp.vertices.empty() ? s.dp : s.actual;
    const vtkIdType base = points->GetNumberOfPoints();
    for (const Vec3& v : m.vertices) points->InsertNextPoint(v.x, v.y, v.z);
    for (const auto& t : m.triangles) {
      const vtkIdType ids[3] = {base + t[0], base + t[1], base + t[2]};
      cells->InsertNextCell(3, ids);
      mk->InsertNextValue(s.code);
    }
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(cells);
  poly->GetCellData()->AddArray(mk);

  write_vtp_atomically(path, poly);
}

void write_normals_vtp(const std::string& path, const ParticleArrays& a) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < a.size(); ++r)
    if (a.normal[3 * r] != 0.0f || a.normal[3 * r + 1] != 0.0f || a.normal[3 * r + 2] != 0.0f)
      rows.push_back(r);
  const auto n = static_cast<vtkIdType>(rows.size());
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkFloatArray> normal;
  normal->SetName("normal");
  normal->SetNumberOfComponents(3);
  normal->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedShortArray> mk;
  mk->SetName("mk");
  mk->SetNumberOfValues(n);
  vtkNew<vtkTypeUInt64Array> id;
  id->SetName("id");
  id->SetNumberOfValues(n);
  for (vtkIdType k = 0; k < n; ++k) {
    const std::size_t r = rows[static_cast<std::size_t>(k)];
    points->SetPoint(k, a.pos[3 * r], a.pos[3 * r + 1], a.pos[3 * r + 2]);
    normal->SetTypedTuple(k, a.normal.data() + 3 * r);
    mk->SetValue(k, a.mk[r]);
    id->SetValue(k, a.id[r]);
    verts->InsertNextCell(1, &k);
  }
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->GetPointData()->AddArray(normal);
  poly->GetPointData()->SetActiveVectors("normal");
  poly->GetPointData()->AddArray(mk);
  poly->GetPointData()->AddArray(id);
  write_vtp_atomically(path, poly);
}

}  // namespace sph::gencase
