// The run-time gauges (<special><gauges>, solver/gauges/gauges.hpp): computed after the first
// pass of a step from the particles at the step's start, halo included; written with each
// part; continued from their files on a restart.

#include "solver/gauges/gauges.hpp"
#include "solver/modules/modules.hpp"

namespace sph::solver {
namespace {

class GaugeModule final : public StepModule {
 public:
  GaugeModule(std::vector<GaugeDef> defs, const Run& run)
      : gauges_(std::move(defs), SampleSettings::from_header(run.header),
                std::array<double, 4>{run.header.mass_bound, run.header.mass_bound,
                                      run.header.mass_bound, run.header.mass_fluid}) {}
  void start(Run& run) override {
    if (run.options.restart) gauges_.resume(run.options.rundir, run.time - run.dt_previous);
  }
  void after_pass(Run& run, int pass) override {
    if (pass == 0 && gauges_.due(run.time))
      gauges_.compute(run.time, run.state, *run.decomposition, run.peers);
  }
  void at_output(Run& run) override {
    if (run.rank == 0) gauges_.write(run.options.rundir);
  }

 private:
  GaugeSet gauges_;
};

}  // namespace

std::unique_ptr<StepModule> make_gauge_module(const Run& run) {
  std::vector<GaugeDef> defs = read_gauges(run.case_path, run.constants.dim, run.constants.dp,
                                           run.constants.massfluid, run.time_out);
  if (defs.empty()) return nullptr;
  return std::make_unique<GaugeModule>(std::move(defs), run);
}

}  // namespace sph::solver
