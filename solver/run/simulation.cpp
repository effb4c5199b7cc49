#include "solver/run/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <optional>

#include "core/timer.hpp"
#include "solver/integrate/integrators.hpp"
#include "solver/output/run_output.hpp"
#include "solver/output/run_report.hpp"
#include "solver/parallel/load_balancer.hpp"
#include "solver/run/run_io.hpp"

namespace sph::solver {

Simulation::Simulation(const RunOptions& options) : run_(options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  load();
}

Simulation::~Simulation() = default;

void Simulation::load() {
  load_case(run_);
  modules_ = make_step_modules(run_);
  const std::optional<Checkpoint> restart = load_particles(run_);
  for (const auto& m : modules_) m->load(run_, restart ? &*restart : nullptr);
  drop_unclaimed_fields();
  // A particle's material is its type's standard one unless a module gave its mk another: then
  // each particle carries its index (after the modules have added theirs).
  const MaterialTable& materials = run_.interactor->materials();
  if (materials.by_mk()) materials.assign(run_.state);
  double reach = 0;
  for (const auto& m : modules_) reach = std::max(reach, m->reach(run_));
  set_up_decomposition(run_, reach);
  for (const auto& m : modules_) m->start(run_);
  require_same_fields(run_.state, run_.comm);
  // The step's largest phase is the pass (the loop's arrays); the sort and the output take
  // less. Under MPI the halo rows add to it, and the arena grows in the first step.
  run_.scratch.reserve(
      HotParticles::scratch_bytes(run_.state.owned, run_.derivatives.with_tau,
                                  run_.interactor->materials().accelerates_non_fluid()));
  run_.particles = run_.peers.sum(run_.state.owned);
}

void Simulation::drop_unclaimed_fields() {
  // The integrator's history is the step's own (the material index is set after this).
  std::vector<Field> held = {Field::pos_prev, Field::vel_prev, Field::rho_prev};
  for (const auto& m : modules_)
    for (Field f : m->fields()) held.push_back(f);
  ParticleState& s = run_.state;
  for_each_field(s, [&](auto def, auto& array) {
    using Def = decltype(def);
    if ((Def::roles & kFileColumn) || std::ranges::count(held, Def::field) > 0) return;
    s.set_has(Def::field, false);
    array.clear();
  });
}

void Simulation::pass(int k) {
  for (const auto& m : modules_) m->before_pass(run_, k);
  // The loop reads the owned rows' present values, and the halo's: exchanged in full at the
  // step's first pass, refreshed after that.
  Run& r = run_;
  r.derivatives.begin_pass(r.state.owned);
  r.passes->run(
      r.state, HaloNeed::kCurrent,
      [&](const CellList& cells, std::span<const std::uint32_t> row_of_sorted) {
        r.interactor->load(r.state, cells, row_of_sorted);
      },
      [&](const CellList& cells, const PassRows& rows) {
        r.interactor->compute(cells, rows, r.derivatives, &r.count);
      });
  for (const auto& m : modules_) m->after_pass(run_, k);
}

template <class F>
void Simulation::update(Stage stage, double dt, double t0, double t1, F&& integrate) {
  for (const auto& m : modules_) m->before_update(run_, stage, dt);
  Timer t;
  integrate();
  run_.figures.compute_seconds += t.seconds();
  for (const auto& m : modules_) m->after_update(run_, stage, t0, t1);
}

double Simulation::step() {
  Run& r = run_;
  const float rho0 = r.interactor->constants().rho0;
  for (const auto& m : modules_) m->before_step(r);
  Timer t;
  r.figures.migrated_out += migrate(r.state, *r.decomposition, r.comm).sent;
  r.figures.communication_seconds += t.seconds();
  r.passes->begin_step(r.state, *r.decomposition);
  pass(0);
  if (r.ranks > 1) {
    // The only global reduction of the step: maxima, so the order does not matter.
    t.restart();
    float maxima[2] = {r.derivatives.max_ace, r.derivatives.max_visc};
    r.peers.max(std::span<float>(maxima));
    r.derivatives.max_ace = maxima[0];
    r.derivatives.max_visc = maxima[1];
    r.figures.communication_seconds += t.seconds();
  }
  bool clamped = false;
  const double dt = std::min(r.dt_rule.compute(r.derivatives, &clamped), r.dt_limit);
  if (clamped) ++r.dt_clamped;
  const double t0 = r.time;
  if (r.symplectic()) {
    update(Stage::kPredictor, 0.5 * dt, t0, t0 + 0.5 * dt,
           [&] { symplectic_predictor(r.state, r.derivatives, dt, rho0); });
    pass(1);
    update(Stage::kCorrector, dt, t0 + 0.5 * dt, t0 + dt,
           [&] { symplectic_corrector(r.state, r.derivatives, dt, rho0); });
  } else {
    const bool euler = (r.verlet_counter + 1) % r.case_def.parameters.verlet_steps == 0;
    update(Stage::kVerlet, dt, t0, t0 + dt,
           [&] { verlet_step(r.state, r.derivatives, dt, euler, rho0); });
    r.verlet_counter = euler ? 0 : r.verlet_counter + 1;
  }
  t.restart();
  for (const auto& m : modules_) m->end_step(r, dt);
  r.state.drop_halo();
  // The loop's arrays go back to the arena until the next pass loads them: the next sort's and
  // the output's scratch take the same memory, so those do not add to the peak.
  r.interactor->release();
  r.figures.compute_seconds += t.seconds();
  r.dt_previous = dt;
  return dt;
}

void Simulation::output() {
  write_part(run_, modules_);
  write_checkpoint(run_, modules_);
}

RunResult Simulation::run() {
  Run& r = run_;
  Timer wall;
  std::optional<RunLog> log;
  if (r.rank == 0) log.emplace(r.options.rundir, r.options.restart, r.options.quiet);
  r.log = log ? &*log : nullptr;
  PartWriter parts(r.options.rundir, r.header, IoComm::over(r.comm));
  r.parts = &parts;
  const int threads = omp_get_max_threads();
  const std::uint64_t particles_at_start = r.particles;
  announce(r, modules_, threads);
  if (r.options.restart) {
    r.say(format_text("Restart from checkpoint at t %.6g (step %lld)", r.time,
                      static_cast<long long>(r.step)));
    parts.forget_from(r.next_part);
  } else {
    parts.forget_from(0);
    write_part(r, modules_);
    r.next_output_time = r.time_out;
  }
  const std::int64_t first_step = r.step;
  std::uint64_t particle_steps = 0, clamped_reported = r.dt_clamped;
  Progress progress(r.time_max, r.rank == 0 && r.options.progress && !r.options.quiet);
  std::string reason = "finished";
  while (r.time < r.time_max) {
    const double dt = step();
    warn_dt_clamped(r, clamped_reported);
    r.time += dt;
    ++r.step;
    particle_steps += r.particles;
    for (const auto& m : modules_) m->after_step(r);
    const bool output_due = r.time >= r.next_output_time * (1 - 1e-12) || r.time >= r.time_max;
    if (output_due) {
      write_part(r, modules_);
      while (r.next_output_time <= r.time * (1 + 1e-12)) r.next_output_time += r.time_out;
      write_checkpoint(r, modules_);
    }
    progress.update(r.time, r.step, dt, r.particles);
    std::optional<std::string> stop;
    if (r.options.max_steps > 0 && r.step - first_step >= r.options.max_steps) stop = "step limit";
    for (auto m = modules_.begin(); !stop && m != modules_.end(); ++m) stop = (*m)->stop_reason(r);
    if (stop) {
      reason = *stop;
      if (!output_due) output();
      break;
    }
    for (const auto& m : modules_) m->between_steps(r);
  }
  progress.finish();
  const double seconds = wall.seconds();
  const std::int64_t steps = r.step - first_step;
  report(r, modules_, {reason, steps, seconds, particle_steps, particles_at_start, threads});
  r.log = nullptr;
  r.parts = nullptr;
  return {reason, steps, r.time, r.next_part};
}

}  // namespace sph::solver
