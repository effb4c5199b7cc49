// mDBC (Boundary 2): the boundary particles' density (and in SlipMode 2 and 3 their velocity)
// from the fluid around their ghost nodes, at the first pass of each step, before the loop
// reads them; with NoPenetration 1 the no-penetration condition after it. The normals come
// with the particles (initial.h5 or the checkpoint); blocks are widened by the longest one,
// so a border particle's ghost node has its whole support in the halo.

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "solver/modules/modules.hpp"
#include "solver/motion/motion.hpp"
#include "solver/physics/mdbc.hpp"

namespace sph::solver {
namespace {

class MdbcModule final : public StepModule {
 public:
  explicit MdbcModule(const Run& run)
      : settings_(MdbcSettings::of(run.case_def, run.constants, run.header.dp)),
        no_penetration_(run.case_def.parameters.no_penetration == 1) {}
  std::vector<Field> fields() const override { return {Field::normal}; }

  void load(Run& run, const Checkpoint*) override {
    ParticleState& s = run.state;
    const int lacking = run.peers.max(s.owned > 0 && s.normal.size() != 3 * s.owned ? 1 : 0);
    if (lacking)
      throw IoError(run.options.restart ? run.options.rundir + "/checkpoint.h5" : run.initial_path,
                    "the case asks for mDBC (parameter Boundary 2) but the file holds no normal "
                    "dataset for its particles: run gencase again on the case (it writes the "
                    "normals), and restart only from a checkpoint of an mDBC run");
    s.set_has(Field::normal, true);
    s.normal.resize(3 * s.owned);
    double longest = 0;
    for (std::size_t r = 0; r < s.owned; ++r) {
      const float* n = s.normal.data() + 3 * r;
      longest = std::max(
          longest, std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]));
    }
    longest_normal_ = run.peers.max(longest);
  }
  double reach(const Run&) const override { return longest_normal_; }
  void start(Run& run) override {
    if (run.halo) run.halo->carry(Field::normal, no_penetration_);
  }

  void before_pass(Run& run, int pass) override {
    if (pass != 0) return;
    // SlipMode 2 and 3 mirror the fluid's velocity relative to the wall's: the moving rows'
    // wall velocity now (fixed rows' is zero; without motion every wall is at rest).
    ParticleState& s = run.state;
    std::span<const float> wall;
    if (settings_.slip_mode != 1 && run.motion && !run.motion->empty()) {
      const std::size_t n = s.owned;
      wall_vel_.assign(3 * n, 0.0f);
      run.motion->set_velocity(MovingRows{std::span<double>(s.pos.data(), 3 * n), wall_vel_,
                                          std::span<const std::uint8_t>(s.type.data(), n),
                                          std::span<const std::uint16_t>(s.mk.data(), n)},
                               run.time);
      wall = wall_vel_;
    }
    // The ghost nodes of border rows need this step's halo; the loop's pass then refreshes it
    // with the corrected rows.
    // The interior in two calls (each first counts the fluid of the whole list): one while
    // the messages travel, one after a test has moved them on.
    run.passes->run(
        s, HaloNeed::kPresent,
        [&](const CellList& cells, const PassRows& rows) {
          mdbc_correct(s, cells, rows.row_of_sorted, rows.targets, settings_, run.scratch, wall);
        },
        2);
    if (!no_penetration_) return;
    const bool verlet = !run.symplectic();
    run.passes->run(s, HaloNeed::kAsIs, [&](const CellList& cells, const PassRows& rows) {
      changed_ += mdbc_no_penetration(s, cells, rows.row_of_sorted, rows.targets, settings_, verlet,
                                      run.scratch);
    });
  }

  void describe(const Run& run, std::vector<std::string>& lines) const override {
    const Parameters& p = run.case_def.parameters;
    for (const std::string& line : mdbc_warnings(p.boundary, p.slip_mode, p.visco_treatment))
      lines.push_back("Warning: " + line);
  }
  void report(Run& run, RunSummary& summary) override {
    summary.no_penetration = run.peers.sum(changed_);
  }

 private:
  MdbcSettings settings_;
  bool no_penetration_ = false;
  double longest_normal_ = 0;
  /// SlipMode 2 and 3 with moving boundaries: each owned row's wall velocity at the step's
  /// start (zero for fixed rows), refilled before each correction.
  std::vector<float> wall_vel_;
  std::uint64_t changed_ = 0;  ///< fluid particle-steps the no-penetration condition changed
};

}  // namespace

std::unique_ptr<StepModule> make_mdbc_module(const Run& run) {
  if (!run.mdbc()) return nullptr;
  return std::make_unique<MdbcModule>(run);
}

}  // namespace sph::solver
