#include "partvtk/bodies.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedShortArray.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "core/error.hpp"
#include "io/part_names.hpp"

namespace sph::partvtk {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  return out;
}

/// `text` as a double, the whole field; false otherwise.
bool parse_double(const std::string& text, double& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

BodySeries read_one(const fs::path& path, int mk) {
  std::ifstream in(path);
  if (!in) throw IoError(path.string(), "cannot be opened");
  std::string line;
  if (!std::getline(in, line)) throw IoError(path.string(), "is empty: it has no header line");
  const std::vector<std::string> header = split(line, ';');
  static const char* const kNeeded[] = {"time", "cx", "cy", "cz", "vx", "vy", "vz",
                                        "wx",   "wy", "wz", "qw", "qx", "qy", "qz"};
  std::array<std::size_t, 14> col{};
  for (std::size_t k = 0; k < col.size(); ++k) {
    const auto at = std::find(header.begin(), header.end(), kNeeded[k]);
    if (at == header.end())
      throw IoError(path.string(), std::string("has no column '") + kNeeded[k] +
                                       "' in its header (line 1): not a floating body series");
    col[k] = static_cast<std::size_t>(at - header.begin());
  }
  const std::size_t need = *std::max_element(col.begin(), col.end()) + 1;
  BodySeries s;
  s.path = path.string();
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, ';');
    std::array<double, 14> v{};
    bool ok = f.size() >= need;
    for (std::size_t k = 0; ok && k < col.size(); ++k) ok = parse_double(f[col[k]], v[k]);
    if (!ok)
      throw IoError(path.string(), "line " + std::to_string(number) +
                                       " is not a row of numbers with every column of the header");
    BodyState b;
    b.mk = mk;
    b.time = v[0];
    b.centre = {v[1], v[2], v[3]};
    b.vel = {v[4], v[5], v[6]};
    b.omega = {v[7], v[8], v[9]};
    b.q = {v[10], v[11], v[12], v[13]};
    s.rows.push_back(b);
  }
  return s;
}

}  // namespace

std::map<int, BodySeries> read_body_series(const std::string& rundir) {
  std::map<int, BodySeries> out;
  for (const auto& [mk, path] : floating_series_files(rundir)) out[mk] = read_one(path, mk);
  if (out.empty())
    throw InputError({(fs::path(rundir) / "floating").string(), 0, {}},
                     "holds no floating body series (mkMK.csv)",
                     "--bodies needs a run with floating bodies, run by the solver; leave it out "
                     "for this run");
  return out;
}

std::vector<BodyState> bodies_at(const std::map<int, BodySeries>& series, double time,
                                 const std::string& part_name) {
  std::vector<BodyState> out;
  for (const auto& [mk, s] : series) {
    const BodyState* found = nullptr;
    for (const BodyState& b : s.rows)
      if (b.time == time) found = &b;
    if (!found) {
      char t[40];
      std::snprintf(t, sizeof t, "%.17g", time);
      throw InputError({s.path, 0, {}},
                       std::string("has no row at t = ") + t + " s, the time of " + part_name,
                       "the solver writes one at every output: use the series of the same run "
                       "(or leave --bodies out)");
    }
    out.push_back(*found);
  }
  return out;
}

vtkSmartPointer<vtkPolyData> bodies_polydata(const ParticleArrays& a,
                                             const std::vector<BodyState>& bodies, double dp,
                                             const std::string& part_name) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  auto vel = vtkSmartPointer<vtkDoubleArray>::New();
  vel->SetName("vel");
  vel->SetNumberOfComponents(3);
  auto mk = vtkSmartPointer<vtkUnsignedShortArray>::New();
  mk->SetName("mk");
  // Corner k has the body frame's high x, y, z where bits 0, 1, 2 of k are set; each face is
  // listed counterclockwise seen from outside.
  static constexpr vtkIdType kFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                             {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  const auto floating = static_cast<std::uint8_t>(ParticleType::kFloating);
  for (const BodyState& b : bodies) {
    const Mat3 r = rotation_matrix(b.q);
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a.type[i] != floating || a.mk[i] != b.mk) continue;
      const Vec3 p{a.pos[3 * i], a.pos[3 * i + 1], a.pos[3 * i + 2]};
      const Vec3 local = transposed_times(r, p - b.centre);
      lo = min(lo, local);
      hi = max(hi, local);
      ++n;
    }
    if (n == 0)
      throw InputError({part_name, 0, {}},
                       "holds no floating particle of mk " + std::to_string(b.mk) +
                           ", whose series floating/mk" + std::to_string(b.mk) + ".csv has",
                       "select a part of the same run (or leave --bodies out)");
    const Vec3 grow{dp / 2, dp / 2, dp / 2};
    lo = lo - grow;
    hi = hi + grow;
    const vtkIdType first = points->GetNumberOfPoints();
    for (int k = 0; k < 8; ++k) {
      const Vec3 local{(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z};
      const Vec3 arm = times(r, local);
      const Vec3 p = b.centre + arm;
      points->InsertNextPoint(p.x, p.y, p.z);
      const Vec3 v = b.vel + cross(b.omega, arm);
      vel->InsertNextTuple3(v.x, v.y, v.z);
    }
    for (const auto& face : kFaces) {
      const vtkIdType ids[4] = {first + face[0], first + face[1], first + face[2], first + face[3]};
      quads->InsertNextCell(4, ids);
      mk->InsertNextValue(static_cast<unsigned short>(b.mk));
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(quads);
  poly->GetPointData()->AddArray(vel);
  poly->GetCellData()->AddArray(mk);
  return poly;
}

}  // namespace sph::partvtk
