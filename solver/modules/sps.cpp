// Laminar + SPS viscosity (ViscoTreatment 2): each particle's stress tau / rho from the last
// pass's velocity gradient, read by the next pass (its own and its neighbours', so it goes
// with the halo); zero before the first pass, carried by the checkpoint.

#include <algorithm>

#include "core/error.hpp"
#include "solver/modules/modules.hpp"

namespace sph::solver {
namespace {

class SpsModule final : public StepModule {
 public:
  std::vector<Field> fields() const override { return {Field::tau}; }
  void load(Run& run, const Checkpoint* restart) override {
    ParticleState& s = run.state;
    run.derivatives.with_tau = true;
    if (!restart) {
      s.set_has(Field::tau, true);
      s.tau.assign(6 * s.owned, 0.0f);
    } else if (!s.has(Field::tau) || s.tau.size() != 6 * s.owned) {
      throw IoError(run.options.rundir + "/checkpoint.h5",
                    "the case uses ViscoTreatment 2 (laminar + SPS) but the checkpoint holds no "
                    "sps_tau dataset for its particles (written by a run with another "
                    "viscosity?): restart from a checkpoint of this case, or run from the start "
                    "without --restart");
    }
  }
  void after_pass(Run& run, int) override {
    // The pass has read every particle's tau (owned and halo): the owned rows take the new one.
    std::copy_n(run.derivatives.tau.begin(), 6 * run.state.owned, run.state.tau.begin());
  }
};

}  // namespace

std::unique_ptr<StepModule> make_sps_module(const Run& run) {
  if (run.case_def.parameters.visco_treatment != 2) return nullptr;
  return std::make_unique<SpsModule>();
}

}  // namespace sph::solver
