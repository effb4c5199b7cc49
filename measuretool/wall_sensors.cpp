#include "measuretool/wall_sensors.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "case/case_reader.hpp"
#include "case/xml_doc.hpp"
#include "core/error.hpp"
#include "io/particle_file.hpp"

namespace sph::measure {

WallSpec parse_wall(const std::string& text) {
  const SourceLocation where{"--wall '" + text + "'", 0, ""};
  const std::string fix =
      "give it as MKBOUND[:offset], the wall's mkbound and the sensors' distance from its face "
      "into the water in metres (default dp/2), e.g. --wall 1:0.01";
  const std::size_t colon = text.find(':');
  const std::string mk = text.substr(0, colon);
  WallSpec w;
  const auto r = std::from_chars(mk.data(), mk.data() + mk.size(), w.mkbound);
  if (mk.empty() || r.ec != std::errc() || r.ptr != mk.data() + mk.size() || w.mkbound < 0)
    throw InputError(where, "'" + mk + "' is not a boundary mk", fix);
  if (colon != std::string::npos) {
    const std::string off = text.substr(colon + 1);
    char* stop = nullptr;
    w.offset = std::strtod(off.c_str(), &stop);
    if (off.empty() || *stop != '\0' || !(w.offset >= 0) || !std::isfinite(w.offset))
      throw InputError(where, "the offset '" + off + "' is not a number >= 0", fix);
  }
  return w;
}

std::vector<Vec3> wall_sensors(const std::string& rundir, const WallSpec& w,
                               const std::string& text) {
  namespace fs = std::filesystem;
  const std::string case_path = (fs::path(rundir) / "case.xml").string();
  const std::string initial_path = (fs::path(rundir) / "initial.h5").string();
  if (!fs::exists(case_path))
    throw IoError(case_path, "no case.xml in the run directory: --wall reads the wall's mk there");
  const CaseDef c = read_case_file(case_path);
  ParticleFileHeader h;
  const ParticleArrays a = read_particle_file(initial_path, &h);
  if (a.normal.size() != 3 * a.size())
    throw IoError(initial_path,
                  "holds no normals, which --wall places its sensors from: gencase writes them "
                  "for cases with mDBC (parameter Boundary 2); give the sensors as --point or "
                  "--points instead");
  const auto mk = static_cast<std::uint16_t>(w.mkbound + c.mkfluid_count + 1);
  const double offset = w.offset >= 0 ? w.offset : 0.5 * h.dp;
  std::vector<Vec3> out;
  bool other_type = false;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (a.mk[r] != mk) continue;
    if (a.type[r] != static_cast<std::uint8_t>(ParticleType::kFixed)) {
      other_type = true;
      continue;
    }
    const Vec3 n{a.normal[3 * r], a.normal[3 * r + 1], a.normal[3 * r + 2]};
    const double len = norm(n);
    if (!(len > 0) || len > 1.5 * h.dp) continue;
    const Vec3 x{a.pos[3 * r], a.pos[3 * r + 1], a.pos[3 * r + 2]};
    out.push_back(x + n * 0.5 + n * (offset / len));
  }
  if (out.empty())
    throw InputError({"--wall '" + text + "'", 0, ""},
                     other_type ? "mkbound " + std::to_string(w.mkbound) +
                                      " is a moving or floating boundary, whose face moves"
                                : "no fixed particle of mkbound " + std::to_string(w.mkbound) +
                                      " lies next to a surface that water can reach",
                     "name a fixed wall's mkbound (the case's setmkbound)");
  return out;
}

std::string peaks_csv(const MeasureSeries& s, const std::vector<Vec3>& points, double window) {
  std::string out = "point,x [m],y [m],z [m],peak [Pa],at [s],filtered peak [Pa],at [s]\n";
  const std::size_t n = s.parts.size();
  for (std::size_t p = 0; p < points.size(); ++p) {
    double peak = -std::numeric_limits<double>::infinity(), at = NAN;
    double fpeak = -std::numeric_limits<double>::infinity(), fat = NAN;
    std::size_t lo = 0, hi = 0;  // the window's parts [lo, hi)
    for (std::size_t k = 0; k < n; ++k) {
      const double t = s.parts[k].time, v = s.parts[k].samples[p].press;
      if (!std::isnan(v) && v > peak) peak = v, at = t;
      while (lo < n && s.parts[lo].time < t - 0.5 * window * (1 + 1e-12)) ++lo;
      while (hi < n && s.parts[hi].time <= t + 0.5 * window * (1 + 1e-12)) ++hi;
      double sum = 0;
      int count = 0;
      for (std::size_t q = lo; q < hi; ++q) {
        const double u = s.parts[q].samples[p].press;
        if (!std::isnan(u)) sum += u, ++count;
      }
      if (count > 0 && sum / count > fpeak) fpeak = sum / count, fat = t;
    }
    const Vec3& x = points[p];
    out += "p" + std::to_string(p) + "," + format_double(x.x) + "," + format_double(x.y) + "," +
           format_double(x.z) + "," + format_double(std::isfinite(peak) ? peak : NAN) + "," +
           format_double(at) + "," + format_double(std::isfinite(fpeak) ? fpeak : NAN) + "," +
           format_double(fat) + "\n";
  }
  return out;
}

}  // namespace sph::measure
