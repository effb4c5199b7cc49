#pragma once
// What the parts of a run share: the options, the case and its constants, the particles and
// their derivatives, the parallel machinery, the clock. Simulation owns one Run and drives the
// step; each feature is a StepModule (solver/run/step_module.hpp) that reads and changes the
// Run at the fixed points of the step (docs/DESIGN.md, "How to add a step module").

#include <mpi.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "case/case_def.hpp"
#include "core/scratch_arena.hpp"
#include "io/particle_file.hpp"
#include "neighbour/cell_grid.hpp"
#include "solver/output/run_report.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/exchange.hpp"
#include "solver/parallel/pass_executor.hpp"
#include "solver/parallel/ranks.hpp"
#include "solver/physics/interactor.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

class PartWriter;
class LoadBalancer;
class MotionSet;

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
  double floating_dt = 0;              ///< > 0: floating bodies' rows at this interval too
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

struct Run {
  explicit Run(const RunOptions& o);
  ~Run();

  RunOptions options;
  MPI_Comm comm = MPI_COMM_WORLD;
  Ranks peers;  ///< the ranks of comm: every reduction and gather of the run goes through it
  int rank = 0, ranks = 1;
  CaseDef case_def;
  ResolvedConstants constants;
  ParticleFileHeader header;
  std::string case_path, initial_path;
  /// Scratch the phases of a step share (the sort's keys, the permutation's buffer, the loop's
  /// arrays): held from one step to the next, so steps allocate nothing. Before interactor,
  /// which takes from it, so that it outlives it.
  ScratchArena scratch;
  std::unique_ptr<Interactor> interactor;
  DtRule dt_rule;
  CellGrid grid;  ///< the global grid
  std::unique_ptr<Decomposition> decomposition;
  std::unique_ptr<Halo> halo;            ///< null on one rank
  std::unique_ptr<PassExecutor> passes;  ///< every pass over the owned rows goes through it
  std::unique_ptr<LoadBalancer> balancer;
  /// The prescribed motions (the motion module's, when the case has some): the walls'
  /// velocity for the modules that need it.
  const MotionSet* motion = nullptr;
  ParticleState state;
  Derivatives derivatives;
  InteractionCount count;
  RankFigures figures;

  std::uint64_t initial_fluid = 0;
  std::uint64_t id_end = 0;     ///< one past the largest particle id (any rank's)
  std::uint64_t particles = 0;  ///< owned by all ranks now
  double time = 0, time_max = 0, time_out = 0;
  std::int64_t step = 0;
  std::int64_t verlet_counter = 0;
  double dt_previous = 0;
  std::uint64_t dt_clamped = 0;
  /// A module's limit on this step's dt, set after pass 0 (the same on every rank): the
  /// floating bodies' contacts. Applied after DtRule (DtMin does not raise it).
  double dt_limit = std::numeric_limits<double>::infinity();
  int next_part = 0;
  double next_output_time = 0;

  RunLog* log = nullptr;        ///< during run(), on rank 0
  PartWriter* parts = nullptr;  ///< during run()
  /// A line of run.log (rank 0; the others say nothing).
  void say(const std::string& text) const {
    if (log) log->line(text);
  }
  bool mdbc() const { return case_def.parameters.boundary == 2; }
  bool symplectic() const { return case_def.parameters.step_algorithm == 2; }
};

/// printf into a std::string (run.log lines).
std::string format_text(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace sph::solver
