#include "partvtk/vtp_file.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeUInt32Array.h>
#include <vtkTypeUInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "vtk/vtp_writer.hpp"

namespace sph::partvtk {
namespace {

/// A named array of `n` tuples of `components` values, to be filled through its pointer.
template <class Array>
vtkSmartPointer<Array> new_array(const char* name, vtkIdType n, int components = 1) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(n);
  return array;
}

/// Points (float64) and one vertex cell per point: offsets 0..n, connectivity 0..n-1.
vtkSmartPointer<vtkPolyData> points_with_vertices(vtkIdType n) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  poly->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  poly->SetVerts(verts);
  return poly;
}

/// Fills the points and the arrays of `vars` from a particle source `src` with members
/// pos(i, c), vel(i, c), rho(i), id(i), mk(i), type(i) for source row i.
template <class Source>
vtkSmartPointer<vtkPolyData> fill(const Source& src, const std::vector<std::size_t>& rows,
                                  const TaitEos& eos, const VarSet& vars) {
  const vtkIdType n = static_cast<vtkIdType>(rows.size());
  vtkSmartPointer<vtkPolyData> poly = points_with_vertices(n);
  auto* xyz = static_cast<vtkDoubleArray*>(poly->GetPoints()->GetData())->GetPointer(0);
  for (vtkIdType k = 0; k < n; ++k)
    for (int c = 0; c < 3; ++c) xyz[3 * k + c] = src.pos(rows[k], c);
  vtkPointData* pd = poly->GetPointData();
  if (vars.vel) {
    auto vel = new_array<vtkFloatArray>("vel", n, 3);
    float* v = vel->GetPointer(0);
    for (vtkIdType k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c) v[3 * k + c] = src.vel(rows[k], c);
    pd->AddArray(vel);
    pd->SetActiveVectors("vel");
  }
  if (vars.rho) {
    auto rho = new_array<vtkFloatArray>("rho", n);
    for (vtkIdType k = 0; k < n; ++k) rho->SetValue(k, src.rho(rows[k]));
    pd->AddArray(rho);
  }
  if (vars.press) {
    auto press = new_array<vtkFloatArray>("press", n);
    for (vtkIdType k = 0; k < n; ++k) press->SetValue(k, eos.pressure<float>(src.rho(rows[k])));
    pd->AddArray(press);
  }
  if (vars.id) {
    std::uint64_t max_id = 0;
    for (vtkIdType k = 0; k < n; ++k) max_id = std::max(max_id, src.id(rows[k]));
    if (max_id <= std::numeric_limits<std::uint32_t>::max()) {
      auto id = new_array<vtkTypeUInt32Array>("id", n);
      for (vtkIdType k = 0; k < n; ++k)
        id->SetValue(k, static_cast<std::uint32_t>(src.id(rows[k])));
      pd->AddArray(id);
    } else {
      auto id = new_array<vtkTypeUInt64Array>("id", n);
      for (vtkIdType k = 0; k < n; ++k) id->SetValue(k, src.id(rows[k]));
      pd->AddArray(id);
    }
  }
  if (vars.mk) {
    auto mk = new_array<vtkUnsignedShortArray>("mk", n);
    for (vtkIdType k = 0; k < n; ++k) mk->SetValue(k, src.mk(rows[k]));
    pd->AddArray(mk);
  }
  if (vars.type) {
    auto type = new_array<vtkUnsignedCharArray>("type", n);
    for (vtkIdType k = 0; k < n; ++k) type->SetValue(k, src.type(rows[k]));
    pd->AddArray(type);
  }
  return poly;
}

struct PartSource {
  const ParticleArrays& a;
  double pos(std::size_t i, int c) const { return a.pos[3 * i + c]; }
  float vel(std::size_t i, int c) const { return a.vel[3 * i + c]; }
  float rho(std::size_t i) const { return a.rho[i]; }
  std::uint64_t id(std::size_t i) const { return a.id[i]; }
  std::uint16_t mk(std::size_t i) const { return a.mk[i]; }
  std::uint8_t type(std::size_t i) const { return a.type[i]; }
};

struct ExcludedSource {
  const std::vector<ExcludedParticle>& e;
  double pos(std::size_t i, int c) const { return e[i].pos[c]; }
  float vel(std::size_t i, int c) const { return e[i].vel[c]; }
  float rho(std::size_t i) const { return e[i].rho; }
  std::uint64_t id(std::size_t i) const { return e[i].id; }
  std::uint16_t mk(std::size_t i) const { return e[i].mk; }
  std::uint8_t type(std::size_t i) const { return e[i].type; }
};

}  // namespace

Compressor parse_compressor(const std::string& text) {
  if (text == "zlib") return Compressor::kZlib;
  if (text == "lz4") return Compressor::kLz4;
  throw InputError({"--compress '" + text + "'", 0, {}}, "unknown compressor",
                   "use zlib (smaller files, the default) or lz4 (faster to write and read)");
}

vtkSmartPointer<vtkPolyData> particle_polydata(const ParticleArrays& a,
                                               const std::vector<std::size_t>& rows,
                                               const TaitEos& eos, const VarSet& vars) {
  return fill(PartSource{a}, rows, eos, vars);
}

vtkSmartPointer<vtkPolyData> excluded_polydata(const std::vector<ExcludedParticle>& excluded,
                                               const std::vector<std::size_t>& rows,
                                               const TaitEos& eos, const VarSet& vars) {
  vtkSmartPointer<vtkPolyData> poly = fill(ExcludedSource{excluded}, rows, eos, vars);
  const vtkIdType n = static_cast<vtkIdType>(rows.size());
  auto reason = new_array<vtkUnsignedCharArray>("reason", n);
  auto reason_name = vtkSmartPointer<vtkStringArray>::New();
  reason_name->SetName("reason_name");
  reason_name->SetNumberOfValues(n);
  auto time = new_array<vtkDoubleArray>("time", n);
  auto step = new_array<vtkTypeInt64Array>("step", n);
  for (vtkIdType k = 0; k < n; ++k) {
    const ExcludedParticle& e = excluded[rows[k]];
    reason->SetValue(k, static_cast<std::uint8_t>(e.reason));
    reason_name->SetValue(k, exclusion_reason_name(e.reason));
    time->SetValue(k, e.time);
    step->SetValue(k, e.step);
  }
  vtkPointData* pd = poly->GetPointData();
  pd->AddArray(reason);
  pd->AddArray(reason_name);  // a string array: vtkFieldData::AddArray(vtkAbstractArray*)
  pd->AddArray(time);
  pd->AddArray(step);
  return poly;
}

void write_polydata(const std::string& temporary, const std::string& final_path, vtkPolyData* poly,
                    Compressor compressor) {
  write_vtp(temporary, poly,
            compressor == Compressor::kLz4 ? VtpCompressor::kLz4 : VtpCompressor::kZLib,
            final_path);
}

}  // namespace sph::partvtk
