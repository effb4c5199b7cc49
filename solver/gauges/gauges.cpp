#include "solver/gauges/gauges.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "case/xml_doc.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "sampling/particle_measures.hpp"
#include "sampling/point_sampler.hpp"
#include "solver/gauges/wall_loads.hpp"

namespace sph::solver {
namespace {

/// Reads the timing elements of `e` over `base`.
GaugeTiming read_timing(const XmlDoc& doc, const XmlElement* e, GaugeTiming t) {
  if (!e) return t;
  if (const XmlElement* c = optional_child(doc, e, "computedt")) {
    check_attributes(doc, c, {"value"});
    t.compute_dt = attr_double(doc, c, "value");
  }
  if (const XmlElement* c = optional_child(doc, e, "computetime")) {
    check_attributes(doc, c, {"start", "end"});
    t.compute_start = attr_double_or(doc, c, "start", t.compute_start);
    t.compute_end = attr_double_or(doc, c, "end", t.compute_end);
  }
  if (const XmlElement* c = optional_child(doc, e, "output")) {
    check_attributes(doc, c, {"value"});
    t.output = attr_bool_or(doc, c, "value", t.output);
  }
  if (const XmlElement* c = optional_child(doc, e, "outputdt")) {
    check_attributes(doc, c, {"value"});
    t.output_dt = attr_double(doc, c, "value");
  }
  if (const XmlElement* c = optional_child(doc, e, "outputtime")) {
    check_attributes(doc, c, {"start", "end"});
    t.output_start = attr_double_or(doc, c, "start", t.output_start);
    t.output_end = attr_double_or(doc, c, "end", t.output_end);
  }
  if (const XmlElement* c = optional_child(doc, e, "savevtkpart")) {
    check_attributes(doc, c, {"value"});
    if (attr_bool_or(doc, c, "value", false))
      doc.fail(c, "savevtkpart=\"true\" is not supported yet",
               "set it to false; measuretool --vtk writes the points");
  }
  if (!(t.compute_dt >= 0))
    doc.fail(e, "computedt must not be negative", "give a time in seconds, 0 for every step");
  if (!(t.output_dt >= 0)) doc.fail(e, "outputdt must not be negative", "give a time in seconds");
  return t;
}

bool safe_name(const std::string& n) {
  if (n.empty() || n.size() > 100) return false;
  return std::all_of(n.begin(), n.end(),
                     [](char c) {
                       return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                              (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
                     }) &&
         n != "." && n != "..";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// <distlimit value|coefdp|coefh> of a maxz or runup gauge (default dp).
double read_dist_limit(const XmlDoc& doc, const XmlElement* e, double dp, double h) {
  const XmlElement* c = optional_child(doc, e, "distlimit");
  if (!c) return dp;
  check_attributes(doc, c, {"value", "coefdp", "coefh"});
  const int given = has_attr(c, "value") + has_attr(c, "coefdp") + has_attr(c, "coefh");
  if (given != 1)
    doc.fail(c, "<distlimit> needs exactly one of value (m), coefdp (times dp) and coefh (times h)",
             "e.g. <distlimit coefdp=\"1\"/>");
  const double d = has_attr(c, "value")    ? attr_double(doc, c, "value")
                   : has_attr(c, "coefdp") ? dp * attr_double(doc, c, "coefdp")
                                           : h * attr_double(doc, c, "coefh");
  if (!(d > 0)) doc.fail(c, "the distance limit must be positive", "dp is usual");
  return d;
}

/// One sample point's result as it travels to rank 0.
struct Sampled {
  std::uint64_t gauge = 0, point = 0;
  double kcorr = 0, mass = 0, vel[3] = {0, 0, 0}, rho = 0, press = 0;
};

}  // namespace

std::vector<GaugeDef> read_gauges(const std::string& case_xml, int dim, double dp, double h,
                                  double mass_fluid, double time_out, int mkfluid_count) {
  std::vector<GaugeDef> out;
  const XmlDoc doc = XmlDoc::load(case_xml);
  const XmlElement* root = doc.root("case");
  const XmlElement* execution = optional_child(doc, root, "execution");
  const XmlElement* special = execution ? optional_child(doc, execution, "special") : nullptr;
  const XmlElement* gauges = special ? optional_child(doc, special, "gauges") : nullptr;
  if (!gauges) return out;
  GaugeTiming base;
  base.compute_dt = base.output_dt = time_out;
  base = read_timing(doc, optional_child(doc, gauges, "default"), base);
  std::set<std::string> names;
  for (const XmlElement* e : active_children(gauges)) {
    const std::string kind = e->Name();
    if (kind == "default") continue;
    GaugeDef g;
    g.line = e->GetLineNum();
    if (kind == "mesh")
      doc.fail(e, "the gauge type <" + kind + "> is not supported yet",
               "use swl, maxz, velocity, flow or force gauges (measuretool --grid for a grid)");
    if (kind != "swl" && kind != "velocity" && kind != "force" && kind != "maxz" &&
        kind != "flow" && kind != "runup")
      doc.fail(e, "<" + kind + "> is not a gauge type",
               "use <swl>, <maxz>, <runup>, <velocity>, <flow> or <force> (or <default> for the "
               "common timing)");
    check_attributes(doc, e, {"name"});
    g.name = attr_string(doc, e, "name");
    if (!safe_name(g.name))
      doc.fail(e, "the gauge name '" + g.name + "' cannot name a file",
               "use letters, digits, '_', '-' and '.'");
    if (!names.insert(g.name).second)
      doc.fail(e, "a second gauge is named '" + g.name + "'", "give each gauge its own name");
    g.timing = read_timing(doc, e, base);
    const std::set<std::string> timing = {"computedt", "computetime", "output",
                                          "outputdt",  "outputtime",  "savevtkpart"};
    if (kind == "velocity") {
      g.kind = GaugeDef::Kind::kVelocity;
      for (const XmlElement* c : active_children(e))
        if (!timing.count(c->Name()) && std::strcmp(c->Name(), "point") != 0)
          doc.fail(c, std::string("<") + c->Name() + "> is not part of a velocity gauge",
                   "give <point x y z/> and timing elements");
      g.point = attr_vec3(doc, required_child(doc, e, "point"));
    } else if (kind == "runup") {
      g.kind = GaugeDef::Kind::kRunup;
      for (const XmlElement* c : active_children(e)) {
        const std::string n = c->Name();
        if (!timing.count(n) && n != "point0" && n != "point2" && n != "distlimit")
          doc.fail(c, "<" + n + "> is not part of a runup gauge",
                   "give point0, point2, distlimit and timing elements");
      }
      g.point0 = attr_vec3(doc, required_child(doc, e, "point0"));
      g.point2 = attr_vec3(doc, required_child(doc, e, "point2"));
      if (dim == 2) g.point0.y = g.point2.y = 0;
      if (!(norm(g.point2 - g.point0) > 0))
        doc.fail(e, "point0 and point2 are the same point", "give the line up the slope");
      g.dist_limit = read_dist_limit(doc, e, dp, h);
    } else if (kind == "maxz") {
      g.kind = GaugeDef::Kind::kMaxz;
      for (const XmlElement* c : active_children(e)) {
        const std::string n = c->Name();
        if (!timing.count(n) && n != "point0" && n != "height" && n != "distlimit")
          doc.fail(c, "<" + n + "> is not part of a maxz gauge",
                   "give point0, height, distlimit and timing elements");
      }
      g.point0 = attr_vec3(doc, required_child(doc, e, "point0"));
      const XmlElement* height = required_child(doc, e, "height");
      check_attributes(doc, height, {"value"});
      g.height = attr_double(doc, height, "value");
      if (!(g.height > 0))
        doc.fail(height, "the column's height must be positive", "give it in metres");
      g.dist_limit = read_dist_limit(doc, e, dp, h);
    } else if (kind == "flow") {
      g.kind = GaugeDef::Kind::kFlow;
      for (const XmlElement* c : active_children(e)) {
        const std::string n = c->Name();
        if (!timing.count(n) && n != "point" && n != "normal")
          doc.fail(c, "<" + n + "> is not part of a flow gauge",
                   "give point, normal and timing elements");
      }
      g.point = attr_vec3(doc, required_child(doc, e, "point"));
      const XmlElement* normal = required_child(doc, e, "normal");
      g.normal = attr_vec3(doc, normal);
      if (dim == 2) g.normal.y = 0;
      if (!(norm(g.normal) > 0))
        doc.fail(
            normal,
            "the section's normal is zero" + std::string(dim == 2 ? " in the x-z plane" : ""),
            "give the direction the flow is counted in, e.g. <normal x=\"1\" y=\"0\" z=\"0\"/>");
      g.normal = g.normal * (1.0 / norm(g.normal));
    } else if (kind == "force") {
      g.kind = GaugeDef::Kind::kForce;
      for (const XmlElement* c : active_children(e))
        if (!timing.count(c->Name()) && std::strcmp(c->Name(), "target") != 0 &&
            std::strcmp(c->Name(), "momentpoint") != 0)
          doc.fail(c, std::string("<") + c->Name() + "> is not part of a force gauge",
                   "give <target mkbound=\"..\"/>, optionally <momentpoint x y z/>, and timing "
                   "elements");
      const XmlElement* target = required_child(doc, e, "target");
      check_attributes(doc, target, {"mkbound"});
      const std::string list = attr_string(doc, target, "mkbound");
      const std::string problem = parse_mkbound_list(list, mkfluid_count, g.mkbound);
      if (!problem.empty())
        doc.fail(target, "mkbound=\"" + list + "\": " + problem,
                 "give mkbound values and ranges, lowest first, such as 1,3-5");
      for (int m : g.mkbound) g.mk.push_back(static_cast<std::uint16_t>(m + mkfluid_count + 1));
      if (const XmlElement* c = optional_child(doc, e, "momentpoint"))
        g.moment_point = attr_vec3(doc, c);
    } else {
      g.kind = GaugeDef::Kind::kSwl;
      for (const XmlElement* c : active_children(e)) {
        const std::string n = c->Name();
        if (!timing.count(n) && n != "point0" && n != "point2" && n != "pointdp" &&
            n != "masslimit")
          doc.fail(c, "<" + n + "> is not part of an swl gauge",
                   "give point0, point2, pointdp, masslimit and timing elements");
      }
      g.point0 = attr_vec3(doc, required_child(doc, e, "point0"));
      g.point2 = attr_vec3(doc, required_child(doc, e, "point2"));
      g.point_step = dp / 2;
      if (const XmlElement* c = optional_child(doc, e, "pointdp")) {
        check_attributes(doc, c, {"value", "coefdp"});
        if (has_attr(c, "value") == has_attr(c, "coefdp"))
          doc.fail(c, "<pointdp> needs exactly one of value (m) and coefdp (times dp)",
                   "e.g. <pointdp coefdp=\"0.5\"/>");
        g.point_step = has_attr(c, "value") ? attr_double(doc, c, "value")
                                            : dp * attr_double(doc, c, "coefdp");
        if (!(g.point_step > 0))
          doc.fail(c, "the point spacing must be positive", "give a positive value or coefdp");
      }
      g.mass_limit = default_surface_mass_limit(dim, mass_fluid);
      if (const XmlElement* c = optional_child(doc, e, "masslimit")) {
        check_attributes(doc, c, {"value", "coef"});
        if (has_attr(c, "value") == has_attr(c, "coef"))
          doc.fail(c,
                   "<masslimit> needs exactly one of value (kg) and coef (times the fluid particle "
                   "mass)",
                   "e.g. <masslimit coef=\"0.5\"/>");
        g.mass_limit = has_attr(c, "value") ? attr_double(doc, c, "value")
                                            : mass_fluid * attr_double(doc, c, "coef");
        if (!(g.mass_limit > 0))
          doc.fail(c, "the mass limit must be positive",
                   "0.5 in 3D and 0.4 in 2D are usual (coef)");
      }
      const double length = norm(g.point2 - g.point0);
      if (!(length >= g.point_step))
        doc.fail(e, "the line from point0 to point2 is shorter than its point spacing",
                 "move point2 or make pointdp smaller");
    }
    if (dim == 2) g.point.y = g.point0.y = g.point2.y = g.moment_point.y = 0;
    out.push_back(std::move(g));
  }
  return out;
}

std::string force_gauge_row(double t, const WallLoad& w) {
  std::string row = number(t);
  for (double v : {w.force.x, w.force.y, w.force.z, w.moment.x, w.moment.y, w.moment.z})
    row += "," + number(v);
  return row;
}

GaugeSet::GaugeSet(std::vector<GaugeDef> defs, const SampleSettings& settings,
                   const std::array<double, 4>& masses)
    : settings_(settings), masses_(masses) {
  for (GaugeDef& d : defs) {
    Gauge g;
    g.def = std::move(d);
    if (g.def.kind == GaugeDef::Kind::kVelocity) {
      g.points = {g.def.point};
    } else if (g.def.kind == GaugeDef::Kind::kForce || g.def.kind == GaugeDef::Kind::kMaxz ||
               g.def.kind == GaugeDef::Kind::kFlow || g.def.kind == GaugeDef::Kind::kRunup) {
      // no points: the particles themselves
    } else {
      g.points = surface_line_points({g.def.point0, g.def.point2, g.def.point_step});
    }
    g.next_compute = g.def.timing.compute_start;
    g.next_output = g.def.timing.output_start;
    gauges_.push_back(std::move(g));
  }
}

namespace {
bool gauge_due(double t, double next_compute, const GaugeTiming& tm) {
  return t >= next_compute * (1 - 1e-12) && t <= tm.compute_end;
}
}  // namespace

bool GaugeSet::due(double t) const {
  for (const Gauge& g : gauges_)
    if (gauge_due(t, g.next_compute, g.def.timing)) return true;
  return false;
}

bool GaugeSet::force_due(double t) const {
  for (const Gauge& g : gauges_)
    if (g.def.kind == GaugeDef::Kind::kForce && gauge_due(t, g.next_compute, g.def.timing))
      return true;
  return false;
}

std::vector<std::vector<std::uint16_t>> GaugeSet::force_targets() const {
  std::vector<std::vector<std::uint16_t>> out;
  for (const Gauge& g : gauges_)
    if (g.def.kind == GaugeDef::Kind::kForce) out.push_back(g.def.mk);
  return out;
}

std::string GaugeSet::header(const GaugeDef& g, int dim) {
  if (g.kind == GaugeDef::Kind::kVelocity) return "time [s],velx [m/s],vely [m/s],velz [m/s]";
  if (g.kind == GaugeDef::Kind::kMaxz) return "time [s],zmax [m]";
  if (g.kind == GaugeDef::Kind::kRunup) return "time [s],x [m],y [m],z [m]";
  if (g.kind == GaugeDef::Kind::kFlow)
    return dim == 2 ? "time [s],beyond [m^2],crossed [m^2],discharge [m^2/s]"
                    : "time [s],beyond [m^3],crossed [m^3],discharge [m^3/s]";
  if (g.kind == GaugeDef::Kind::kForce)
    return dim == 2 ? "time [s],fx [N/m],fy [N/m],fz [N/m],mx [N],my [N],mz [N]"
                    : "time [s],fx [N],fy [N],fz [N],mx [N m],my [N m],mz [N m]";
  return "time [s],swlx [m],swly [m],swlz [m]";
}

void GaugeSet::compute(double t, const ParticleState& s, std::span<const float> ace,
                       const MaterialTable& materials, Decomposition& d, const Ranks& ranks) {
  const int rank = ranks.rank();
  // The points of the due gauges that lie in this rank's blocks.
  std::vector<std::uint64_t> gauge_of, point_of;
  std::vector<Vec3> points;
  std::vector<std::size_t> due;
  std::vector<LoadTarget> targets;
  std::vector<std::size_t> force_gauges, particle_gauges;
  for (std::size_t k = 0; k < gauges_.size(); ++k) {
    const Gauge& g = gauges_[k];
    if (!gauge_due(t, g.next_compute, g.def.timing)) continue;
    due.push_back(k);
    if (g.def.kind == GaugeDef::Kind::kForce) {
      targets.push_back({g.def.mk, g.def.moment_point});
      force_gauges.push_back(k);
    }
    if (g.def.kind == GaugeDef::Kind::kMaxz || g.def.kind == GaugeDef::Kind::kFlow ||
        g.def.kind == GaugeDef::Kind::kRunup) {
      particle_gauges.push_back(k);
      continue;
    }
    for (std::size_t p = 0; p < g.points.size(); ++p) {
      const Vec3& x = g.points[p];
      if (d.owner(d.block_of(x.x, x.y, x.z)) != rank) continue;
      gauge_of.push_back(k);
      point_of.push_back(p);
      points.push_back(x);
    }
  }
  std::vector<Sampled> mine(points.size());
  if (!points.empty()) {
    ParticleSpans spans;
    spans.id = s.id;
    spans.type = s.type;
    spans.pos = s.pos;
    spans.vel = s.vel;
    spans.rho = s.rho;
    spans.mass = masses_;
    const ParticleSampler sampler(spans, settings_);
    const std::vector<PointSample> samples = sampler.sample(points);
    for (std::size_t k = 0; k < points.size(); ++k) {
      Sampled& m = mine[k];
      m.gauge = gauge_of[k];
      m.point = point_of[k];
      m.kcorr = samples[k].kcorr;
      m.mass = samples[k].mass;
      for (int c = 0; c < 3; ++c) m.vel[c] = samples[k].vel[c];
      m.rho = samples[k].rho;
      m.press = samples[k].press;
    }
  }
  const std::vector<Sampled> all = ranks.gather_to_root(std::span<const Sampled>(mine));
  std::vector<WallLoad> loads;
  if (!targets.empty()) loads = sum_wall_loads(s, ace, materials, targets, ranks);
  // maxz and flow: over the owned rows (each particle once), a maximum and a count.
  std::vector<double> top(particle_gauges.size(), -std::numeric_limits<double>::infinity());
  std::vector<std::uint64_t> beyond(particle_gauges.size(), 0);
  if (!particle_gauges.empty()) {
    const std::span<const double> pos(s.pos.data(), 3 * s.owned);
    const std::span<const std::uint8_t> type(s.type.data(), s.owned);
    for (std::size_t q = 0; q < particle_gauges.size(); ++q) {
      const GaugeDef& g = gauges_[particle_gauges[q]].def;
      if (g.kind == GaugeDef::Kind::kMaxz)
        top[q] = column_max_z(pos, type, {g.point0, g.height, g.dist_limit}, settings_.dim);
      else if (g.kind == GaugeDef::Kind::kRunup)
        top[q] = runup_along(pos, type, {g.point0, g.point2, g.dist_limit}, settings_.dim);
      else
        beyond[q] = count_beyond(pos, type, {g.point, g.normal});
    }
    ranks.max(std::span<double>(top));
    ranks.sum(std::span<std::uint64_t>(beyond));
  }
  for (std::size_t k : due) {
    Gauge& g = gauges_[k];
    while (g.next_compute <= t * (1 + 1e-12)) {
      if (g.def.timing.compute_dt <= 0) {
        g.next_compute = t * (1 + 1e-12) + 1e-300;  // every step
        break;
      }
      g.next_compute += g.def.timing.compute_dt;
    }
  }
  if (rank != 0) return;
  for (std::size_t k : due) {
    Gauge& g = gauges_[k];
    std::vector<PointSample> samples(g.points.size());
    for (const Sampled& m : all) {
      if (m.gauge != k) continue;
      PointSample& p = samples[m.point];
      p.kcorr = m.kcorr;
      p.mass = m.mass;
      for (int c = 0; c < 3; ++c) p.vel[c] = m.vel[c];
      p.rho = m.rho;
      p.press = m.press;
    }
    const GaugeTiming& tm = g.def.timing;
    if (!tm.output || t < tm.output_start || t > tm.output_end || t < g.next_output * (1 - 1e-12))
      continue;
    while (g.next_output <= t * (1 + 1e-12)) {
      if (tm.output_dt <= 0) break;
      g.next_output += tm.output_dt;
    }
    std::string row = number(t);
    const auto measured =
        std::find(particle_gauges.begin(), particle_gauges.end(), k) - particle_gauges.begin();
    if (g.def.kind == GaugeDef::Kind::kMaxz) {
      const double z = top[measured];
      row += "," + number(std::isfinite(z) ? z : g.def.point0.z);
    } else if (g.def.kind == GaugeDef::Kind::kRunup) {
      const Vec3 tip = runup_point({g.def.point0, g.def.point2, g.def.dist_limit}, top[measured]);
      row += "," + number(tip.x) + "," + number(tip.y) + "," + number(tip.z);
    } else if (g.def.kind == GaugeDef::Kind::kFlow) {
      const double volume =
          static_cast<double>(beyond[measured]) * (masses_[3] / settings_.eos.rho0);
      if (std::isnan(g.first_volume)) g.first_volume = volume;
      const double rate = std::isnan(g.last_time) || !(t > g.last_time)
                              ? std::numeric_limits<double>::quiet_NaN()
                              : (volume - g.last_volume) / (t - g.last_time);
      row += "," + number(volume) + "," + number(volume - g.first_volume) + "," + number(rate);
      g.last_volume = volume;
      g.last_time = t;
    } else if (g.def.kind == GaugeDef::Kind::kForce) {
      const std::size_t at =
          std::find(force_gauges.begin(), force_gauges.end(), k) - force_gauges.begin();
      row = force_gauge_row(t, loads[at]);
    } else if (g.def.kind == GaugeDef::Kind::kVelocity) {
      for (int c = 0; c < 3; ++c) row += "," + number(samples[0].vel[c]);
    } else {
      std::vector<double> mass(samples.size());
      for (std::size_t p = 0; p < samples.size(); ++p) mass[p] = samples[p].mass;
      const SurfacePoint sp = surface_from_masses(g.points, mass, g.def.mass_limit);
      row +=
          "," + number(sp.position.x) + "," + number(sp.position.y) + "," + number(sp.position.z);
    }
    g.rows.push_back(std::move(row));
  }
}

void GaugeSet::write(const std::string& rundir) const {
  if (gauges_.empty()) return;
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(rundir) / "gauges";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir.string(), "cannot create the directory: " + ec.message());
  for (const Gauge& g : gauges_) {
    if (!g.def.timing.output) continue;
    std::string text = header(g.def, settings_.dim) + "\n";
    for (const std::string& r : g.rows) text += r + "\n";
    write_file_atomically((dir / (g.def.name + ".csv")).string(), text);
  }
}

void GaugeSet::resume(const std::string& rundir, double t_previous) {
  namespace fs = std::filesystem;
  for (Gauge& g : gauges_) {
    const fs::path file = fs::path(rundir) / "gauges" / (g.def.name + ".csv");
    std::ifstream in(file);
    std::string line;
    bool first = true;
    double last_row = -std::numeric_limits<double>::infinity();
    while (in && std::getline(in, line)) {
      if (first) {
        first = false;
        continue;  // the header
      }
      if (line.empty()) continue;
      const double time = std::strtod(line.c_str(), nullptr);
      if (time <= t_previous) {
        g.rows.push_back(line);
        last_row = time;
        if (g.def.kind == GaugeDef::Kind::kFlow) {
          // time, beyond, crossed, discharge: the flow's state is its first and last volume.
          const char* at = std::strchr(line.c_str(), ',');
          const double volume = at ? std::strtod(at + 1, nullptr) : std::nan("");
          if (std::isnan(g.first_volume)) g.first_volume = volume;
          g.last_volume = volume;
          g.last_time = time;
        }
      }
    }
    // The schedule as the uninterrupted run had it when it wrote the checkpoint: every compute
    // time up to the start of the checkpoint's step was used.
    const GaugeTiming& tm = g.def.timing;
    if (tm.compute_dt > 0)
      while (g.next_compute <= t_previous * (1 + 1e-12)) g.next_compute += tm.compute_dt;
    else
      g.next_compute = t_previous * (1 + 1e-12) + 1e-300;
    if (tm.output_dt > 0 && std::isfinite(last_row))
      while (g.next_output <= last_row * (1 + 1e-12)) g.next_output += tm.output_dt;
  }
}

}  // namespace sph::solver
