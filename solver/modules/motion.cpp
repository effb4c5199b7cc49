// Prescribed motion and wave paddles (<motion>, <wavepaddles>: solver/motion/motion.hpp):
// pure functions of time, so nothing to checkpoint. The moving rows follow their bodies after
// each position update; under mDBC their normals turn with them, and in SlipMode 2 and 3 the
// correction's velocity keeps its difference from the body's.

#include "solver/motion/motion.hpp"
#include "solver/modules/modules.hpp"

namespace sph::solver {
namespace {

class MotionModule final : public StepModule {
 public:
  MotionModule(MotionSet motion, const Run& run)
      : motion_(std::move(motion)),
        mdbc_(run.mdbc()),
        relative_(run.mdbc() && run.case_def.parameters.slip_mode != 1) {}
  const MotionSet& motion() const { return motion_; }

  void start(Run& run) override {
    run.motion = &motion_;
    // The moving rows start with the body's velocity. A restart finds them in the checkpoint:
    // in SlipMode 2 and 3 that is not the body's, and setting it again would change the bits
    // of the rows the correction does not reach (no normal) against a run that never stopped.
    ParticleState& s = run.state;
    if (!run.options.restart || !relative_)
      motion_.set_velocity(MovingRows{s.pos, s.vel, s.type, s.mk}, run.time);
    if (run.rank == 0 && !run.options.restart) motion_.write_wavemaker_files(run.options.rundir);
  }
  void after_update(Run& run, Stage, double t0, double t1) override {
    ParticleState& s = run.state;
    const std::size_t n = s.owned;
    motion_.move(
        MovingRows{std::span<double>(s.pos.data(), 3 * n), std::span<float>(s.vel.data(), 3 * n),
                   std::span<const std::uint8_t>(s.type.data(), n),
                   std::span<const std::uint16_t>(s.mk.data(), n),
                   mdbc_ ? std::span<float>(s.normal.data(), 3 * n) : std::span<float>()},
        t0, t1, relative_);
  }
  void describe(const Run&, std::vector<std::string>& lines) const override {
    for (const std::string& line : motion_.describe()) lines.push_back("Motion: " + line);
    for (const std::string& line : motion_.warnings()) lines.push_back("Warning: " + line);
  }

 private:
  MotionSet motion_;
  bool mdbc_, relative_;
};

}  // namespace

std::unique_ptr<StepModule> make_motion_module(const Run& run) {
  MotionOptions mo;
  mo.dp = run.constants.dp;
  mo.time_max = run.time_max;
  mo.time_out = run.time_out;
  MotionSet motion = MotionSet::read(run.case_path, run.case_def, mo);
  if (motion.empty()) return nullptr;
  return std::make_unique<MotionModule>(std::move(motion), run);
}

}  // namespace sph::solver
