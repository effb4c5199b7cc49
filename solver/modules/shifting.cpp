// Particle shifting (Shifting 1 to 3, solver/physics/shifting.hpp): the pass sums grad C and
// div r; before each position update the sums become each fluid particle's displacement.

#include "solver/physics/shifting.hpp"
#include "solver/modules/modules.hpp"

namespace sph::solver {
namespace {

class ShiftingModule final : public StepModule {
 public:
  explicit ShiftingModule(const Run& run) : mode_(run.case_def.parameters.shifting) {
    settings_.dim = run.constants.dim;
    settings_.coef = run.case_def.parameters.shift_coef;
    settings_.tfs = run.case_def.parameters.shift_tfs;
    settings_.h = run.constants.h;
    settings_.max_distance = 0.1 * run.constants.dp;
  }
  void load(Run& run, const Checkpoint*) override { run.derivatives.with_shift = true; }
  void before_update(Run& run, Stage, double dt) override {
    const ShiftCount c = shifting_displacement(run.state, run.derivatives, dt, settings_);
    count_.moved += c.moved;
    count_.capped += c.capped;
  }
  void describe(const Run&, std::vector<std::string>& lines) const override {
    static const char* const kModes[] = {"", "none near boundaries", "none near fixed boundaries",
                                         "full"};
    lines.push_back(format_text("Shifting %d (%s): ShiftCoef %g, ShiftTFS %g%s", mode_,
                                kModes[mode_], settings_.coef, settings_.tfs,
                                settings_.tfs > 0 ? "" : " (no free-surface detection)"));
  }
  void report(Run& run, RunSummary& summary) override {
    std::uint64_t shift[2] = {count_.moved, count_.capped};
    run.peers.sum(std::span<std::uint64_t>(shift));
    summary.shifting = mode_;
    summary.shift_moved = shift[0];
    summary.shift_capped = shift[1];
  }

 private:
  int mode_;
  ShiftSettings settings_;
  ShiftCount count_;  ///< fluid particle-moves shifted and capped, this rank
};

}  // namespace

std::unique_ptr<StepModule> make_shifting_module(const Run& run) {
  if (run.case_def.parameters.shifting == 0) return nullptr;
  return std::make_unique<ShiftingModule>(run);
}

}  // namespace sph::solver
