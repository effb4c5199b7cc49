// The trace field (BREAKWATER_TRACE_FIELD=1, solver/state/trace_field.hpp): filled at the
// start of a run, checked when read from a checkpoint and after each exchange of a step.

#include "core/error.hpp"
#include "solver/modules/modules.hpp"
#include "solver/state/trace_field.hpp"

namespace sph::solver {
namespace {

class TraceModule final : public StepModule {
 public:
  std::vector<Field> fields() const override { return {Field::trace}; }
  void load(Run& run, const Checkpoint* restart) override {
    ParticleState& s = run.state;
    if (!restart) {
      fill_trace(s);
      return;
    }
    if (run.peers.max(s.owned > 0 && !s.has(Field::trace) ? 1 : 0))
      throw IoError(run.options.rundir + "/checkpoint.h5",
                    "BREAKWATER_TRACE_FIELD=1 but the checkpoint holds no trace dataset: it was "
                    "written by a run without the variable; restart without it, or run from the "
                    "start");
    check_trace(s, "read from the checkpoint");
  }
  void after_pass(Run& run, int pass) override {
    check_trace(run.state,
                pass == 0 ? "after the first pass's halo exchange" : "after the halo refresh");
  }
};

}  // namespace

std::unique_ptr<StepModule> make_trace_module(const Run&) {
  if (!trace_field_requested()) return nullptr;
  return std::make_unique<TraceModule>();
}

}  // namespace sph::solver
