// Exclusion (solver/run/exclusion.hpp): after each step the fluid particles out of the domain,
// with a density outside [RhopOutMin, RhopOutMax] or a non-finite value are taken out and
// recorded (run.log, parts/excluded.h5, the checkpoint); the run stops when more than
// PartsOutMax of the fluid has gone.

#include "solver/run/exclusion.hpp"
#include "core/error.hpp"
#include "solver/modules/modules.hpp"
#include "solver/output/run_output.hpp"

namespace sph::solver {
namespace {

class ExclusionModule final : public StepModule {
 public:
  explicit ExclusionModule(const Run& run) {
    const SimulationDomain& d = run.case_def.domain;
    rule_.rho_min = run.case_def.parameters.rhop_out_min;
    rule_.rho_max = run.case_def.parameters.rhop_out_max;
    for (int a = 0; a < 3; ++a) {
      if (d.posmin[a].relative || d.posmax[a].relative) {
        throw IoError(run.case_path,
                      "the simulation domain is not resolved (it still says \"default\"): this "
                      "case.xml was not written by gencase");
      }
      rule_.domain[0][a] = d.posmin[a].absolute;
      rule_.domain[1][a] = d.posmax[a].absolute;
    }
    if (run.constants.dim == 2) {
      rule_.domain[0].y = -1e300;  // the plane: y plays no part
      rule_.domain[1].y = 1e300;
    }
    stop_count_ = run.case_def.parameters.parts_out_max * static_cast<double>(run.initial_fluid);
  }

  void load(Run& run, const Checkpoint* restart) override {
    if (!restart) return;
    excluded_ = restart->excluded;
    for (const ExcludedParticle& e : excluded_) run.id_end = std::max(run.id_end, e.id + 1);
  }

  void after_step(Run& run) override {
    const std::size_t before = excluded_.size();
    exclude_particles(run.state, run.derivatives.candidates, rule_, run.time, run.step, excluded_);
    share_exclusions(run.peers, excluded_, before);
    if (excluded_.size() == before) return;
    for (std::size_t k = before; k < excluded_.size() && k < before + 5; ++k) {
      const ExcludedParticle& e = excluded_[k];
      run.say(format_text("Excluded particle %llu at (%.4g, %.4g, %.4g), t %.6g: %s",
                          static_cast<unsigned long long>(e.id), e.pos[0], e.pos[1], e.pos[2],
                          e.time, exclusion_reason_name(e.reason)));
    }
    if (excluded_.size() - before > 5)
      run.say(format_text("... and %zu more at this step", excluded_.size() - before - 5));
    run.parts->write_excluded(excluded_);
    run.particles -= excluded_.size() - before;
  }

  std::optional<std::string> stop_reason(Run& run) override {
    if (!(static_cast<double>(excluded_.size()) > stop_count_)) return std::nullopt;
    run.say(
        format_text("Stopping: %zu fluid particles excluded, more than the limit %.0f "
                    "(PartsOutMax/MinFluidStop)",
                    excluded_.size(), stop_count_));
    return "parts out limit";
  }

  void save(const Run&, Checkpoint& c) const override { c.excluded = excluded_; }
  void report(Run&, RunSummary& summary) override {
    for (const ExcludedParticle& e : excluded_) ++summary.excluded[exclusion_reason_name(e.reason)];
  }

 private:
  ExclusionRule rule_;  ///< the domain and the density bounds
  double stop_count_ = 0;
  std::vector<ExcludedParticle> excluded_;  ///< every rank's, in the same order
};

}  // namespace

std::unique_ptr<StepModule> make_exclusion_module(const Run& run) {
  return std::make_unique<ExclusionModule>(run);
}

}  // namespace sph::solver
