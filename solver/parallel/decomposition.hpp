#pragma once
// The decomposition of the global cell grid among MPI ranks (docs/DESIGN.md, "Parallel
// design"). The unit is a block of span^dim cells (an edge of 2h, the kernel support), so one
// block layer is a complete halo. Zoltan's Hilbert space-filling curve (HSFC) cuts the curve
// through the non-empty blocks into one segment per rank, weighted by particle count; the cuts
// are kept (KEEP_CUTS), so any rank can find the owner of any block, empty or not, without a
// table: owner() drops the block's centre on the curve (Zoltan_LB_Point_Assign).
//
// Because every rank holds the same cuts, ownership is one global function of the block, and
// the physics never depends on it: results are the same for any number of ranks.

#include <mpi.h>

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "neighbour/cell_grid.hpp"

struct Zoltan_Struct;

namespace sph::solver {

/// Integer block coordinates (bx, by, bz); by == 0 in 2D.
using BlockCoords = std::array<std::int32_t, 3>;

class Decomposition {
 public:
  /// `global`: the global cell grid; blocks are `block_cells` cells on each axis.
  Decomposition(MPI_Comm comm, const CellGrid& global, int block_cells);
  ~Decomposition();
  Decomposition(const Decomposition&) = delete;
  Decomposition& operator=(const Decomposition&) = delete;

  /// Collective: cuts the curve through the blocks the ranks pass (global block ids, with
  /// weights; a block may be passed by several ranks with parts of its weight) into one
  /// segment per rank, and forgets every cached owner.
  void partition(std::span<const std::uint64_t> blocks, std::span<const double> weights);

  /// Rank owning `block` (cached after the first question).
  int owner(std::uint64_t block);

  /// The block holding a position (its global cell clamped into the grid, as the cell lists do).
  std::uint64_t block_of(double x, double y, double z) const {
    const CellCoords c = grid_.global_coords(x, y, z);
    return block_index({c[0] / block_cells_, c[1] / block_cells_, c[2] / block_cells_});
  }
  std::uint64_t block_index(const BlockCoords& b) const {
    return static_cast<std::uint64_t>(b[0]) +
           static_cast<std::uint64_t>(nb_[0]) *
               (static_cast<std::uint64_t>(b[1]) +
                static_cast<std::uint64_t>(nb_[1]) * static_cast<std::uint64_t>(b[2]));
  }
  BlockCoords block_coords(std::uint64_t block) const {
    const auto nx = static_cast<std::uint64_t>(nb_[0]), ny = static_cast<std::uint64_t>(nb_[1]);
    const std::uint64_t row = block / nx;
    return {static_cast<std::int32_t>(block - row * nx), static_cast<std::int32_t>(row % ny),
            static_cast<std::int32_t>(row / ny)};
  }
  /// Calls f(block) for the up to 3^dim blocks around `block` (itself included), in the grid.
  template <class F>
  void for_each_adjacent(std::uint64_t block, F&& f) const {
    const BlockCoords b = block_coords(block);
    const int dy = grid_.dim == 3 ? 1 : 0;
    for (int z = b[2] - 1; z <= b[2] + 1; ++z) {
      if (z < 0 || z >= nb_[2]) continue;
      for (int y = b[1] - dy; y <= b[1] + dy; ++y) {
        if (y < 0 || y >= nb_[1]) continue;
        for (int x = b[0] - 1; x <= b[0] + 1; ++x) {
          if (x < 0 || x >= nb_[0]) continue;
          f(block_index({x, y, z}));
        }
      }
    }
  }
  /// Global cells lo..hi (inclusive) of a block.
  void block_cells(std::uint64_t block, CellCoords& lo, CellCoords& hi) const;

  int rank() const { return rank_; }
  int size() const { return size_; }
  int block_edge_cells() const { return block_cells_; }
  const CellGrid& grid() const { return grid_; }
  /// Times partition() ran.
  int partitions() const { return partitions_; }

 private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  CellGrid grid_;
  int block_cells_;
  BlockCoords nb_{1, 1, 1};
  Zoltan_Struct* zz_ = nullptr;
  std::unordered_map<std::uint64_t, int> owners_;
  int partitions_ = 0;
  // What the Zoltan callbacks read during partition().
  std::vector<std::uint64_t> objects_;
  std::vector<double> weights_;
  friend struct ZoltanCallbacks;
  void centre(std::uint64_t block, double* xyz) const;  ///< dim coordinates (x, z in 2D)
};

}  // namespace sph::solver
