#pragma once
// A feature of the solver as a step module (docs/DESIGN.md, "How to add a step module"): it
// reads its settings from the case, declares its particle fields, and hooks into fixed points
// of the run, which Simulation calls on every module in the order of make_step_modules().
// A module the case does not ask for is not made, so a scene pays for nothing it does not use.
// Every hook runs on every rank; hooks marked collective must make the same collective calls
// on every rank.
//
// The step, and where the hooks sit:
//   before_step                         (the state as the last step left it, no halo)
//   migrate, sort, plan the halo
//   before_pass(0)  pass 0  after_pass(0)
//   dt from the maxima
//   Symplectic: before_update(kPredictor, dt/2) predictor after_update(kPredictor, t, t+dt/2)
//               before_pass(1)  pass 1  after_pass(1)
//               before_update(kCorrector, dt) corrector after_update(kCorrector, t+dt/2, t+dt)
//   Verlet:     before_update(kVerlet, dt) verlet step after_update(kVerlet, t, t+dt)
//   end_step(dt)                        (the halo still there)
//   drop the halo; time += dt
//   after_step                          (before the output of the step)
//   a part and a checkpoint when due (at_output before the part, save into the checkpoint)
//   stop_reason                         (the first module's reason ends the run)
//   between_steps                       (after the output; repartitioning)

#include <optional>
#include <string>
#include <vector>

#include "solver/output/run_output.hpp"
#include "solver/run/run.hpp"

namespace sph::solver {

/// The integrator's stages, for before_update / after_update.
enum class Stage { kPredictor, kCorrector, kVerlet };

class StepModule {
 public:
  virtual ~StepModule() = default;

  /// The optional particle fields the module holds (those it does not list, and no other
  /// module does, are dropped after load(): a file may hold fields the case no longer uses).
  virtual std::vector<Field> fields() const { return {}; }

  /// After the particles are read (from initial.h5, or from `restart` when continuing),
  /// before the decomposition: declares and fills the module's fields (ParticleState::set_has)
  /// and checks what the files hold. Collective.
  virtual void load(Run&, const Checkpoint* /*restart*/) {}
  /// How far beyond 2h from a particle this module's passes read (the blocks are widened to
  /// hold it). The same on every rank.
  virtual double reach(const Run&) const { return 0; }
  /// After the decomposition and the first migration: the halo's needs (Halo::carry), the
  /// set-up that needs the particles on their ranks. Collective.
  virtual void start(Run&) {}

  virtual void before_step(Run&) {}
  virtual void before_pass(Run&, int /*pass*/) {}
  virtual void after_pass(Run&, int /*pass*/) {}
  /// `dt`: the stage's step (dt/2 for the predictor).
  virtual void before_update(Run&, Stage, double /*dt*/) {}
  virtual void after_update(Run&, Stage, double /*t0*/, double /*t1*/) {}
  virtual void end_step(Run&, double /*dt*/) {}
  virtual void after_step(Run&) {}  ///< collective
  virtual std::optional<std::string> stop_reason(Run&) { return std::nullopt; }
  virtual void between_steps(Run&) {}  ///< collective

  virtual void at_output(Run&) {}
  virtual void save(const Run&, Checkpoint&) const {}

  /// run.log's lines on the module's settings (warnings start with "Warning: ").
  virtual void describe(const Run&, std::vector<std::string>& /*lines*/) const {}
  /// Fills the module's figures of run.json (rank 0's summary is written). Collective.
  virtual void report(Run&, RunSummary&) {}
};

/// The modules the case asks for, in hook order.
std::vector<std::unique_ptr<StepModule>> make_step_modules(const Run& run);

}  // namespace sph::solver
