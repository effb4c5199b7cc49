#pragma once
// The load balancer (docs/DESIGN.md, "Parallel design"): the first partition of the blocks
// over the ranks, and after each step, at most every `interval` steps, a repartition when the
// most loaded rank carries more than `tolerance` times the mean, followed by the migration
// of the particles whose block changed owner. Blocks weigh their particle count, or with
// `by_cost` their particles' measured cost (Derivatives::candidates of the last pass).

#include <mpi.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/ranks.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// One repartition (run.log and run.json).
struct Rebalance {
  std::int64_t step = 0;
  double imbalance_before = 0, imbalance_after = 0;
  std::uint64_t particles_moved = 0, blocks_moved = 0;
  double seconds = 0;
};

class LoadBalancer {
 public:
  LoadBalancer(MPI_Comm comm, double tolerance, std::int64_t interval, bool by_cost);

  /// HSFC over the blocks of the owned rows of `s` (collective); returns how many of this
  /// rank's blocks changed owner. `cost`: the last pass's cost of each row (may be empty).
  std::uint64_t partition(const ParticleState& s, const std::vector<std::uint32_t>& cost,
                          Decomposition& d) const;
  /// The steps are counted from `step` (the first of a run or a restart).
  void start_at(std::int64_t step) { last_rebalance_ = last_check_ = step; }
  /// After step `step`: repartitions and migrates when due and the load is out of balance
  /// (collective); returns what it did, or nothing. `migrated` receives the rows this rank sent.
  std::optional<Rebalance> maybe_rebalance(std::int64_t step, ParticleState& s,
                                           const std::vector<std::uint32_t>& cost, Decomposition& d,
                                           std::uint64_t* migrated);
  bool by_cost() const { return by_cost_; }

 private:
  /// A row's weight: its measured cost (at least 1) when asked for and known, else 1.
  double row_load(const ParticleState& s, const std::vector<std::uint32_t>& cost,
                  std::size_t r) const;
  std::array<double, 2> max_and_sum(const ParticleState& s,
                                    const std::vector<std::uint32_t>& cost) const;

  MPI_Comm comm_;
  Ranks ranks_;
  double tolerance_;
  std::int64_t interval_;
  bool by_cost_;
  std::int64_t last_rebalance_ = 0, last_check_ = 0;
};

}  // namespace sph::solver
