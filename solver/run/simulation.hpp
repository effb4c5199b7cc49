#pragma once
// A run: loads the run directory, steps the particles to TimeMax, writes parts, checkpoints,
// run.log and run.json. Every rank of the communicator runs one Simulation over its subdomain
// (docs/DESIGN.md, "Parallel design"); one rank is the same code with no halo. Simulation
// holds the step's sequence and the list of step modules (solver/run/step_module.hpp), which
// carry every feature; what they share is the Run (solver/run/run.hpp).

#include <memory>
#include <vector>

#include "solver/run/run.hpp"
#include "solver/run/step_module.hpp"

namespace sph::solver {

class Simulation {
 public:
  explicit Simulation(const RunOptions& options);
  ~Simulation();
  RunResult run();

 private:
  void load();
  /// Drops the optional fields no module holds (a file may carry fields the case does not use).
  void drop_unclaimed_fields();
  double step();     ///< one time step; returns dt
  void pass(int k);  ///< the interaction pass k of the step, with the modules' hooks around it
  /// One position update: the modules' hooks around `integrate`.
  template <class F>
  void update(Stage stage, double dt, double t0, double t1, F&& integrate);
  /// A part and a checkpoint.
  void output();

  Run run_;
  std::vector<std::unique_ptr<StepModule>> modules_;
};

}  // namespace sph::solver
