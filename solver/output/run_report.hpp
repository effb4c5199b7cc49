#pragma once
// run.log (for people), run.json (for scripts) and the progress line.

#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace sph::solver {

/// Appends timestamped lines to RUNDIR/run.log (flushed each line) and echoes them to stdout
/// unless quiet.
class RunLog {
 public:
  RunLog(const std::string& rundir, bool append, bool quiet);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
  /// Writes "YYYY-MM-DD HH:MM:SS text" (local time; each line of a multi-line text gets the
  /// stamp) and flushes; echoes `text` to stdout unless quiet.
  void line(const std::string& text);

 private:
  std::FILE* file_ = nullptr;
  bool quiet_ = false;
};

/// One rank's figures over a run (run.json "per_rank").
struct RankFigures {
  int rank = 0;
  std::uint64_t particles = 0;       ///< owned at the end
  double halo_particles = 0;         ///< halo rows received, mean per step
  double halo_sent = 0;              ///< rows sent as halo, mean per step
  int neighbour_ranks = 0;           ///< at the end
  double compute_seconds = 0;        ///< interaction passes, sorting, integration
  double communication_seconds = 0;  ///< packing, posting, migration, collectives
  double wait_seconds = 0;           ///< blocked waiting for halo messages
  std::uint64_t migrated_out = 0;    ///< particles sent to other ranks by migration
};

/// The figures of a run, written to RUNDIR/run.json atomically.
/// A floating body's figures at the end of the run (run.json "floating").
struct FloatingFigures {
  int mkbound = 0;
  std::array<double, 3> center{};      ///< the centre of mass at the end
  double displacement = 0;             ///< of the centre from t = 0
  std::array<double, 3> angles_deg{};  ///< roll, pitch, yaw at the end
  double max_speed = 0;                ///< of the centre, over the steps of this run
};

struct RunSummary {
  std::uint64_t particles = 0;  ///< at the start
  std::uint64_t fluid_particles = 0;
  std::int64_t steps = 0;
  double sim_time = 0;
  double wall_seconds = 0;
  double ns_per_particle_step = 0;
  double interactions_per_second = 0;  ///< particle pairs within 2h evaluated per second
  int ranks = 1;
  int threads = 1;
  std::uint64_t peak_memory_bytes = 0;
  std::map<std::string, std::uint64_t> excluded;  ///< by reason name
  std::uint64_t dt_clamped = 0;
  std::uint64_t no_penetration =
      0;                          ///< NoPenetration: fluid particle-steps whose velocity it changed
  int shifting = 0;               ///< Parameters::shifting
  std::uint64_t shift_moved = 0;  ///< shifting: fluid particle-moves with a displacement
  std::uint64_t shift_capped = 0;  ///< shifting: of those, the ones capped at 0.1 dp
  std::string exit_reason;         ///< "finished", "step limit", "parts out limit"
  std::string kernel, viscosity, density_diffusion, integrator;
  int rebalances = 0;
  double halo_passes_hidden =
      0;  ///< fraction of passes whose halo had arrived when interior work ended
  std::vector<RankFigures> per_rank;
  std::vector<FloatingFigures> floating;  ///< written only when the case has floating bodies
};
void write_run_json(const std::string& rundir, const RunSummary& s);
/// The JSON text write_run_json writes: one flat object, `excluded` a nested object.
std::string run_json_text(const RunSummary& s);

/// The progress display: on a terminal one line rewritten in place (simulated time, percent,
/// steps, dt, particles, ETA); otherwise a plain line every `interval_s` wall seconds.
class Progress {
 public:
  Progress(double t_end, bool enabled, double interval_s = 10);
  void update(double t, std::int64_t steps, double dt, std::uint64_t particles);
  /// Prints the last state once more (and ends the line on a terminal).
  void finish();

 private:
  double t_end_;
  bool enabled_, tty_;
  double start_wall_, last_print_ = -1;
  double interval_s_;
  std::size_t last_width_ = 0;  ///< characters of the line on screen (terminal)
  bool finished_ = false, have_state_ = false;
  double t_ = 0, dt_ = 0;
  std::int64_t steps_ = 0;
  std::uint64_t particles_ = 0;
  double now() const;
  void print();
};

/// "t 0.512/1.500 s (34.1%)  step 1234  dt 1.2e-05  particles 21001  ETA 1m23s"; the ETA
/// extrapolates the simulated time per wall second so far (`elapsed_s`), "--" before it can.
std::string progress_line(double t, double t_end, std::int64_t steps, double dt,
                          std::uint64_t particles, double elapsed_s);

}  // namespace sph::solver
