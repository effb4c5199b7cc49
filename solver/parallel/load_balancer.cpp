#include "solver/parallel/load_balancer.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/timer.hpp"
#include "solver/parallel/exchange.hpp"

namespace sph::solver {

LoadBalancer::LoadBalancer(MPI_Comm comm, double tolerance, std::int64_t interval, bool by_cost)
    : comm_(comm),
      ranks_(Ranks::over(comm)),
      tolerance_(tolerance),
      interval_(interval),
      by_cost_(by_cost) {}

double LoadBalancer::row_load(const ParticleState& s, const std::vector<std::uint32_t>& cost,
                              std::size_t r) const {
  // The measured cost of the last pass (at least 1), when asked for and known for this row;
  // otherwise one per particle.
  if (!by_cost_ || cost.size() != s.owned) return 1.0;
  return std::max<double>(1.0, cost[r]);
}

std::array<double, 2> LoadBalancer::max_and_sum(const ParticleState& s,
                                                const std::vector<std::uint32_t>& cost) const {
  double load = 0;
  for (std::size_t r = 0; r < s.owned; ++r) load += row_load(s, cost, r);
  // Both order-independent: the load is made of whole particles and neighbour counts.
  return {ranks_.max(load), ranks_.sum(load)};
}

std::uint64_t LoadBalancer::partition(const ParticleState& s,
                                      const std::vector<std::uint32_t>& cost,
                                      Decomposition& d) const {
  std::unordered_map<std::uint64_t, double> count;
  for (std::size_t r = 0; r < s.owned; ++r)
    count[d.block_of(s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2])] += row_load(s, cost, r);
  std::vector<std::uint64_t> blocks;
  blocks.reserve(count.size());
  for (const auto& kv : count) blocks.push_back(kv.first);
  std::sort(blocks.begin(), blocks.end());
  std::vector<double> weights;
  weights.reserve(blocks.size());
  for (std::uint64_t b : blocks) weights.push_back(count[b]);
  d.partition(blocks, weights);
  std::uint64_t moved = 0;
  for (std::uint64_t b : blocks) moved += d.owner(b) != ranks_.rank();
  return moved;
}

std::optional<Rebalance> LoadBalancer::maybe_rebalance(std::int64_t step, ParticleState& s,
                                                       const std::vector<std::uint32_t>& cost,
                                                       Decomposition& d, std::uint64_t* migrated) {
  // The load is looked at every interval steps (two reductions), not every step.
  if (ranks_.size() == 1 || step - last_rebalance_ < interval_ || step - last_check_ < interval_)
    return {};
  last_check_ = step;
  const auto [max_before, sum] = max_and_sum(s, cost);
  const double mean = sum / ranks_.size();
  const double before = mean > 0 ? max_before / mean : 1.0;
  if (!(before > tolerance_)) return {};
  Timer t;
  std::uint64_t counts[2] = {partition(s, cost, d), 0};
  counts[1] = migrate(s, d, comm_).sent;
  *migrated = counts[1];
  ranks_.sum(std::span<std::uint64_t>(counts));
  // The cost of a row that migrated is not known here: its new rank counts it as 1 until the
  // next pass, so the figure after uses particle counts when balancing by cost.
  const auto [max_after, sum_after] = max_and_sum(s, cost);
  Rebalance r;
  r.step = step;
  r.imbalance_before = before;
  r.imbalance_after = sum_after > 0 ? max_after / (sum_after / ranks_.size()) : 1.0;
  r.blocks_moved = counts[0];
  r.particles_moved = counts[1];
  r.seconds = t.seconds();
  last_rebalance_ = step;
  return r;
}

}  // namespace sph::solver
