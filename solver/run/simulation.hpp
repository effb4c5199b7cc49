#pragma once
// A run: loads the run directory, steps the particles to TimeMax, writes parts, checkpoints,
// run.log and run.json. Every rank of the communicator runs one Simulation over its subdomain
// (docs/DESIGN.md, "Parallel design"); one rank is the same code with no halo.

#include <mpi.h>

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "case/case_def.hpp"
#include "io/particle_arrays.hpp"
#include "neighbour/cell_list.hpp"
#include "solver/gauges/gauges.hpp"
#include "solver/motion/damping.hpp"
#include "solver/motion/motion.hpp"
#include "solver/output/excluded.hpp"
#include "solver/output/run_report.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/exchange.hpp"
#include "solver/parallel/load_balancer.hpp"
#include "solver/parallel/ranks.hpp"
#include "solver/physics/interactor.hpp"
#include "solver/physics/mdbc.hpp"
#include "solver/physics/shifting.hpp"
#include "solver/run/exclusion.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

struct RunOptions {
  std::string rundir;
  std::optional<double> tmax;  ///< overrides TimeMax
  std::optional<double> tout;  ///< overrides TimeOut
  int threads = 0;             ///< 0: all cores
  bool restart = false;        ///< continue from RUNDIR/checkpoint.h5
  bool quiet = false;
  bool progress = true;
  std::int64_t max_steps = 0;  ///< > 0: stop after this many steps (benchmarks)
  MPI_Comm comm = MPI_COMM_WORLD;
  double balance_tolerance = 1.2;      ///< repartition when max/mean particles per rank passes this
  std::int64_t balance_interval = 10;  ///< at least this many steps between repartitions
  bool balance_by_cost =
      false;  ///< weigh blocks by measured cost (candidate neighbours), not particles
};

/// How a run ended.
struct RunResult {
  std::string exit_reason;
  std::int64_t steps = 0;
  double time = 0;
  int parts_written = 0;
};

/// Time-step limits (DualSPHysics): dt = CFL min(dt_f, dt_cv),
///   dt_f = sqrt(h / max|a|),  dt_cv = h / (cs0 + h max_ab(v_ab . r_ab / (r^2 + eta^2))),
/// raised to DtMin when below it (counted), or DtFixed when given.
struct DtRule {
  double cfl = 0.2, h = 0, cs0 = 0, dt_min = 0, dt_fixed = 0;
  double compute(const Derivatives& d, bool* clamped) const;
};

class Simulation {
 public:
  explicit Simulation(const RunOptions& options);
  ~Simulation();
  RunResult run();

 private:
  void load();
  // The parts of load(), in order:
  void load_case();  ///< case.xml, the particle header, constants, dt rule, interactor, grid
  void
  load_particles();  ///< this rank's slab of initial.h5, or of the checkpoint with the run's state
  double set_up_mdbc();  ///< the normals and mDBC's settings; returns the longest normal
  void set_up_trace();   ///< the trace field (BREAKWATER_TRACE_FIELD=1)
  void set_up_decomposition(double normal_max);  ///< blocks, halo, partition, migration, history
  void set_up_pass_state();                      ///< shifting's settings, SPS's stress, the arena
  void set_up_motion_and_gauges();               ///< motions, wave paddles, damping, gauges
  std::string case_path() const;
  std::string initial_path() const;
  void sort_particles();
  void pass(bool first);      ///< one interaction pass with the halo
  void build_merged();        ///< the list of border, near-border and halo rows
  void correct_boundaries();  ///< mDBC: boundary densities from their ghost nodes
  double step();              ///< one time step; returns dt
  void write_part(class PartWriter& parts);
  /// run()'s parts: the set-up lines of run.log; one step's exclusions (gathered, logged,
  /// written to excluded.h5; returns how many); the closing figures (run.json, run.log).
  struct RunTotals {
    std::string reason;
    std::int64_t steps = 0;
    double seconds = 0;
    std::uint64_t particle_steps = 0, particles_at_start = 0;
    int threads = 1;
  };
  void announce(class RunLog* log, std::uint64_t particles_at_start, int threads);
  std::uint64_t exclude_step(class RunLog* log, class PartWriter& parts);
  void report(class RunLog* log, const RunTotals& totals);
  /// The warning of a dt raised to DtMin: at the first time, then at each doubling of the count.
  void warn_dt_clamped(class RunLog* log, std::uint64_t& reported) const;
  void write_checkpoint_now();
  void maybe_rebalance(class RunLog* log);
  CellGrid local_grid(std::span<const double> pos) const;  ///< sub-grid around these positions

  RunOptions options_;
  MPI_Comm comm_ = MPI_COMM_WORLD;
  Ranks peers_;  ///< the ranks of comm_: every reduction and gather of the run goes through it
  LoadBalancer balancer_;
  int rank_ = 0, ranks_ = 1;
  CaseDef case_;
  ResolvedConstants constants_;
  ParticleFileHeader header_;
  ExclusionRule exclusion_rule_;  ///< the domain and the density bounds
  /// Scratch the phases of a step share (the sort's keys, the permutation's buffer, the loop's
  /// arrays): held from one step to the next, so steps allocate nothing. Before interactor_,
  /// which takes from it, so that it outlives it.
  ScratchArena scratch_;
  std::unique_ptr<Interactor> interactor_;
  DtRule dt_rule_;
  CellGrid grid_;  ///< the global grid
  std::unique_ptr<Decomposition> decomposition_;
  std::unique_ptr<Halo> halo_;
  std::unique_ptr<GaugeSet> gauges_;  ///< null when the case has none
  MotionSet motion_;                  ///< <objreal> motions and wave paddles (empty: none)
  Damping damping_;                   ///< <damping> zones (empty: none)
  /// SPS viscosity: the owned rows take the stress the last pass computed, for the next one.
  void keep_sps_stress();
  void move_boundaries(double t0, double t1);
  bool mdbc_ = false;   ///< Boundary 2
  bool trace_ = false;  ///< BREAKWATER_TRACE_FIELD=1: the trace field is carried and checked
  MdbcSettings mdbc_settings_;
  /// SlipMode 2 and 3 with moving boundaries: each owned row's wall velocity at the step's
  /// start (zero for fixed rows), refilled before each correction; empty otherwise.
  std::vector<float> wall_vel_;
  bool no_penetration_ = false;               ///< NoPenetration 1 (with mDBC)
  std::uint64_t no_penetration_changed_ = 0;  ///< fluid particle-steps it changed, this rank
  bool shifting_ = false;                     ///< Shifting 1 to 3
  ShiftSettings shift_settings_;
  ShiftCount shift_count_;  ///< fluid particle-moves shifted and capped, this rank
  void count_shift(const ShiftCount& c) {
    shift_count_.moved += c.moved;
    shift_count_.capped += c.capped;
  }
  CellList cells_;   ///< owned rows (the state is sorted by it)
  CellList merged_;  ///< owned and halo rows, for border particles
  std::vector<std::uint32_t> row_of_sorted_, border_targets_, merged_rows_;
  std::vector<double> merged_pos_;
  std::vector<std::uint64_t> merged_id_;
  ParticleState state_;
  Derivatives derivatives_;
  InteractionCount count_;
  std::vector<ExcludedParticle> excluded_;
  std::uint64_t initial_fluid_ = 0;
  std::uint64_t id_end_ = 0;  ///< one past the largest particle id
  double time_ = 0;
  std::int64_t step_ = 0;
  std::int64_t verlet_counter_ = 0;
  double dt_previous_ = 0;
  std::uint64_t dt_clamped_ = 0;
  int next_part_ = 0;
  double next_output_time_ = 0;
  double time_max_ = 0, time_out_ = 0;
  // parallel figures
  std::vector<Rebalance> rebalances_;
  RankFigures figures_;
  std::uint64_t halo_rows_sum_ = 0, halo_sent_sum_ = 0, passes_ = 0, passes_hidden_ = 0;
  // Fault injection for the failure tests: BREAKWATER_FAULT=RANK:STEP makes that rank throw
  // at the start of that step.
  int fault_rank_ = -1;
  std::int64_t fault_step_ = -1;
};

}  // namespace sph::solver
