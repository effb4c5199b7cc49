#include "measuretool/csv_output.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/atomic_file.hpp"

namespace sph::measure {

namespace {

/// The shortest text that reads back as the same double (times, coordinates).
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// An interpolated value: 9 significant digits (the particle data are float), or the dummy.
void append_value(std::string& row, double v, const std::string& dummy) {
  row += ',';
  if (std::isnan(v)) {
    row += dummy;
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  row += buf;
}

}  // namespace

std::string series_csv(const MeasureSeries& s, const MeasureOptions& o) {
  std::string out = "time [s]";
  for (std::size_t p = 0; p < o.points.size(); ++p) {
    const std::string name = "p" + std::to_string(p) + " ";
    if (o.vars.vel) out += "," + name + "velx [m/s]," + name + "vely [m/s]," + name + "velz [m/s]";
    if (o.vars.rho) out += "," + name + "rho [kg/m^3]";
    if (o.vars.press) out += "," + name + "press [Pa]";
    if (o.vars.mass) out += "," + name + "mass [kg]";
    if (o.vars.kcorr) out += "," + name + "kcorr [-]";
  }
  for (const SwlSpec& w : s.swl) {
    out += "," + w.name + " x [m]," + w.name + " y [m]," + w.name + " z [m]";
  }
  for (const MaxzSpec& c : s.maxz) out += "," + c.name + " zmax [m]";
  for (const RunupSpec& r : s.runup)
    out += "," + r.name + " x [m]," + r.name + " y [m]," + r.name + " z [m]";
  const std::string v = s.dim == 2 ? "m^2" : "m^3";
  for (const FlowSpec& f : s.flow)
    out += "," + f.name + " beyond [" + v + "]," + f.name + " crossed [" + v + "]," + f.name +
           " discharge [" + v + "/s]";
  out += '\n';
  for (const PartMeasure& m : s.parts) {
    std::string row = exact(m.time);
    for (const PointSample& x : m.samples) {
      if (o.vars.vel) {
        for (int a = 0; a < 3; ++a) append_value(row, x.vel[a], o.dummy);
      }
      if (o.vars.rho) append_value(row, x.rho, o.dummy);
      if (o.vars.press) append_value(row, x.press, o.dummy);
      if (o.vars.mass) append_value(row, x.mass, o.dummy);
      if (o.vars.kcorr) append_value(row, x.kcorr, o.dummy);
    }
    for (const SurfacePoint& w : m.surfaces) {
      row += "," + exact(w.position.x) + "," + exact(w.position.y) + "," + exact(w.position.z);
    }
    // A dry column reads its foot, as the solver's maxz gauge does.
    for (std::size_t c = 0; c < m.maxz.size(); ++c)
      row += "," + exact(std::isfinite(m.maxz[c]) ? m.maxz[c] : s.maxz[c].column.point0.z);
    for (std::size_t r = 0; r < m.runup.size(); ++r) {
      const Vec3 tip = runup_point(s.runup[r].line, m.runup[r]);
      row += "," + exact(tip.x) + "," + exact(tip.y) + "," + exact(tip.z);
    }
    const std::size_t k = static_cast<std::size_t>(&m - s.parts.data());
    for (std::size_t f = 0; f < m.beyond.size(); ++f) {
      const double volume = static_cast<double>(m.beyond[f]) * s.fluid_volume;
      const double first = static_cast<double>(s.parts.front().beyond[f]) * s.fluid_volume;
      row += "," + exact(volume) + "," + exact(volume - first);
      if (k == 0) {
        row += "," + o.dummy;
      } else {
        const PartMeasure& before = s.parts[k - 1];
        const double previous = static_cast<double>(before.beyond[f]) * s.fluid_volume;
        row += "," + exact((volume - previous) / (m.time - before.time));
      }
    }
    out += row;
    out += '\n';
  }
  return out;
}

std::string points_csv(const MeasureOptions& o) {
  std::string out = "point,x [m],y [m],z [m]\n";
  for (std::size_t p = 0; p < o.points.size(); ++p) {
    const Vec3& x = o.points[p];
    out += "p" + std::to_string(p) + "," + exact(x.x) + "," + exact(x.y) + "," + exact(x.z) + "\n";
  }
  return out;
}

std::string points_csv_path(const std::string& csv) {
  std::filesystem::path p(csv);
  const std::string stem = p.extension() == ".csv" ? p.stem().string() : p.filename().string();
  return (p.parent_path() / (stem + "_points.csv")).string();
}

void write_series_csv(const std::string& path, const MeasureSeries& s, const MeasureOptions& o) {
  write_file_atomically(path, series_csv(s, o));
  if (!o.points.empty()) write_file_atomically(points_csv_path(path), points_csv(o));
}

}  // namespace sph::measure
