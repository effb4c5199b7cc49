// Load balancing under MPI (solver/parallel/load_balancer.hpp): between steps, a repartition
// of the blocks when the most loaded rank carries more than the tolerance over the mean.

#include "solver/modules/modules.hpp"
#include "solver/parallel/load_balancer.hpp"

namespace sph::solver {
namespace {

class BalanceModule final : public StepModule {
 public:
  explicit BalanceModule(const Run& run) : by_cost_(run.options.balance_by_cost) {}
  void start(Run& run) override { run.balancer->start_at(run.step); }
  void between_steps(Run& run) override {
    std::uint64_t migrated = 0;
    const std::optional<Rebalance> r = run.balancer->maybe_rebalance(
        run.step, run.state, run.derivatives.candidates, *run.decomposition, &migrated);
    if (!r) return;
    run.figures.migrated_out += migrated;
    run.figures.communication_seconds += r->seconds;
    ++rebalances_;
    run.say(format_text(
        "Rebalance at step %lld: max/mean %s %.3f -> %.3f, %llu blocks and %llu particles moved, "
        "%.3g s",
        static_cast<long long>(r->step), by_cost_ ? "cost" : "particles", r->imbalance_before,
        r->imbalance_after, static_cast<unsigned long long>(r->blocks_moved),
        static_cast<unsigned long long>(r->particles_moved), r->seconds));
  }
  void report(Run&, RunSummary& summary) override { summary.rebalances = rebalances_; }

 private:
  bool by_cost_;
  int rebalances_ = 0;
};

}  // namespace

std::unique_ptr<StepModule> make_balance_module(const Run& run) {
  return std::make_unique<BalanceModule>(run);
}

}  // namespace sph::solver
