#pragma once
// Cell-linked list: particles sorted by (cell, id) with per-cell ranges, the neighbour search of
// every tool.

#include <cstdint>
#include <span>
#include <vector>

#include "core/scratch_arena.hpp"
#include "neighbour/cell_grid.hpp"

namespace sph {

/// Particles sorted by (cell, id) over a CellGrid, with the offsets of each cell's range.
///
/// build() computes the permutation order() (sorted position -> input index) of a stable
/// counting sort by cell followed by a sort by id inside each cell. The result depends only on
/// the set of (position, id) pairs, not on the input order nor on the number of OpenMP threads
/// (duplicate ids, which should not occur, are ordered by input index).
///
/// With x the fastest cell index, the cells ix-1..ix+1 of one (iy, iz) row form one
/// contiguous range of sorted particles, so for_each_neighbour_range() visits at most 3 ranges
/// in 2D and 9 in 3D.
///
/// `Index` types the particle offsets (order, cell offsets): std::uint32_t (CellList) holds up
/// to 2^32 - 1 particles, the most one process holds in practice, at half the memory;
/// std::uint64_t (CellList64) for more. Cell indices are always 64-bit. Memory, kept between
/// builds: order N Index + cell of each sorted particle N x 8 bytes + offsets (ncells + 1)
/// Index; during a build only, scratch of N x 16 bytes plus ncells Index per counting chunk
/// (at most one chunk per thread, fewer when the grid has more cells than particles), taken
/// from a ScratchArena.
template <class Index>
class BasicCellList {
 public:
  using index_type = Index;

  /// Sorts the particles into `grid`. pos: x y z interleaved (3 doubles per particle; y ignored
  /// in 2D); id: one per particle. Throws sph::Error if pos.size() != 3 id.size() or there are
  /// more particles than Index can count.
  void build(const CellGrid& grid, std::span<const double> pos, std::span<const std::uint64_t> id,
             ScratchArena& scratch);
  /// Same, with scratch memory of its own that goes back when the build ends.
  void build(const CellGrid& grid, std::span<const double> pos, std::span<const std::uint64_t> id) {
    ScratchArena scratch;
    build(grid, pos, id, scratch);
  }

  /// The grid of the last build.
  const CellGrid& grid() const { return grid_; }
  /// Number of particles of the last build.
  std::size_t size() const { return order_.size(); }
  /// Sorted position -> input index.
  std::span<const Index> order() const { return order_; }
  /// Linear cell of each sorted particle (non-decreasing).
  std::span<const std::uint64_t> cell_of_sorted() const { return cell_of_sorted_; }
  /// Offsets, ncells + 1 of them: cell c holds sorted particles [offsets[c], offsets[c + 1]).
  std::span<const Index> cell_offsets() const { return cell_begin_; }
  /// First sorted particle of `cell`.
  Index begin(std::uint64_t cell) const { return cell_begin_[cell]; }
  /// One past the last sorted particle of `cell`.
  Index end(std::uint64_t cell) const { return cell_begin_[cell + 1]; }

  /// Calls f(first, last) for each non-empty contiguous range [first, last) of sorted particles
  /// in the 3^dim cells around `cell` (itself included, clipped at the grid edges): one range
  /// per (iy, iz) row, at most 3 in 2D and 9 in 3D, in increasing cell order (z outer, then y).
  template <class F>
  void for_each_neighbour_range(std::uint64_t cell, F&& f) const {
    for_each_neighbour_range(grid_.coords_of(cell), static_cast<F&&>(f));
  }

  /// Same, from the cell's coordinates (saves the division of coords_of()).
  template <class F>
  void for_each_neighbour_range(const CellCoords& c, F&& f) const {
    const CellCoords& n = grid_.n;
    const std::int32_t s = grid_.span;
    const std::int32_t x_lo = c[0] > s ? c[0] - s : 0;
    const std::int32_t x_hi = c[0] + s < n[0] ? c[0] + s : n[0] - 1;
    const std::int32_t y_lo = c[1] > s ? c[1] - s : 0;  // n[1] == 1 in 2D: y_lo == y_hi == 0
    const std::int32_t y_hi = c[1] + s < n[1] ? c[1] + s : n[1] - 1;
    const std::int32_t z_lo = c[2] > s ? c[2] - s : 0;
    const std::int32_t z_hi = c[2] + s < n[2] ? c[2] + s : n[2] - 1;
    const auto nx = static_cast<std::uint64_t>(n[0]);
    const auto ny = static_cast<std::uint64_t>(n[1]);
    for (std::int32_t z = z_lo; z <= z_hi; ++z) {
      for (std::int32_t y = y_lo; y <= y_hi; ++y) {
        const std::uint64_t row =
            nx * (static_cast<std::uint64_t>(y) + ny * static_cast<std::uint64_t>(z));
        const Index first = cell_begin_[row + static_cast<std::uint64_t>(x_lo)];
        const Index last = cell_begin_[row + static_cast<std::uint64_t>(x_hi) + 1];
        if (first < last) f(first, last);
      }
    }
  }

 private:
  /// One particle while it is sorted inside its cell.
  struct SortKey {
    std::uint64_t id;
    Index input;
  };

  CellGrid grid_;
  std::vector<Index> order_;
  std::vector<std::uint64_t> cell_of_sorted_;
  std::vector<Index> cell_begin_;
};

/// Up to 2^32 - 1 particles (one process).
using CellList = BasicCellList<std::uint32_t>;
/// Any number of particles.
using CellList64 = BasicCellList<std::uint64_t>;

extern template class BasicCellList<std::uint32_t>;
extern template class BasicCellList<std::uint64_t>;

/// Which particles a pass computes. The loop sees the particles in the sorted order of the
/// cell list (hot arrays by sorted position); `row_of_sorted` maps a sorted position to its
/// state row (empty: the same), `targets` lists the sorted positions to compute (empty: all of
/// them). With halos, a rank's border pass runs over a list of owned and halo particles and
/// computes only the owned ones.
struct PassRows {
  std::span<const std::uint32_t> row_of_sorted;
  std::span<const std::uint32_t> targets;
};

}  // namespace sph
