// Damping zones (<damping>, solver/motion/damping.hpp): the fluid's velocity is reduced in
// each zone at the end of every step.

#include "solver/motion/damping.hpp"
#include "solver/modules/modules.hpp"

namespace sph::solver {
namespace {

class DampingModule final : public StepModule {
 public:
  explicit DampingModule(Damping damping) : damping_(std::move(damping)) {}
  void end_step(Run& run, double dt) override {
    ParticleState& s = run.state;
    damping_.apply(s.pos, s.vel, s.type, s.owned, dt);
  }
  void describe(const Run&, std::vector<std::string>& lines) const override {
    for (const std::string& line : damping_.describe()) lines.push_back("Damping: " + line);
  }

 private:
  Damping damping_;
};

}  // namespace

std::unique_ptr<StepModule> make_damping_module(const Run& run) {
  Damping damping = Damping::read(run.case_path, run.case_def);
  if (damping.empty()) return nullptr;
  return std::make_unique<DampingModule>(std::move(damping));
}

}  // namespace sph::solver
