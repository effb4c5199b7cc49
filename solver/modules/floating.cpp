// Floating bodies (<casedef><floatings>, solver/floating/rigid_body.hpp): each body's particles
// get a material of their own (their mass, the fluid's force computed on them); after each
// pass the body's force and torque are summed from them, on a fixed-point grid so that the
// sums are the same bits for any number of ranks and threads (solver/floating/exact_sum.hpp);
// after each stage of the integrator the body is advanced as the fluid is and its particles
// moved rigidly with it (under mDBC their normals turn with it). The bodies' state goes into
// the checkpoint; RUNDIR/floating/mkMK.csv gets a row per body at every output.

#include <omp.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/part_names.hpp"
#include "solver/floating/contact.hpp"
#include "solver/floating/exact_sum.hpp"
#include "solver/floating/rigid_body.hpp"
#include "solver/modules/modules.hpp"

namespace sph::solver {
namespace {

constexpr auto kFloatingType = static_cast<std::uint8_t>(ParticleType::kFloating);
constexpr int kStateSize = 19;  ///< doubles per body in the checkpoint

struct Body {
  const FloatingDef* def = nullptr;
  std::uint16_t mk = 0;
  std::uint8_t material = 0;
  std::uint64_t count = 0;
  double masspart = 0;
  RigidBody dynamics;
  BodyState state;    ///< the pose the particles are at
  BodyState start;    ///< at the start of the step (Symplectic: n)
  BodyLoads loads;    ///< the fluid's, from the last pass
  BodyLoads contact;  ///< the contacts', from the last pass (RigidAlgorithm 2)
  int contact_material = -1;
  std::vector<std::string> rows;  ///< floating/mkMK.csv
  double max_speed = 0;
  /// RigidAlgorithm 2: the mass a tangential push at the body's surface meets at least,
  /// 1 / (1 / M + R^2 / I_min) (the body turns as well as slides): the friction's damper.
  double contact_mass = 0;
};

void put(std::vector<double>& v, const Vec3& a) {
  v.insert(v.end(), {a.x, a.y, a.z});
}
Vec3 take(const double*& p) {
  const Vec3 v{p[0], p[1], p[2]};
  p += 3;
  return v;
}

std::string csv_header() {
  return "time;cx;cy;cz;vx;vy;vz;wx;wy;wz;roll;pitch;yaw;qw;qx;qy;qz;fx;fy;fz;tx;ty;tz;cfx;cfy;"
         "cfz;ctx;cty;ctz";
}

/// The shortest text that reads back as `v` (the time column: a restart compares it).
std::string exact_text(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

BodyLoads operator+(const BodyLoads& a, const BodyLoads& b) {
  return {a.force + b.force, a.torque + b.torque};
}

class FloatingModule final : public StepModule {
 public:
  explicit FloatingModule(const Run& run) : dem_(run.case_def.parameters.rigid_algorithm == 2) {}

  /// RigidAlgorithm 2 reads the fixed walls' normals (gencase writes them): their surfaces.
  std::vector<Field> fields() const override {
    if (dem_) return {Field::normal};
    return {};
  }

  void load(Run& run, const Checkpoint* restart) override {
    const CaseDef& c = run.case_def;
    MaterialTable& table = run.interactor->materials();
    const Material& standard = table[MaterialTable::kFloating];
    body_of_.fill(-1);
    for (const FloatingDef& f : c.floatings) {
      const std::string where = run.case_path + ":" + std::to_string(f.line) + " <floating>";
      if (!f.masspart || !f.massbody || !f.center || !f.inertia)
        throw InputError(
            {run.case_path, f.line, "floating"},
            "floating mkbound=" + std::to_string(f.mkbound) + " lacks its mass, centre or inertia",
            "run gencase on the case: it computes them from the body's particles "
            "and writes them into the run directory's case.xml");
      Material m = standard;
      m.name = "floating mkbound " + std::to_string(f.mkbound);
      m.mass = *f.masspart;
      m.accelerated = true;
      const std::uint8_t index = table.add(m);
      const auto mk = static_cast<std::uint16_t>(f.mkbound + c.mkfluid_count + 1);
      table.assign_mk(mk, index);
      body_of_[index] = static_cast<int>(bodies_.size());
      bodies_.push_back(
          Body{&f,
               mk,
               index,
               0,
               *f.masspart,
               RigidBody(f, *f.massbody, *f.inertia, run.constants.dim, c.constants.gravity),
               {},
               {},
               {},
               {},
               -1,
               {},
               0});
    }
    // Every floating particle belongs to a body and every body has particles.
    const ParticleState& s = run.state;
    std::vector<std::uint64_t> counts(bodies_.size() + 1, 0);
    for (std::size_t r = 0; r < s.owned; ++r) {
      int b = -1;
      for (std::size_t k = 0; k < bodies_.size(); ++k)
        if (bodies_[k].mk == s.mk[r]) b = static_cast<int>(k);
      if (b >= 0 && s.type[r] != kFloatingType) b = -1;
      if (b < 0 && s.type[r] != kFloatingType) continue;
      ++counts[b < 0 ? bodies_.size() : static_cast<std::size_t>(b)];
    }
    run.peers.sum(std::span<std::uint64_t>(counts));
    if (counts.back() > 0)
      throw InputError({run.initial_path, 0, "type"},
                       std::to_string(counts.back()) +
                           " floating particles (type 2) belong to no <floating> of the case",
                       "run gencase again on the case: initial.h5 and case.xml disagree");
    std::vector<std::uint64_t> terms;
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      Body& b = bodies_[k];
      b.count = counts[k];
      if (b.count == 0)
        throw InputError({run.case_path, b.def->line, "floating"},
                         "floating mkbound=" + std::to_string(b.def->mkbound) +
                             " has no floating particles in the particle file",
                         "run gencase again on the case, or remove the <floating>");
      for (int i = 0; i < 6; ++i) terms.push_back(b.count);
    }
    sums_.emplace(std::move(terms));
    if (restart) {
      const auto saved = restart->modules.find("floating");
      if (saved == restart->modules.end() || saved->second.size() != kStateSize * bodies_.size())
        throw IoError(run.options.rundir + "/checkpoint.h5",
                      "the checkpoint holds no state for the case's " +
                          std::to_string(bodies_.size()) +
                          " floating bodies: restart only from a checkpoint of this case");
      const double* p = saved->second.data();
      for (Body& b : bodies_) {
        b.state.center = take(p);
        b.state.velocity = take(p);
        b.state.omega = take(p);
        b.state.orientation = {p[0], p[1], p[2], p[3]};
        p += 4;
        b.state.velocity_prev = take(p);
        b.state.omega_prev = take(p);
      }
    } else {
      for (Body& b : bodies_) b.state = b.dynamics.initial(*b.def->center, run.time);
    }
    ft_pause_ = c.parameters.ft_pause;
    if (dem_) {
      ParticleState& st = run.state;
      const int lacking = run.peers.max(st.owned > 0 && st.normal.size() != 3 * st.owned ? 1 : 0);
      if (lacking)
        throw IoError(
            run.options.restart ? run.options.rundir + "/checkpoint.h5" : run.initial_path,
            "RigidAlgorithm 2 (DEM) needs the walls' normals and the file holds none: "
            "run gencase again on the case (it writes them for DEM cases)");
      st.set_has(Field::normal, true);
      set_up_contacts(run);
    }
  }

  void start(Run& run) override {
    // The halo's walls bring their normals (after mDBC's module, which may have said no).
    if (dem_ && run.halo) run.halo->carry(Field::normal, true);
    // The --floating-dt schedule, as the uninterrupted run adds it up.
    if (run.options.floating_dt > 0)
      while (next_row_ <= run.time * (1 + 1e-12)) next_row_ += run.options.floating_dt;
    if (run.options.restart) {
      for (Body& b : bodies_) resume(b, run.options.rundir, run.time);
      return;
    }
    if (run.time < ft_pause_)
      for (Body& b : bodies_) b.state.velocity = b.state.omega = Vec3{};
    // The particles start with the body's velocity field.
    std::vector<BodyState> same;
    for (const Body& b : bodies_) same.push_back(b.state);
    move(run, same);
  }

  /// A body stays inside the simulation domain or the run stops (its particles would leave
  /// the cell grid, and the fluid's exclusion does not take boundary particles). Collective.
  void before_step(Run& run) override {
    const SimulationDomain& d = run.case_def.domain;
    const ParticleState& s = run.state;
    std::vector<std::uint64_t> out(bodies_.size(), 0);
    const int axes = run.constants.dim == 2 ? 2 : 3;
    for (std::size_t r = 0; r < s.owned; ++r) {
      const int b = body_of_[s.material[r]];
      if (b < 0) continue;
      for (int k = 0; k < axes; ++k) {
        const int a = axes == 2 ? 2 * k : k;  // x and z in 2D
        const double x = s.pos[3 * r + a];
        if (x < d.posmin[a].absolute || x > d.posmax[a].absolute) {
          ++out[static_cast<std::size_t>(b)];
          break;
        }
      }
    }
    run.peers.sum(std::span<std::uint64_t>(out));
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      if (out[b] > 0)
        throw InputError(
            {run.case_path, bodies_[b].def->line, "floating"},
            format_text("floating mkbound=%d left the simulation domain at t %.6g s (%llu of its "
                        "%llu particles outside)",
                        bodies_[b].def->mkbound, run.time, static_cast<unsigned long long>(out[b]),
                        static_cast<unsigned long long>(bodies_[b].count)),
            "widen <simulationdomain> or keep the body inside the tank; the last part and "
            "floating/mkMK.csv show where it went");
  }

  void after_pass(Run& run, int pass) override {
    const std::vector<std::uint32_t> rows = body_rows(run.state);
    sum_loads(run, rows);
    if (dem_) sum_contacts(run, pass, rows);
  }

  void before_update(Run&, Stage stage, double dt) override {
    dt_ = stage == Stage::kPredictor ? 2 * dt : dt;  // the predictor's is dt / 2, exactly
  }

  void after_update(Run& run, Stage stage, double t0, double) override {
    // FtPause: the bodies are held at rest until then (the fluid's loads still computed).
    if (run.time < ft_pause_) return;
    std::vector<BodyState> next;
    for (Body& b : bodies_) {
      switch (stage) {
        case Stage::kPredictor:
          b.start = b.state;
          next.push_back(b.dynamics.predictor(b.start, b.loads + b.contact, dt_, t0));
          step_start_ = t0;
          break;
        case Stage::kCorrector:
          next.push_back(
              b.dynamics.corrector(b.start, b.state, b.loads + b.contact, dt_, step_start_));
          break;
        case Stage::kVerlet: {
          const bool euler = (run.verlet_counter + 1) % run.case_def.parameters.verlet_steps == 0;
          next.push_back(b.dynamics.verlet(b.state, b.loads + b.contact, dt_, euler, t0));
          break;
        }
      }
    }
    move(run, next);
  }

  void after_step(Run& run) override {
    for (Body& b : bodies_) b.max_speed = std::max(b.max_speed, norm(b.state.velocity));
    // --floating-dt: rows between the outputs (written with the next output).
    const double every = run.options.floating_dt;
    if (every > 0 && run.time >= next_row_ * (1 - 1e-12)) {
      add_rows(run.time);
      while (next_row_ <= run.time * (1 + 1e-12)) next_row_ += every;
    }
  }

  void at_output(Run& run) override {
    add_rows(run.time);
    if (run.rank != 0) return;
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(run.options.rundir) / "floating";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw IoError(dir.string(), "cannot create the directory: " + ec.message());
    for (const Body& b : bodies_) {
      std::string text = csv_header() + "\n";
      for (const std::string& r : b.rows) text += r + "\n";
      write_file_atomically(csv_path(run.options.rundir, b), text);
    }
  }

  void save(const Run&, Checkpoint& c) const override {
    std::vector<double>& v = c.modules["floating"];
    v.clear();
    for (const Body& b : bodies_) {
      put(v, b.state.center);
      put(v, b.state.velocity);
      put(v, b.state.omega);
      v.insert(v.end(), {b.state.orientation.w, b.state.orientation.x, b.state.orientation.y,
                         b.state.orientation.z});
      put(v, b.state.velocity_prev);
      put(v, b.state.omega_prev);
    }
  }

  void describe(const Run&, std::vector<std::string>& lines) const override {
    for (const Body& b : bodies_) {
      const FloatingDef& f = *b.def;
      lines.push_back(format_text(
          "Floating: mkbound %d (mk %u), %llu particles, mass %.6g kg, centre (%.6g, %.6g, "
          "%.6g), inertia diagonal (%.6g, %.6g, %.6g) kg m^2, translation %d%d%d, rotation "
          "%d%d%d",
          f.mkbound, static_cast<unsigned>(b.mk), static_cast<unsigned long long>(b.count),
          b.dynamics.mass(), f.center->x, f.center->y, f.center->z, (*f.inertia)[0],
          (*f.inertia)[4], (*f.inertia)[8], f.translation_dof[0], f.translation_dof[1],
          f.translation_dof[2], f.rotation_dof[0], f.rotation_dof[1], f.rotation_dof[2]));
    }
    if (ft_pause_ > 0)
      lines.push_back(format_text("Floating: held at rest until FtPause %.6g s", ft_pause_));
    if (dem_)
      lines.push_back(format_text(
          "Floating: DEM contact (RigidAlgorithm 2) between bodies and with the walls: Hertz with "
          "the damping of each pair's restitution, Coulomb friction; %zu contact materials",
          contacts_->size()));
  }

  void report(Run&, RunSummary& summary) override {
    for (const Body& b : bodies_) {
      FloatingFigures f;
      f.mkbound = b.def->mkbound;
      f.center = {b.state.center.x, b.state.center.y, b.state.center.z};
      const Vec3 d = b.state.center - *b.def->center;
      f.displacement = norm(d);
      const Vec3 angles = euler_angles(b.state.orientation);
      f.angles_deg = {angles.x * 180 / M_PI, angles.y * 180 / M_PI, angles.z * 180 / M_PI};
      f.max_speed = b.max_speed;
      summary.floating.push_back(f);
    }
  }

 private:
  static std::string csv_path(const std::string& rundir, const Body& b) {
    return (std::filesystem::path(rundir) / floating_series_name(b.mk)).string();
  }

  std::string csv_row(double time, const Body& b) const {
    const BodyState& s = b.state;
    const Vec3 a = euler_angles(s.orientation);
    const double deg = 180 / M_PI;
    char line[1400];
    std::snprintf(line, sizeof line,
                  "%s;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.12g;%.12g;"
                  "%.12g;%.12g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g",
                  exact_text(time).c_str(), s.center.x, s.center.y, s.center.z, s.velocity.x,
                  s.velocity.y, s.velocity.z, s.omega.x, s.omega.y, s.omega.z, a.x * deg, a.y * deg,
                  a.z * deg, s.orientation.w, s.orientation.x, s.orientation.y, s.orientation.z,
                  b.loads.force.x, b.loads.force.y, b.loads.force.z, b.loads.torque.x,
                  b.loads.torque.y, b.loads.torque.z, b.contact.force.x, b.contact.force.y,
                  b.contact.force.z, b.contact.torque.x, b.contact.torque.y, b.contact.torque.z);
    return line;
  }

  /// A row of each body at `time`, unless it has one there already.
  void add_rows(double time) {
    for (Body& b : bodies_) {
      const std::string row = csv_row(time, b);
      if (!b.rows.empty() &&
          b.rows.back().substr(0, b.rows.back().find(';')) == row.substr(0, row.find(';')))
        continue;
      b.rows.push_back(row);
    }
  }

  /// The rows the uninterrupted run had written up to the checkpoint's time.
  void resume(Body& b, const std::string& rundir, double time) {
    std::ifstream in(csv_path(rundir, b));
    std::string line;
    bool first = true;
    while (in && std::getline(in, line)) {
      if (first || line.empty()) {
        first = false;
        continue;
      }
      if (std::strtod(line.c_str(), nullptr) <= time) b.rows.push_back(line);
    }
  }

  /// The owned rows of the bodies' particles, in row order (found in parallel), once per pass
  /// for the loads and the contacts.
  std::vector<std::uint32_t> body_rows(const ParticleState& s) const {
    std::vector<std::uint32_t> rows;
    const std::int64_t n = static_cast<std::int64_t>(s.owned);
#pragma omp parallel
    {
      std::vector<std::uint32_t> mine;
#pragma omp for schedule(static) nowait
      for (std::int64_t r = 0; r < n; ++r)
        if (body_of_[s.material[static_cast<std::size_t>(r)]] >= 0)
          mine.push_back(static_cast<std::uint32_t>(r));
#pragma omp critical(floating_rows)
      rows.insert(rows.end(), mine.begin(), mine.end());
    }
    std::sort(rows.begin(), rows.end());
    return rows;
  }

  /// Each body's force and torque about its centre from its particles' accelerations (the
  /// fluid's force per unit mass, gravity excluded), the same bits on any partition.
  void sum_loads(Run& run, const std::vector<std::uint32_t>& rows) {
    const ParticleState& s = run.state;
    const float* ace = run.derivatives.ace.data();
    ExactSum& e = *sums_;
    const auto terms = [&](std::int64_t r, int b, double out[6]) {
      const Body& body = bodies_[static_cast<std::size_t>(b)];
      const std::size_t k = static_cast<std::size_t>(r);
      const Vec3 f = Vec3{ace[3 * k], ace[3 * k + 1], ace[3 * k + 2]} * body.masspart;
      const Vec3 d = Vec3{s.pos[3 * k], s.pos[3 * k + 1], s.pos[3 * k + 2]} - body.state.center;
      const Vec3 t = cross(d, f);
      out[0] = f.x, out[1] = f.y, out[2] = f.z, out[3] = t.x, out[4] = t.y, out[5] = t.z;
    };
    std::vector<double> values(6 * rows.size());
    std::vector<double>& maxima = e.maxima();
    std::fill(maxima.begin(), maxima.end(), 0.0);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const int b = body_of_[s.material[rows[k]]];
      double* v = values.data() + 6 * k;
      terms(rows[k], b, v);
      for (int i = 0; i < 6; ++i) maxima[6 * b + i] = std::max(maxima[6 * b + i], std::fabs(v[i]));
    }
    e.fix_grid(run.peers);
    std::vector<std::int64_t>& sums = e.sums();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const int b = body_of_[s.material[rows[k]]];
      for (int i = 0; i < 6; ++i) sums[6 * b + i] += e.quantise(6 * b + i, values[6 * k + i]);
    }
    const std::vector<double> total = e.finish(run.peers);
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const double* t = total.data() + 6 * b;
      bodies_[b].loads = {{t[0], t[1], t[2]}, {t[3], t[4], t[5]}};
    }
  }

  /// RigidAlgorithm 2: every boundary mk the particles hold gets a material of its own (a copy
  /// of its type's: the same mass and equation of state), so that its contact material is
  /// known in the halo too; every body and wall needs one.
  void set_up_contacts(Run& run) {
    const CaseDef& c = run.case_def;
    // R^2 from the inertia, so that it is the same numbers after a restart: a box's corner,
    // (W^2 + H^2 + L^2) / 4 = 1.5 tr(I) / M (3 I_yy / M in the 2D plane); more than a sphere's
    // R^2 (1.8 R^2): an upper bound on the lever of a push at the surface.
    for (Body& b : bodies_) {
      const Mat3& in = *b.def->inertia;
      const double m = b.dynamics.mass();
      const bool flat = run.constants.dim == 2;
      const double i_min = flat ? in[4] : smallest_eigenvalue(in);
      const double r2 = flat ? 3 * in[4] / m : 1.5 * (in[0] + in[4] + in[8]) / m;
      b.contact_mass = 1.0 / (1.0 / m + r2 / i_min);
    }
    contacts_.emplace(c.contact_materials, run.constants.dp);
    contact_of_.fill(-1);
    const auto index_of = [&](const ContactMaterial* m) {
      for (std::size_t k = 0; k < c.contact_materials.size(); ++k)
        if (&c.contact_materials[k] == m) return static_cast<int>(k);
      return -1;
    };
    for (Body& b : bodies_) {
      b.contact_material = index_of(c.contact_material_of(b.def->mkbound));
      if (b.contact_material < 0)
        throw InputError({run.case_path, b.def->line, "floating"},
                         "RigidAlgorithm 2 (DEM): floating mkbound=" +
                             std::to_string(b.def->mkbound) + " has no contact material",
                         "give it property=\"..\" naming a <property> of <casedef><properties>");
      contact_of_[b.material] = b.contact_material;
    }
    // The walls' mk, from every rank's particles.
    std::vector<std::uint16_t> mine;
    const ParticleState& s = run.state;
    for (std::size_t r = 0; r < s.owned; ++r)
      if (s.type[r] == static_cast<std::uint8_t>(ParticleType::kFixed) ||
          s.type[r] == static_cast<std::uint8_t>(ParticleType::kMoving))
        if (std::find(mine.begin(), mine.end(), s.mk[r]) == mine.end()) mine.push_back(s.mk[r]);
    std::vector<std::uint16_t> walls = run.peers.all_gather(std::span<const std::uint16_t>(mine));
    std::sort(walls.begin(), walls.end());
    walls.erase(std::unique(walls.begin(), walls.end()), walls.end());
    MaterialTable& table = run.interactor->materials();
    for (std::uint16_t mk : walls) {
      const int mkbound = mk - c.mkfluid_count - 1;
      const int cm = index_of(c.contact_material_of(mkbound));
      if (cm < 0)
        throw InputError({run.case_path, 0, "properties"},
                         "RigidAlgorithm 2 (DEM): boundary mkbound " + std::to_string(mkbound) +
                             " has no contact material",
                         "link it to one in <casedef><properties><links> (<link mkbound=\"" +
                             std::to_string(mkbound) + "\" property=\"..\"/>)");
      const bool moving = c.is_moving_bound(mkbound);
      Material m = table[moving ? MaterialTable::kMoving : MaterialTable::kFixed];
      m.name += " mkbound " + std::to_string(mkbound);
      const std::uint8_t index = table.add(m);
      table.assign_mk(mk, index);
      contact_of_[index] = cm;
    }
  }

  static double body_mass(const Body& b) {
    return b.dynamics.mass();
  }
  static double turn_mass(const Body& b) {
    return b.contact_mass;
  }
  /// The effective mass of body b against partner p (another body, or the walls when p is the
  /// number of bodies), of the masses `mass` gives: m_b m_p / (m_b + m_p), or m_b.
  double pair_mass(int b, int p, double (*mass)(const Body&)) const {
    const double mb = mass(bodies_[static_cast<std::size_t>(b)]);
    if (p == static_cast<int>(bodies_.size())) return mb;
    const double mp = mass(bodies_[static_cast<std::size_t>(p)]);
    return mb * mp / (mb + mp);
  }

  /// Each body's contact force and torque (RigidAlgorithm 2) from its owned particles' overlaps
  /// with the particles of other bodies and of the walls (halo included), summed exactly; on
  /// pass 0 also the contacts' limit on the step (Run::dt_limit).
  void sum_contacts(Run& run, int pass, const std::vector<std::uint32_t>& rows) {
    const ParticleState& s = run.state;
    const std::size_t all = s.size(), nb = bodies_.size();
    const double dp = contacts_->dp();
    const double inf = std::numeric_limits<double>::infinity();
    // The friction's damper stops a slip in about two steps of the last dt (before the first
    // step, of the sound speed's: h / cs0).
    const double dt_ref =
        run.dt_previous > 0 ? run.dt_previous : run.constants.h / run.constants.cs;
    // The bodies' bounding box, grown by dp: what can touch them.
    std::array<double, 6> box{-inf, -inf, -inf, -inf, -inf, -inf};  // max x y z, max -x -y -z
    for (const std::size_t r : rows) {
      for (int a = 0; a < 3; ++a) {
        box[a] = std::max(box[a], s.pos[3 * r + a]);
        box[3 + a] = std::max(box[3 + a], -s.pos[3 * r + a]);
      }
    }
    run.peers.max(std::span<double>(box));
    const Vec3 lo{-box[3] - dp, -box[4] - dp, -box[5] - dp};
    const Vec3 hi{box[0] + dp, box[1] + dp, box[2] + dp};
    std::array<std::int64_t, 3> cells{};
    for (int a = 0; a < 3; ++a)
      cells[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>((hi[a] - lo[a]) / dp) + 1);
    const auto cell_of = [&](std::size_t r, std::array<std::int64_t, 3>& c) {
      for (int a = 0; a < 3; ++a) {
        const double x = s.pos[3 * r + a];
        if (x < lo[a] || x > hi[a]) return false;
        c[a] = std::min(cells[a] - 1, static_cast<std::int64_t>((x - lo[a]) / dp));
      }
      return true;
    };
    const auto key = [&](const std::array<std::int64_t, 3>& c) {
      return static_cast<std::uint64_t>(c[0] + cells[0] * (c[1] + cells[1] * c[2]));
    };
    std::vector<std::pair<std::uint64_t, std::uint32_t>> grid;
    for (std::size_t r = 0; r < all; ++r) {
      if (contact_of_[s.material[r]] < 0) continue;
      std::array<std::int64_t, 3> c{};
      if (cell_of(r, c)) grid.emplace_back(key(c), static_cast<std::uint32_t>(r));
    }
    std::sort(grid.begin(), grid.end());
    // The overlapping pairs (a an owned body particle), with the partner: a body or the walls.
    struct Touch {
      std::uint32_t a, b;
      int body, partner;
      bool plane;  ///< with the flat surface of fixed wall particle b
    };
    std::vector<Touch> touches;
    const double dp2 = dp * dp, reach2 = 2.25 * dp2;
    const bool planes = s.has(Field::normal);
    const auto fixed_wall = static_cast<std::uint8_t>(ParticleType::kFixed);
    for (const std::size_t r : rows) {
      const int b = body_of_[s.material[r]];
      std::array<std::int64_t, 3> c{};
      if (!cell_of(r, c)) continue;
      // The nearest fixed wall particle with a normal (ties to the smaller id: the same on any
      // partition) gives the wall's plane.
      std::size_t wall = all;
      double wall_r2 = reach2;
      for (std::int64_t dz = -2; dz <= 2; ++dz)
        for (std::int64_t dy = -2; dy <= 2; ++dy)
          for (std::int64_t dx = -2; dx <= 2; ++dx) {
            const std::array<std::int64_t, 3> n{c[0] + dx, c[1] + dy, c[2] + dz};
            if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= cells[0] || n[1] >= cells[1] ||
                n[2] >= cells[2])
              continue;
            const bool near = std::max({dx, dy, dz}) <= 1 && std::min({dx, dy, dz}) >= -1;
            const std::uint64_t k = key(n);
            auto it = std::lower_bound(grid.begin(), grid.end(), std::make_pair(k, 0u));
            for (; it != grid.end() && it->first == k; ++it) {
              const std::size_t j = it->second;
              const int other = body_of_[s.material[j]];
              if (other == b) continue;
              double r2 = 0;
              for (int a = 0; a < 3; ++a) {
                const double d = s.pos[3 * r + a] - s.pos[3 * j + a];
                r2 += d * d;
              }
              const bool flat =
                  planes && s.type[j] == fixed_wall &&
                  (s.normal[3 * j] != 0 || s.normal[3 * j + 1] != 0 || s.normal[3 * j + 2] != 0);
              if (flat) {
                if (r2 < wall_r2 || (r2 == wall_r2 && wall < all && s.id[j] < s.id[wall])) {
                  wall = j;
                  wall_r2 = r2;
                }
                continue;
              }
              if (!near || r2 >= dp2) continue;
              touches.push_back({static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(j), b,
                                 other < 0 ? static_cast<int>(nb) : other, false});
            }
          }
      if (wall < all) {
        const float* nj = s.normal.data() + 3 * wall;
        const Vec3 normal{nj[0], nj[1], nj[2]};
        const Vec3 unit = normal / norm(normal);
        const Vec3 surface =
            Vec3{s.pos[3 * wall], s.pos[3 * wall + 1], s.pos[3 * wall + 2]} + normal * 0.5;
        const double d =
            dot(Vec3{s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2]} - surface, unit);
        if (d < 0.5 * dp)
          touches.push_back({static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(wall), b,
                             static_cast<int>(nb), true});
      }
    }
    // Contacts per pair of partners, over all ranks: they share the pair's effective mass.
    std::vector<std::uint64_t> count(nb * (nb + 1), 0);
    for (const Touch& t : touches) ++count[t.body * (nb + 1) + t.partner];
    run.peers.sum(std::span<std::uint64_t>(count));
    std::vector<std::uint64_t> terms;
    for (std::size_t b = 0; b < nb; ++b) {
      std::uint64_t n = 0;
      for (std::size_t p = 0; p <= nb; ++p) n += count[b * (nb + 1) + p];
      for (int i = 0; i < 6; ++i) terms.push_back(n);
    }
    ExactSum sum(std::move(terms));
    std::vector<double> values(6 * touches.size());
    // Per pair: the largest stiffness and normal force (maxima are exact on any partition).
    std::vector<double> largest(2 * nb * (nb + 1), 0.0);
    for (std::size_t k = 0; k < touches.size(); ++k) {
      const Touch& t = touches[k];
      const Body& body = bodies_[t.body];
      const double m_pair = pair_mass(t.body, t.partner, body_mass);
      const std::size_t slot = t.body * (nb + 1) + t.partner;
      const Vec3 pa{s.pos[3 * t.a], s.pos[3 * t.a + 1], s.pos[3 * t.a + 2]};
      const Vec3 pb{s.pos[3 * t.b], s.pos[3 * t.b + 1], s.pos[3 * t.b + 2]};
      const Vec3 va{s.vel[3 * t.a], s.vel[3 * t.a + 1], s.vel[3 * t.a + 2]};
      const Vec3 vb{s.vel[3 * t.b], s.vel[3 * t.b + 1], s.vel[3 * t.b + 2]};
      const ContactPair& pair =
          contacts_->pair(static_cast<std::size_t>(contact_of_[s.material[t.a]]),
                          static_cast<std::size_t>(contact_of_[s.material[t.b]]));
      const double m_eff = m_pair / static_cast<double>(count[slot]);
      const double m_slip = pair_mass(t.body, t.partner, turn_mass);
      const double c_t = m_slip / static_cast<double>(count[slot]) / dt_ref;
      ContactForce f;
      if (t.plane) {
        const float* nj = s.normal.data() + 3 * t.b;
        const Vec3 normal{nj[0], nj[1], nj[2]};
        const Vec3 unit = normal / norm(normal);
        f = contacts_->plane_force(pair, unit, dot(pa - (pb + normal * 0.5), unit), va - vb, m_eff,
                                   c_t);
      } else {
        f = contacts_->force(pair, pa - pb, va - vb, m_eff, c_t);
      }
      const Vec3 torque = cross(pa - body.state.center, f.force);
      double* v = values.data() + 6 * k;
      v[0] = f.force.x, v[1] = f.force.y, v[2] = f.force.z;
      v[3] = torque.x, v[4] = torque.y, v[5] = torque.z;
      for (int i = 0; i < 6; ++i)
        sum.maxima()[6 * t.body + i] = std::max(sum.maxima()[6 * t.body + i], std::fabs(v[i]));
      largest[2 * slot] = std::max(largest[2 * slot], f.stiffness);
      largest[2 * slot + 1] = std::max(largest[2 * slot + 1], f.normal);
    }
    sum.fix_grid(run.peers);
    for (std::size_t k = 0; k < touches.size(); ++k)
      for (int i = 0; i < 6; ++i)
        sum.sums()[6 * touches[k].body + i] +=
            sum.quantise(6 * touches[k].body + i, values[6 * k + i]);
    const std::vector<double> total = sum.finish(run.peers);
    for (std::size_t b = 0; b < nb; ++b) {
      const double* t = total.data() + 6 * b;
      bodies_[b].contact = {{t[0], t[1], t[2]}, {t[3], t[4], t[5]}};
    }
    if (pass != 0) return;
    // The step: at least 20 steps per contact period of the pair's stiffest state (all its
    // contacts as stiff as the stiffest).
    run.peers.max(std::span<double>(largest));
    double limit = inf;
    for (std::size_t b = 0; b < nb; ++b)
      for (std::size_t p = 0; p <= nb; ++p) {
        const std::size_t slot = b * (nb + 1) + p;
        if (count[slot] == 0) continue;
        const double m_pair = pair_mass(static_cast<int>(b), static_cast<int>(p), body_mass);
        const double n = static_cast<double>(count[slot]);
        if (largest[2 * slot] > 0)
          limit = std::min(limit, M_PI * std::sqrt(m_pair / (n * largest[2 * slot])) / 20);
      }
    run.dt_limit = limit;
  }

  /// Moves each body's owned particles rigidly from its pose now to `next`, with the body's
  /// velocity field, and its normals under mDBC; `next` becomes the pose.
  void move(Run& run, const std::vector<BodyState>& next) {
    std::vector<Mat3> turn(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      turn[b] = rotation_matrix(
          normalised(multiply(next[b].orientation, conjugate(bodies_[b].state.orientation))));
    ParticleState& s = run.state;
    const std::int64_t n = static_cast<std::int64_t>(s.owned);
    float* normal = s.has(Field::normal) ? s.normal.data() : nullptr;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const std::size_t r = static_cast<std::size_t>(i);
      const int b = body_of_[s.material[r]];
      if (b < 0) continue;
      const BodyState& from = bodies_[static_cast<std::size_t>(b)].state;
      const BodyState& to = next[static_cast<std::size_t>(b)];
      const Mat3& m = turn[static_cast<std::size_t>(b)];
      const Vec3 d = times(m, Vec3{s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2]} - from.center);
      const Vec3 v = to.velocity + cross(to.omega, d);
      for (int c = 0; c < 3; ++c) {
        s.pos[3 * r + c] = to.center[c] + d[c];
        s.vel[3 * r + c] = static_cast<float>(v[c]);
      }
      if (normal) {
        const Vec3 nr = times(m, Vec3{normal[3 * r], normal[3 * r + 1], normal[3 * r + 2]});
        for (int c = 0; c < 3; ++c) normal[3 * r + c] = static_cast<float>(nr[c]);
      }
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) bodies_[b].state = next[b];
  }

  bool dem_;
  std::vector<Body> bodies_;
  std::optional<ContactModel> contacts_;
  /// RigidAlgorithm 2: each material's contact material (-1 for fluids), walls by mk.
  std::array<int, MaterialTable::kMaxMaterials> contact_of_{};
  std::array<int, MaterialTable::kMaxMaterials> body_of_{};
  std::optional<ExactSum> sums_;
  double ft_pause_ = 0, dt_ = 0, next_row_ = 0;
  double step_start_ = 0;  ///< the step's t (the predictor's t0), for the corrector's series
};

}  // namespace

std::unique_ptr<StepModule> make_floating_module(const Run& run) {
  const CaseDef& c = run.case_def;
  if (c.floatings.empty()) return nullptr;
  const SourceLocation at{run.case_path, c.floatings.front().line, "floating"};
  if (c.parameters.rigid_algorithm == 3)
    throw InputError(at, "RigidAlgorithm 3 (Project Chrono) is not supported yet",
                     "use RigidAlgorithm 2 (DEM contact between the bodies and with the walls) "
                     "or 1 (no contact)");
  if (run.mdbc() && c.parameters.slip_mode != 1)
    throw InputError(at,
                     "floating bodies with mDBC SlipMode " +
                         std::to_string(c.parameters.slip_mode) + " are not supported yet",
                     "use SlipMode 1 or Boundary 1 (DBC)");
  return std::make_unique<FloatingModule>(run);
}

}  // namespace sph::solver
