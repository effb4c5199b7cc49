// run.log's set-up and closing lines and run.json's figures (solver/run/run_io.hpp).

#include <algorithm>
#include <vector>

#include "core/memory.hpp"
#include "solver/integrate/integrators.hpp"
#include "solver/run/run_io.hpp"

namespace sph::solver {

void announce(const Run& run, Modules modules, int threads) {
  const Parameters& p = run.case_def.parameters;
  const ResolvedConstants& k = run.constants;
  run.say(
      format_text("Breakwater solver: %s, %dD, %llu particles (%llu fluid), %d rank%s x %d "
                  "threads",
                  run.options.rundir.c_str(), k.dim, static_cast<unsigned long long>(run.particles),
                  static_cast<unsigned long long>(run.initial_fluid), run.ranks,
                  run.ranks == 1 ? "" : "s", threads));
  const Interactor& in = *run.interactor;
  run.say(format_text(
      "Physics: kernel %s, viscosity %s (%g), density diffusion %s (%g), %s, "
      "boundary %s",
      in.kernel_name.c_str(), in.viscosity_name.c_str(), p.visco, in.diffusion_name.c_str(),
      p.density_dt_value, run.symplectic() ? "Symplectic" : "Verlet", run.mdbc() ? "mDBC" : "DBC"));
  run.say(format_text("h %.6g, cs0 %.6g, dt_min %.3g, TimeMax %g, TimeOut %g", k.h, run.dt_rule.cs0,
                      run.dt_rule.dt_min, run.time_max, run.time_out));
  if (run.ranks > 1) {
    const std::uint64_t max_owned = run.peers.max(run.state.owned);
    const Decomposition& d = *run.decomposition;
    run.say(
        format_text("Decomposition: Zoltan HSFC over blocks of %d^%d cells (%.4g m); "
                    "max/mean particles per rank %.3f",
                    d.block_edge_cells(), k.dim, run.grid.cell_size * d.block_edge_cells(),
                    static_cast<double>(max_owned) * run.ranks /
                        std::max<double>(1, static_cast<double>(run.particles))));
  }
  for (const std::string& line : integrator_warnings(p, run.case_def.constants.cflnumber))
    run.say("Warning: " + line);
  std::vector<std::string> lines;
  for (const auto& m : modules) m->describe(run, lines);
  for (const std::string& line : lines) run.say(line);
}

void report(Run& run, Modules modules, const RunTotals& totals) {
  const std::int64_t steps = totals.steps;
  const double seconds = totals.seconds;
  // Per-rank figures to rank 0.
  RankFigures& f = run.figures;
  const PassExecutor& passes = *run.passes;
  const auto per_step = [steps](std::uint64_t sum) {
    return steps > 0 ? static_cast<double>(sum) / static_cast<double>(steps) : 0.0;
  };
  f.particles = run.state.owned;
  f.halo_particles = per_step(passes.halo_rows_sum());
  f.halo_sent = per_step(passes.halo_sent_sum());
  f.neighbour_ranks = run.halo ? run.halo->neighbour_ranks() : 0;
  const std::vector<RankFigures> all =
      run.peers.gather_to_root(std::span<const RankFigures>(&f, 1));
  std::uint64_t hidden[2] = {passes.passes_hidden(), passes.passes()};
  const std::uint64_t pairs = run.peers.sum(run.count.pairs);
  run.peers.sum(std::span<std::uint64_t>(hidden));
  const std::uint64_t peak = run.peers.sum(peak_rss_bytes());
  RunSummary summary;
  for (const auto& m : modules) m->report(run, summary);
  if (run.rank != 0) return;
  const Parameters& p = run.case_def.parameters;
  summary.particles = totals.particles_at_start;
  summary.fluid_particles = run.initial_fluid;
  summary.steps = steps;
  summary.sim_time = run.time;
  summary.wall_seconds = seconds;
  summary.ns_per_particle_step =
      totals.particle_steps > 0 ? seconds * 1e9 / static_cast<double>(totals.particle_steps) : 0;
  summary.interactions_per_second = seconds > 0 ? static_cast<double>(pairs) / seconds : 0;
  summary.ranks = run.ranks;
  summary.threads = totals.threads;
  summary.peak_memory_bytes = peak;  // all ranks together
  summary.dt_clamped = run.dt_clamped;
  summary.exit_reason = totals.reason;
  summary.kernel = run.interactor->kernel_name;
  summary.viscosity = run.interactor->viscosity_name;
  summary.density_diffusion = run.interactor->diffusion_name;
  summary.integrator = p.step_algorithm == 2 ? "Symplectic" : "Verlet";
  summary.halo_passes_hidden =
      hidden[1] > 0 ? static_cast<double>(hidden[0]) / static_cast<double>(hidden[1]) : 0;
  if (run.ranks > 1) summary.per_rank = all;
  write_run_json(run.options.rundir, summary);
  std::uint64_t excluded = 0;
  for (const auto& [reason, n] : summary.excluded) excluded += n;
  run.say(
      format_text("%s: t %.6g s, %lld steps, %.1f s wall, %.1f ns per particle-step, %llu "
                  "excluded, dt raised to DtMin %llu times",
                  totals.reason.c_str(), run.time, static_cast<long long>(summary.steps), seconds,
                  summary.ns_per_particle_step, static_cast<unsigned long long>(excluded),
                  static_cast<unsigned long long>(run.dt_clamped)));
  if (run.ranks > 1) {
    double wait = 0, comm = 0, compute = 0;
    for (const RankFigures& r : all) {
      wait = std::max(wait, r.wait_seconds);
      comm = std::max(comm, r.communication_seconds);
      compute = std::max(compute, r.compute_seconds);
    }
    run.say(
        format_text("Ranks: compute up to %.3g s, communication up to %.3g s, halo wait up "
                    "to %.3g s; halo already there after interior work in %.0f%% of passes; "
                    "%d rebalances",
                    compute, comm, wait, 100 * summary.halo_passes_hidden, summary.rebalances));
  }
}

void warn_dt_clamped(const Run& run, std::uint64_t& reported) {
  // A collapsing dt is announced when it first happens, then at each doubling of the count.
  const std::uint64_t n = run.dt_clamped;
  if (!(n > reported && (reported == 0 || n >= 2 * reported))) return;
  run.say(
      format_text("Warning: dt raised to DtMin %.3g s at step %lld (t %.6g s), %llu time%s so "
                  "far: the CFL, force or viscous limit asks for less (max |a| %.4g m/s^2); "
                  "the run goes on with DtMin",
                  run.dt_rule.dt_min, static_cast<long long>(run.step + 1), run.time,
                  static_cast<unsigned long long>(n), n == 1 ? "" : "s",
                  static_cast<double>(run.derivatives.max_ace)));
  reported = n;
}

}  // namespace sph::solver
