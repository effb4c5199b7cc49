// The run-time gauges (<special><gauges>, solver/gauges/gauges.hpp): computed after the first
// pass of a step from the particles at the step's start, halo included; written with each
// part; continued from their files on a restart. A force gauge's boundary particles get their
// accelerations in that pass only when the gauge is due: their materials are switched to
// accelerated before it and back after it, so the passes between pay nothing.

#include <algorithm>

#include "core/error.hpp"
#include "solver/gauges/gauges.hpp"
#include "solver/gauges/wall_loads.hpp"
#include "solver/modules/modules.hpp"

namespace sph::solver {
namespace {

class GaugeModule final : public StepModule {
 public:
  GaugeModule(std::vector<GaugeDef> defs, const Run& run)
      : defs_(defs),
        gauges_(std::move(defs), SampleSettings::from_header(run.header),
                std::array<double, 4>{run.header.mass_bound, run.header.mass_bound,
                                      run.header.mass_bound, run.header.mass_fluid}) {}
  void start(Run& run) override {
    if (run.options.restart) gauges_.resume(run.options.rundir, run.time - run.dt_previous);
    // The force gauges' materials (after every module has given its mk theirs): each target
    // must hold boundary particles.
    const MaterialTable& table = run.interactor->materials();
    for (const GaugeDef& g : defs_) {
      if (g.kind != GaugeDef::Kind::kForce) continue;
      unsigned types = 0;
      const std::vector<std::uint8_t> m =
          materials_of_mk(run.state, table, g.mk, run.peers, &types);
      std::string list;
      for (int mk : g.mkbound) list += (list.empty() ? "" : ",") + std::to_string(mk);
      if (m.empty())
        throw InputError({run.case_path, g.line, "force"},
                         "force gauge '" + g.name + "': no particle has mkbound " + list,
                         "name the mkbound of a wall, a moving body or a floating body of the "
                         "case (<target mkbound=\"..\"/>)");
      for (std::uint8_t k : m)
        if (std::find(force_materials_.begin(), force_materials_.end(), k) ==
            force_materials_.end())
          force_materials_.push_back(k);
    }
    for (std::uint8_t k : force_materials_) was_accelerated_.push_back(table[k].accelerated);
  }
  void before_pass(Run& run, int pass) override {
    if (pass != 0 || force_materials_.empty() || !gauges_.force_due(run.time)) return;
    MaterialTable& table = run.interactor->materials();
    for (std::uint8_t k : force_materials_) table.set_accelerated(k, true);
    switched_ = true;
  }
  void after_pass(Run& run, int pass) override {
    if (pass != 0) return;
    if (gauges_.due(run.time))
      gauges_.compute(run.time, run.state, run.derivatives.ace, run.interactor->materials(),
                      *run.decomposition, run.peers);
    if (switched_) {
      MaterialTable& table = run.interactor->materials();
      for (std::size_t k = 0; k < force_materials_.size(); ++k)
        table.set_accelerated(force_materials_[k], was_accelerated_[k]);
      switched_ = false;
    }
  }
  void at_output(Run& run) override {
    if (run.rank == 0) gauges_.write(run.options.rundir);
  }

 private:
  std::vector<GaugeDef> defs_;
  GaugeSet gauges_;
  std::vector<std::uint8_t> force_materials_;  ///< the materials of the force gauges' targets
  std::vector<bool> was_accelerated_;          ///< theirs before a due pass
  bool switched_ = false;
};

}  // namespace

std::unique_ptr<StepModule> make_gauge_module(const Run& run) {
  std::vector<GaugeDef> defs =
      read_gauges(run.case_path, run.constants.dim, run.constants.dp, run.constants.h,
                  run.constants.massfluid, run.time_out, run.case_def.mkfluid_count);
  if (defs.empty()) return nullptr;
  return std::make_unique<GaugeModule>(std::move(defs), run);
}

}  // namespace sph::solver
