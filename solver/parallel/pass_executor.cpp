#include "solver/parallel/pass_executor.hpp"

#include <algorithm>
#include <limits>

namespace sph::solver {

CellGrid bounding_grid(const CellGrid& global, std::span<const double> pos) {
  const std::size_t rows = pos.size() / 3;
  if (rows == 0) return global.sub({0, 0, 0}, {0, 0, 0});
  const std::int64_t n = static_cast<std::int64_t>(rows);
  constexpr std::int32_t kTop = std::numeric_limits<std::int32_t>::max();
  std::int32_t lo0 = kTop, lo1 = kTop, lo2 = kTop, hi0 = 0, hi1 = 0, hi2 = 0;
#pragma omp parallel for schedule(static) reduction(min                            \
                                                    : lo0, lo1, lo2) reduction(max \
                                                                               : hi0, hi1, hi2)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    const CellCoords c = global.global_coords(pos[3 * r], pos[3 * r + 1], pos[3 * r + 2]);
    lo0 = std::min(lo0, c[0]);
    lo1 = std::min(lo1, c[1]);
    lo2 = std::min(lo2, c[2]);
    hi0 = std::max(hi0, c[0]);
    hi1 = std::max(hi1, c[1]);
    hi2 = std::max(hi2, c[2]);
  }
  CellGrid g = global.sub({lo0, lo1, lo2}, {hi0, hi1, hi2});
  g.span = global.span;
  return g;
}

PassExecutor::PassExecutor(const CellGrid& grid, Halo* halo, ScratchArena& scratch,
                           RankFigures& figures)
    : grid_(grid), halo_(halo), scratch_(scratch), figures_(figures) {}

void PassExecutor::begin_step(ParticleState& s, Decomposition& d) {
  Timer t;
  cells_.build(bounding_grid(grid_, s.pos), s.pos, s.id, scratch_);
  s.permute(cells_.order(), scratch_);
  figures_.compute_seconds += t.seconds();
  halo_here_ = merged_ready_ = false;
  if (!halo_) return;
  t.restart();
  halo_->plan(s, d);
  figures_.communication_seconds += t.seconds();
  halo_rows_sum_ += halo_->halo_size();
  halo_sent_sum_ += halo_->sent_rows();
}

bool PassExecutor::post(const ParticleState& s, HaloNeed need) {
  if (need == HaloNeed::kAsIs || (need == HaloNeed::kPresent && halo_here_)) return false;
  posted_full_ = !halo_here_;
  if (posted_full_) {
    halo_->post_full(s);
  } else {
    halo_->post_refresh(s);
  }
  return true;
}

void PassExecutor::finish(ParticleState& s) {
  figures_.wait_seconds += posted_full_ ? halo_->finish_full(s) : halo_->finish_refresh(s);
  halo_here_ = true;
}

void PassExecutor::build_merged(const ParticleState& s) {
  // Border particles over the owned particles they may see and the halo together, sorted by
  // (cell, id): their neighbour ranges hold what they hold on one rank.
  const std::vector<std::uint8_t>& near = halo_->near_border();
  merged_rows_.clear();
  for (std::size_t r = 0; r < s.owned; ++r)
    if (near[r]) merged_rows_.push_back(static_cast<std::uint32_t>(r));
  for (std::size_t r = s.owned; r < s.size(); ++r)
    merged_rows_.push_back(static_cast<std::uint32_t>(r));
  merged_pos_.resize(3 * merged_rows_.size());
  merged_id_.resize(merged_rows_.size());
  for (std::size_t k = 0; k < merged_rows_.size(); ++k) {
    const std::size_t r = merged_rows_[k];
    for (int c = 0; c < 3; ++c) merged_pos_[3 * k + c] = s.pos[3 * r + c];
    merged_id_[k] = s.id[r];
  }
  merged_.build(bounding_grid(grid_, merged_pos_), merged_pos_, merged_id_, scratch_);
  const auto order = merged_.order();
  row_of_sorted_.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) row_of_sorted_[k] = merged_rows_[order[k]];
  border_targets_.clear();
  const std::vector<std::uint8_t>& border = halo_->border();
  for (std::size_t k = 0; k < row_of_sorted_.size(); ++k) {
    const std::uint32_t r = row_of_sorted_[k];
    if (r < s.owned && border[r]) border_targets_.push_back(static_cast<std::uint32_t>(k));
  }
  merged_ready_ = true;
}

}  // namespace sph::solver
