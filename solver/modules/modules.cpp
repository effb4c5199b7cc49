#include "solver/modules/modules.hpp"

namespace sph::solver {

std::vector<std::unique_ptr<StepModule>> make_step_modules(const Run& run) {
  // Hook order: the fault first (it stops a step before anything moves); mDBC corrects the
  // boundaries before the pass reads them; after a pass SPS keeps its stress before the trace
  // check and the gauges read the state; the motion and the floating bodies follow each
  // update; exclusion then balancing close the step.
  using Make = std::unique_ptr<StepModule> (*)(const Run&);
  static constexpr Make kMakers[] = {
      make_fault_module,   make_mdbc_module,      make_sps_module,     make_trace_module,
      make_gauge_module,   make_shifting_module,  make_motion_module,  make_floating_module,
      make_damping_module, make_exclusion_module, make_balance_module,
  };
  std::vector<std::unique_ptr<StepModule>> modules;
  for (Make make : kMakers)
    if (std::unique_ptr<StepModule> m = make(run)) modules.push_back(std::move(m));
  return modules;
}

}  // namespace sph::solver
