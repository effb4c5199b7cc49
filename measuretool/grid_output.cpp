#include "measuretool/grid_output.hpp"

#include <hdf5.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges2D.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataWriter.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_util.hpp"
#include "io/particle_file.hpp"
#include "measuretool/points_input.hpp"
#include "sampling/point_sampler.hpp"
#include "vtk/pvd_file.hpp"
#include "vtk/vtp_writer.hpp"

namespace sph::measure {
namespace {

std::string numbered(const std::string& stem, long index, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%04ld.%s", stem.c_str(), index, ext);
  return name;
}

void write_vti(const std::string& path, vtkImageData* image) {
  const std::string temporary = temporary_path_for(path);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(image);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetHeaderTypeToUInt64();
  writer->SetCompressorTypeToZLib();
  errno = 0;
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    const int err = errno;
    discard_temporary(temporary);
    throw IoError(path, "VTK could not write the file" +
                            (err != 0 ? ": " + std::generic_category().message(err)
                                      : std::string(": disk full or directory not writable?")));
  }
  commit_temporary(temporary, path);
}

/// The grid's arrays of one part in HDF5: one row per point (x fastest, then y, then z, as in
/// the .vti), with the grid's origin, spacing, counts and the part's time as attributes.
void write_h5(const std::string& path, const GridSpec& g, double time,
              const std::vector<PointSample>& s, const MeasureOptions& o) {
  const std::string temporary = temporary_path_for(path);
  try {
    h5::silence_errors();
    h5::Id file = h5::create_file(temporary);
    const hid_t f = file.get();
    const std::uint64_t n = g.points();
    h5::write_double_array_attribute(f, "origin", {g.lo.x, g.lo.y, g.lo.z});
    h5::write_double_array_attribute(f, "spacing", {g.spacing, g.spacing, g.spacing});
    h5::write_double_array_attribute(
        f, "count",
        {static_cast<double>(g.count[0]), static_cast<double>(g.count[1]),
         static_cast<double>(g.count[2])});
    h5::write_double_array_attribute(f, "time", {time});
    std::vector<double> column(n);
    const auto scalar = [&](const char* name, double PointSample::*field) {
      for (std::uint64_t k = 0; k < n; ++k) column[k] = s[k].*field;
      h5::write_dataset(f, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, column.data());
    };
    if (o.vars.vel) {
      std::vector<double> vel(3 * n);
      for (std::uint64_t k = 0; k < n; ++k)
        for (int c = 0; c < 3; ++c) vel[3 * k + c] = s[k].vel[c];
      h5::write_dataset(f, "vel", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 3, vel.data());
    }
    if (o.vars.rho) scalar("rho", &PointSample::rho);
    if (o.vars.press) scalar("press", &PointSample::press);
    if (o.vars.mass) scalar("mass", &PointSample::mass);
    scalar("kcorr", &PointSample::kcorr);
    if (file.close() < 0) throw h5::H5Failure("closing the file");
  } catch (const h5::H5Failure& e) {
    discard_temporary(temporary);
    throw IoError(path, std::string("cannot write it: ") + e.what());
  } catch (...) {
    discard_temporary(temporary);
    throw;
  }
  commit_temporary(temporary, path);
}

}  // namespace

GridSpec parse_grid(const std::string& text, int dim) {
  const SourceLocation where{"--grid '" + text + "'", 0, ""};
  const std::string fix =
      "give it as x0,y0,z0:x1,y1,z1:spacing, the box's lower and upper corners and the points' "
      "spacing in metres, e.g. --grid 0,0,0:1,0,0.6:0.005";
  const std::size_t c1 = text.find(':');
  const std::size_t c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
  if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos)
    throw InputError(where, "expected three parts separated by ':'", fix);
  const Vec3 lo = parse_point(text.substr(0, c1), "--grid");
  const Vec3 hi = parse_point(text.substr(c1 + 1, c2 - c1 - 1), "--grid");
  const std::string step = text.substr(c2 + 1);
  char* stop = nullptr;
  GridSpec g;
  g.spacing = std::strtod(step.c_str(), &stop);
  if (step.empty() || *stop != '\0' || !(g.spacing > 0) || !std::isfinite(g.spacing))
    throw InputError(where, "the spacing '" + step + "' is not a positive number", fix);
  g.lo = lo;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    if (!(hi[a] >= lo[a]))
      throw InputError(
          where, std::string("the upper corner's ") + "xyz"[a] + " is below the lower's", fix);
    const double n = std::floor((hi[a] - lo[a]) / g.spacing + 1e-3) + 1;
    if (!(n < 1e9)) throw InputError(where, "more than 10^9 points along an axis", fix);
    g.count[a] = static_cast<std::uint64_t>(n);
  }
  if (dim == 2) g.count[1] = 1;
  return g;
}

std::uint64_t grid_bytes(const GridSpec& g) {
  // Per point: its position (24 B), its sample (PointSample), the VTK arrays (vel, rho, press,
  // mass, kcorr: 7 doubles) and the HDF5 staging (3 doubles at most).
  return g.points() * (sizeof(Vec3) + sizeof(PointSample) + 10 * sizeof(double));
}

void check_grid_memory(const GridSpec& g, std::uint64_t available, const std::string& text) {
  const std::uint64_t need = grid_bytes(g);
  if (available == 0 || need <= available) return;
  char what[256];
  std::snprintf(
      what, sizeof what,
      "%llu x %llu x %llu = %llu points need %.3g GiB while they are written, and this "
      "machine has %.3g GiB available",
      static_cast<unsigned long long>(g.count[0]), static_cast<unsigned long long>(g.count[1]),
      static_cast<unsigned long long>(g.count[2]), static_cast<unsigned long long>(g.points()),
      need / 1073741824.0, available / 1073741824.0);
  throw InputError({"--grid '" + text + "'", 0, ""}, what,
                   "use a larger spacing or a smaller box (the points grow as 1/spacing^3 in 3D)");
}

std::size_t write_grid_series(const std::vector<PartFile>& parts, const MeasureOptions& o,
                              const GridSpec& g, const std::string& dir, bool iso,
                              double iso_level) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create the --grid-out folder: " + ec.message());
  std::vector<Vec3> points;
  points.reserve(g.points());
  for (std::uint64_t k = 0; k < g.count[2]; ++k)
    for (std::uint64_t j = 0; j < g.count[1]; ++j)
      for (std::uint64_t i = 0; i < g.count[0]; ++i)
        points.push_back(
            g.lo + Vec3{static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)} *
                       g.spacing);
  std::vector<PvdEntry> grids, surfaces;
  for (const PartFile& part : parts) {
    ParticleFileHeader h;
    const ParticleArrays a = read_particle_file(part.path, &h);
    SampleSettings settings = SampleSettings::from_header(h);
    settings.kclimit = o.kclimit;
    settings.types = o.types;
    const ParticleSpans spans = particle_spans(a, h);
    const ParticleSampler sampler(spans, settings);
    const std::vector<PointSample> s = sampler.sample(points);

    vtkNew<vtkImageData> image;
    image->SetDimensions(static_cast<int>(g.count[0]), static_cast<int>(g.count[1]),
                         static_cast<int>(g.count[2]));
    image->SetOrigin(g.lo.x, g.lo.y, g.lo.z);
    image->SetSpacing(g.spacing, g.spacing, g.spacing);
    const auto scalar = [&](const char* name, double PointSample::*field) {
      vtkNew<vtkDoubleArray> arr;
      arr->SetName(name);
      arr->SetNumberOfValues(static_cast<vtkIdType>(s.size()));
      for (std::size_t k = 0; k < s.size(); ++k)
        arr->SetValue(static_cast<vtkIdType>(k), s[k].*field);
      // The kernel sum is the image's scalars: what the contour and ParaView colour by first.
      if (std::string(name) == "kcorr")
        image->GetPointData()->SetScalars(arr);
      else
        image->GetPointData()->AddArray(arr);
    };
    if (o.vars.vel) {
      vtkNew<vtkDoubleArray> vel;
      vel->SetName("vel");
      vel->SetNumberOfComponents(3);
      vel->SetNumberOfTuples(static_cast<vtkIdType>(s.size()));
      for (std::size_t k = 0; k < s.size(); ++k)
        vel->SetTuple(static_cast<vtkIdType>(k), s[k].vel.data());
      image->GetPointData()->AddArray(vel);
    }
    if (o.vars.rho) scalar("rho", &PointSample::rho);
    if (o.vars.press) scalar("press", &PointSample::press);
    if (o.vars.mass) scalar("mass", &PointSample::mass);
    scalar("kcorr", &PointSample::kcorr);
    write_vti((fs::path(dir) / numbered("grid", part.index, "vti")).string(), image);
    write_h5((fs::path(dir) / numbered("grid", part.index, "h5")).string(), g, h.time, s, o);
    if (iso) {
      vtkSmartPointer<vtkPolyData> surface;
      if (h.dim == 2) {
        // vtkFlyingEdges2D contours an image in the x-y plane: the x-z grid as one, its lines
        // put back in the x-z plane.
        vtkNew<vtkImageData> plane;
        plane->SetDimensions(static_cast<int>(g.count[0]), static_cast<int>(g.count[2]), 1);
        plane->SetOrigin(g.lo.x, g.lo.z, 0);
        plane->SetSpacing(g.spacing, g.spacing, g.spacing);
        plane->GetPointData()->SetScalars(image->GetPointData()->GetArray("kcorr"));
        vtkNew<vtkFlyingEdges2D> contour;
        contour->SetInputData(plane);
        contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "kcorr");
        contour->SetValue(0, iso_level);
        contour->Update();
        surface = contour->GetOutput();
        vtkPoints* p = surface->GetPoints();
        for (vtkIdType k = 0; p && k < p->GetNumberOfPoints(); ++k) {
          double x[3];
          p->GetPoint(k, x);
          p->SetPoint(k, x[0], g.lo.y, x[1]);
        }
      } else {
        vtkNew<vtkFlyingEdges3D> contour;
        contour->SetInputData(image);
        contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "kcorr");
        contour->SetValue(0, iso_level);
        contour->ComputeNormalsOn();
        contour->Update();
        surface = contour->GetOutput();
      }
      write_vtp_atomically((fs::path(dir) / numbered("surface", part.index, "vtp")).string(),
                           surface);
    }
    grids.push_back({numbered("grid", part.index, "vti"), h.time});
    surfaces.push_back({numbered("surface", part.index, "vtp"), h.time});
  }
  write_file_atomically((fs::path(dir) / "grid.pvd").string(), pvd_text(grids));
  if (iso) write_file_atomically((fs::path(dir) / "surface.pvd").string(), pvd_text(surfaces));
  return grids.size();
}

}  // namespace sph::measure
