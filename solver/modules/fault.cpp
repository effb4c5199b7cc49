// Fault injection for the failure tests: BREAKWATER_FAULT=RANK:STEP makes that rank throw at
// the start of that step (the other ranks must stop too, not hang).

#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"
#include "solver/modules/modules.hpp"

namespace sph::solver {
namespace {

class FaultModule final : public StepModule {
 public:
  FaultModule(int rank, std::int64_t step) : rank_(rank), step_(step) {}
  void before_step(Run& run) override {
    if (run.rank == rank_ && run.step + 1 == step_)
      throw Error(format_text("injected fault (BREAKWATER_FAULT=%d:%lld) at step %lld", rank_,
                              static_cast<long long>(step_), static_cast<long long>(step_)));
  }

 private:
  int rank_;
  std::int64_t step_;
};

}  // namespace

std::unique_ptr<StepModule> make_fault_module(const Run&) {
  const char* fault = std::getenv("BREAKWATER_FAULT");
  long long r = -1, st = -1;
  if (!fault || std::sscanf(fault, "%lld:%lld", &r, &st) != 2) return nullptr;
  return std::make_unique<FaultModule>(static_cast<int>(r), st);
}

}  // namespace sph::solver
