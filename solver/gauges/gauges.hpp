#pragma once
// Run-time gauges (the <special><gauges> section of the case, DualSPHysics's format): swl
// (the free surface along a line: a water level or a front) and velocity (at a point),
// computed during the run with the interpolation of measuretool (libsph/sampling); maxz (the
// highest fluid particle near a vertical line), runup (how far up a line along a slope the water
// reaches) and flow (the fluid beyond a section: overtopping and discharge), from the particles
// themselves (libsph/sampling/particle_measures.hpp, as
// measuretool's --maxz and --flow); and force (the fluid's force and moment on boundary mk,
// solver/gauges/wall_loads.hpp, the numbers computeforces gives on the parts); each written to
// RUNDIR/gauges/NAME.csv.
//
// Timing, per gauge (each element may override <default>): computedt (default TimeOut),
// computetime start/end, output (default true here; DualSPHysics's default is false),
// outputdt (default TimeOut), outputtime start/end. A gauge is computed at the start of the
// first step whose time reaches its next compute time, from the particles at that time, so on
// the same particles measuretool gives the same bits.
//
// Under MPI each sample point is computed by the rank owning its block, which holds every
// particle within 2h of it (its owned particles and the halo); the samples are gathered on
// rank 0, which writes the files. The sums run in particle-id order (libsph/sampling), so the
// results are the same for any number of ranks.

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "case/case_def.hpp"
#include "core/vec3.hpp"
#include "io/particle_arrays.hpp"
#include "sampling/free_surface.hpp"
#include "sampling/sample_types.hpp"
#include "solver/gauges/wall_loads.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/ranks.hpp"
#include "solver/physics/materials.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

struct GaugeTiming {
  double compute_dt = 0, compute_start = 0, compute_end = std::numeric_limits<double>::infinity();
  bool output = true;
  double output_dt = 0, output_start = 0, output_end = std::numeric_limits<double>::infinity();
};

struct GaugeDef {
  enum class Kind { kSwl, kVelocity, kForce, kMaxz, kFlow, kRunup } kind = Kind::kVelocity;
  std::string name;
  GaugeTiming timing;
  Vec3 point;                     ///< velocity
  Vec3 point0, point2;            ///< swl: walked from point0 to point2
  double point_step = 0;          ///< swl: spacing of the sample points [m]
  double mass_limit = 0;          ///< swl: [kg]
  std::vector<int> mkbound;       ///< force: the boundary mk of <target mkbound>, as given
  std::vector<std::uint16_t> mk;  ///< force: the same as stored mk, sorted
  Vec3 moment_point;              ///< force: <momentpoint>, default the origin
  double height = 0;              ///< maxz: the column from point0 up this far [m]
  double dist_limit = 0;          ///< maxz: particles this close to its axis [m]
  Vec3 normal;                    ///< flow: the section through `point`, counted along this
  int line = 0;                   ///< in case.xml
};

/// Reads the gauges of case.xml (none when the section is absent). InputError (file, line,
/// element) for an unknown gauge type (mesh is "not supported yet"), a duplicate or
/// unsafe name, a non-positive dt, pointdp or masslimit, a line shorter than its step, a force
/// gauge without a target or with a bad mk list, a maxz column of no height, a flow section
/// without a normal. `h` for maxz's distlimit coefh. `mkfluid_count`: <mkconfig fluidcount> (a
/// boundary's stored mk is mkbound + mkfluid_count + 1).
std::vector<GaugeDef> read_gauges(const std::string& case_xml, int dim, double dp, double h,
                                  double mass_fluid, double time_out, int mkfluid_count);

/// A force gauge's CSV row (time, force, moment), as computeforces writes it too.
std::string force_gauge_row(double t, const WallLoad& w);

class GaugeSet {
 public:
  GaugeSet(std::vector<GaugeDef> defs, const SampleSettings& settings,
           const std::array<double, 4>& masses);
  bool empty() const { return gauges_.empty(); }
  std::size_t size() const { return gauges_.size(); }

  /// Whether some gauge is due at time t (the same answer on every rank).
  bool due(double t) const;
  /// Whether some force gauge is due at t: its targets' materials must then be accelerated in
  /// the pass before compute().
  bool force_due(double t) const;
  /// The force gauges' targets, as stored mk (for their materials), each gauge's sorted.
  std::vector<std::vector<std::uint16_t>> force_targets() const;
  /// Collective: computes the gauges due at t from the rows of `s` (owned and halo), each rank
  /// the points of its blocks, and the force gauges from the owned rows' accelerations `ace`
  /// (masses from `materials`); keeps the results on rank 0.
  void compute(double t, const ParticleState& s, std::span<const float> ace,
               const MaterialTable& materials, Decomposition& d, const Ranks& ranks);
  /// Rank 0: rewrites RUNDIR/gauges/NAME.csv with every row so far (atomically).
  void write(const std::string& rundir) const;
  /// On restart from a checkpoint whose last step started at t_previous: takes back the rows
  /// of the existing files up to t_previous (later ones belong to the part of the run that is
  /// redone) and sets the next compute and output times as the uninterrupted run had them.
  void resume(const std::string& rundir, double t_previous);

  /// The CSV header of a gauge (`dim` 2: forces per metre of width).
  static std::string header(const GaugeDef& g, int dim = 3);

 private:
  struct Gauge {
    GaugeDef def;
    std::vector<Vec3> points;
    double next_compute = 0, next_output = 0;
    std::vector<std::string> rows;  ///< formatted CSV rows, rank 0
    /// flow: the volume beyond at the first row and at the last one (rank 0; NaN before).
    double first_volume = std::numeric_limits<double>::quiet_NaN();
    double last_volume = std::numeric_limits<double>::quiet_NaN();
    double last_time = std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<Gauge> gauges_;
  SampleSettings settings_;
  std::array<double, 4> masses_;
};

}  // namespace sph::solver
