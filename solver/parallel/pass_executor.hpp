#pragma once
// The one way a pass over the owned particles runs beside the halo (docs/DESIGN.md, "Parallel
// design"): the interior rows (every neighbour owned) first, over the owned cell list, while
// the halo's messages are in flight; then the border rows, over a cell list of the owned rows
// near the border and the halo rows together, sorted by (cell, id) so that their neighbour
// ranges hold what they hold on one rank. The interaction loop, mDBC's correction and the
// no-penetration condition all run through it; on one rank it is one call over the owned list.

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <span>
#include <vector>

#include "core/scratch_arena.hpp"
#include "core/timer.hpp"
#include "neighbour/cell_list.hpp"
#include "solver/output/run_report.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/exchange.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// What a pass needs of the halo before its border rows run.
enum class HaloNeed {
  kAsIs,     ///< the halo rows as they are (a pass after another in the same state)
  kPresent,  ///< the halo rows of this step, exchanged in full if not yet (mDBC's correction)
  kCurrent,  ///< the owned rows' present values: the full exchange, or a refresh if done
};

class PassExecutor {
 public:
  /// `grid`: the global grid; `halo`: null on one rank. Timings go to `figures`.
  PassExecutor(const CellGrid& grid, Halo* halo, ScratchArena& scratch, RankFigures& figures);

  /// At the start of a step: sorts the owned rows of `s` (no halo) by (cell, id) into the owned
  /// cell list, then plans the halo (collective).
  void begin_step(ParticleState& s, Decomposition& d);
  /// The owned cell list (the state's rows are in its order).
  const CellList& cells() const { return cells_; }

  /// The interior rows' calls while messages are in flight: between them the messages
  /// progress (MPI moves large messages only inside MPI calls).
  static constexpr std::size_t kChunks = 8;

  /// Runs one pass: `load(cells, row_of_sorted)` once per cell list, then `compute(cells,
  /// rows)` (PassRows) over the interior rows, in `chunks` calls while messages are in flight
  /// (one otherwise), then over the border rows once the halo is there. With kAsIs no message
  /// is sent. Work whose every call costs a pass over the whole list (mDBC's counts of fluid
  /// per position) asks for fewer chunks.
  template <class Load, class Compute>
  requires std::invocable<Compute&, const CellList&, const PassRows&>
  void run(ParticleState& s, HaloNeed need, Load&& load, Compute&& compute,
           std::size_t chunks = kChunks);
  /// Same, for work that loads nothing.
  template <class Compute>
  void run(ParticleState& s, HaloNeed need, Compute&& compute, std::size_t chunks = kChunks) {
    run(
        s, need, [](const CellList&, std::span<const std::uint32_t>) {}, compute, chunks);
  }

  /// The halo rows received, summed over the steps; rows sent likewise.
  std::uint64_t halo_rows_sum() const { return halo_rows_sum_; }
  std::uint64_t halo_sent_sum() const { return halo_sent_sum_; }
  /// Passes with a halo exchange, and those whose messages had arrived when the interior
  /// work ended.
  std::uint64_t passes() const { return passes_; }
  std::uint64_t passes_hidden() const { return passes_hidden_; }

 private:
  /// Posts what `need` asks for (true: something was posted).
  bool post(const ParticleState& s, HaloNeed need);
  void finish(ParticleState& s);
  void build_merged(const ParticleState& s);  ///< the border, near-border and halo rows

  const CellGrid& grid_;
  Halo* halo_;
  ScratchArena& scratch_;
  RankFigures& figures_;
  CellList cells_;   ///< owned rows (the state is sorted by it)
  CellList merged_;  ///< owned and halo rows, for border particles
  std::vector<std::uint32_t> row_of_sorted_, border_targets_, merged_rows_;
  std::vector<double> merged_pos_;
  std::vector<std::uint64_t> merged_id_;
  bool halo_here_ = false;     ///< this step's halo rows are in the state
  bool merged_ready_ = false;  ///< merged_ lists this step's halo
  bool posted_full_ = false;   ///< the exchange in flight is the full one
  std::uint64_t halo_rows_sum_ = 0, halo_sent_sum_ = 0, passes_ = 0, passes_hidden_ = 0;
};

/// The grid of the cells `pos` (3 per row) occupy in `global`, with its span.
CellGrid bounding_grid(const CellGrid& global, std::span<const double> pos);

template <class Load, class Compute>
requires std::invocable<Compute&, const CellList&, const PassRows&>
void PassExecutor::run(ParticleState& s, HaloNeed need, Load&& load, Compute&& compute,
                       std::size_t chunks) {
  Timer t;
  if (!halo_) {
    load(cells_, std::span<const std::uint32_t>{});
    compute(cells_, PassRows{});
    figures_.compute_seconds += t.seconds();
    return;
  }
  const bool posted = post(s, need);
  figures_.communication_seconds += t.seconds();
  t.restart();
  // Interior rows: all their neighbours are owned, and their neighbour ranges in the owned
  // list hold the same particles in the same order as in a list with the halo. In chunks,
  // testing the messages between them: the tests are what lets the transfer progress behind
  // the computation.
  const std::vector<std::uint32_t>& interior = halo_->interior_rows();
  load(cells_, std::span<const std::uint32_t>{});
  const std::size_t pieces = posted ? std::max<std::size_t>(1, chunks) : 1;
  const std::size_t n = interior.size();
  bool arrived = !posted;
  for (std::size_t c = 0; c < pieces; ++c) {
    const std::size_t lo = n * c / pieces, hi = n * (c + 1) / pieces;
    if (hi > lo) {
      PassRows rows;
      rows.targets = std::span<const std::uint32_t>(interior).subspan(lo, hi - lo);
      compute(cells_, rows);
    }
    if (!arrived) arrived = halo_->arrived();
  }
  figures_.compute_seconds += t.seconds();
  if (posted) {
    ++passes_;
    if (arrived) ++passes_hidden_;
    finish(s);
  }
  if (n == s.owned) return;  // no border row on this rank
  t.restart();
  if (!merged_ready_) build_merged(s);
  load(merged_, std::span<const std::uint32_t>(row_of_sorted_));
  compute(merged_, PassRows{row_of_sorted_, border_targets_});
  figures_.compute_seconds += t.seconds();
}

}  // namespace sph::solver
