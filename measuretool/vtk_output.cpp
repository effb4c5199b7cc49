#include "measuretool/vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "vtk/vtp_writer.hpp"

namespace sph::measure {

namespace {

std::string numbered(const std::string& stem, long index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%04ld.vtp", stem.c_str(), index);
  return name;
}

vtkSmartPointer<vtkPolyData> vertices(const std::vector<Vec3>& at) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  for (const Vec3& x : at) {
    const vtkIdType id = points->InsertNextPoint(x.x, x.y, x.z);
    cells->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(cells);
  return poly;
}

void add_scalar(vtkPolyData* poly, const char* name, const std::vector<PointSample>& samples,
                double PointSample::*field) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  for (const PointSample& s : samples) a->InsertNextValue(s.*field);
  poly->GetPointData()->AddArray(a);
}

/// A ParaView collection of `stem`_NNNN.vtp with the parts' times.
void write_pvd(const std::string& path, const std::string& stem, const MeasureSeries& s) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const PartMeasure& m : s.parts) {
    char time[32];
    const auto r = std::to_chars(time, time + sizeof time, m.time);
    xml += "    <DataSet timestep=\"" + std::string(time, r.ptr) + "\" file=\"" +
           numbered(stem, m.index) + "\"/>\n";
  }
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path, xml);
}

}  // namespace

void write_series_vtk(const std::string& dir, const MeasureSeries& s, const MeasureOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create the --vtk folder: " + ec.message());
  for (const PartMeasure& m : s.parts) {
    if (!o.points.empty()) {
      const vtkSmartPointer<vtkPolyData> poly = vertices(o.points);
      if (o.vars.vel) {
        vtkNew<vtkDoubleArray> vel;
        vel->SetName("vel");
        vel->SetNumberOfComponents(3);
        for (const PointSample& x : m.samples) vel->InsertNextTuple(x.vel.data());
        poly->GetPointData()->AddArray(vel);
      }
      if (o.vars.rho) add_scalar(poly, "rho", m.samples, &PointSample::rho);
      if (o.vars.press) add_scalar(poly, "press", m.samples, &PointSample::press);
      if (o.vars.mass) add_scalar(poly, "mass", m.samples, &PointSample::mass);
      if (o.vars.kcorr) add_scalar(poly, "kcorr", m.samples, &PointSample::kcorr);
      write_vtp_atomically((fs::path(dir) / numbered("points", m.index)).string(), poly);
    }
    if (!s.swl.empty()) {
      std::vector<Vec3> at;
      for (const SurfacePoint& w : m.surfaces) at.push_back(w.position);
      const vtkSmartPointer<vtkPolyData> poly = vertices(at);
      vtkNew<vtkIntArray> line;
      line->SetName("line");
      vtkNew<vtkUnsignedCharArray> state;
      state->SetName("state");
      for (std::size_t k = 0; k < m.surfaces.size(); ++k) {
        line->InsertNextValue(static_cast<int>(k));
        state->InsertNextValue(static_cast<unsigned char>(m.surfaces[k].state));
      }
      poly->GetPointData()->AddArray(line);
      poly->GetPointData()->AddArray(state);
      vtkNew<vtkStringArray> names;
      names->SetName("line_names");
      for (const SwlSpec& w : s.swl) names->InsertNextValue(w.name);
      poly->GetFieldData()->AddArray(names);
      write_vtp_atomically((fs::path(dir) / numbered("swl", m.index)).string(), poly);
    }
  }
  if (!o.points.empty()) write_pvd((fs::path(dir) / "points.pvd").string(), "points", s);
  if (!s.swl.empty()) write_pvd((fs::path(dir) / "swl.pvd").string(), "swl", s);
}

}  // namespace sph::measure
