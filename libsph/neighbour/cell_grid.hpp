#pragma once
// The regular grid of cells (size >= the kernel support 2h) that the neighbour search sorts
// particles into.

#include <array>
#include <cstdint>

#include "core/vec3.hpp"

namespace sph {

/// Integer cell coordinates (ix, iy, iz); in 2D iy is always 0.
using CellCoords = std::array<std::int32_t, 3>;

/// A box of n[0] x n[1] x n[2] cubic cells of edge `cell_size` starting at `origin`.
///
/// Cell index, x fastest: c = ix + n[0] * (iy + n[1] * iz), so the cells ix-1..ix+1 of one
/// (iy, iz) row are consecutive. In 2D the plane is x-z (the DualSPHysics convention): n[1] == 1,
/// iy == 0 and positions' y is ignored.
///
/// Positions outside the box are clamped into the edge cells. Clamping is monotone and never
/// moves two points' cells further apart, so two points closer than `cell_size` still lie in
/// the same or adjacent cells: the neighbour search stays exact (edge cells just grow denser).
struct CellGrid {
  Vec3 origin;                 ///< lower corner of cell (0, 0, 0)
  double cell_size = 1.0;      ///< edge of a cell; must be >= the search radius (2h)
  double inv_cell_size = 1.0;  ///< 1 / cell_size
  /// Neighbour cells visited on each side: cell_size >= radius / span. 1 (cells of the search
  /// radius, 3^dim cells) or 2 (cells of half the radius: 5^dim cells of an eighth the
  /// volume each in 3D, so 42 % fewer candidate pairs in 3D and 31 % in 2D).
  std::int32_t span = 1;
  CellCoords n{1, 1, 1};  ///< cells per axis (n[1] == 1 in 2D)
  int dim = 3;            ///< 2 (x-z plane) or 3
  /// A sub-grid (one rank's part of the global grid) keeps the global origin and numbering:
  /// global cell (ix, iy, iz) is local cell (ix, iy, iz) - first. `whole` is the global grid's
  /// n. A particle's global cell is computed (and clamped) exactly as on the global grid, so
  /// every rank puts it in the same cell, bit for bit.
  CellCoords first{0, 0, 0};
  CellCoords whole{1, 1, 1};

  /// The grid from `lower` with cells of `cell_size` that covers [lower, upper]: n[a] =
  /// max(1, ceil((upper[a] - lower[a]) / cell_size)). Throws sph::Error for dim not 2 or 3, a
  /// cell size that is not positive and finite, upper < lower, or more than 2^31 - 1 cells on
  /// an axis or 2^40 in all.
  static CellGrid covering(const Vec3& lower, const Vec3& upper, double cell_size, int dim);

  /// The sub-grid of this (global) grid's cells lo..hi (inclusive, clamped into the grid).
  CellGrid sub(const CellCoords& lo, const CellCoords& hi) const;

  /// Global cell coordinates of p (clamped into the global grid).
  CellCoords global_coords(double x, double y, double z) const {
    return {axis_coord(x - origin.x, whole[0]), dim == 3 ? axis_coord(y - origin.y, whole[1]) : 0,
            axis_coord(z - origin.z, whole[2])};
  }

  /// Total number of cells n[0] n[1] n[2].
  std::uint64_t count() const {
    return static_cast<std::uint64_t>(n[0]) * static_cast<std::uint64_t>(n[1]) *
           static_cast<std::uint64_t>(n[2]);
  }

  /// Coordinates of the cell that holds p, clamped into the grid (NaN goes to cell 0).
  CellCoords coords(const Vec3& p) const { return coords(p.x, p.y, p.z); }
  /// Same, from the three components (e.g. one row of an interleaved xyz array).
  CellCoords coords(double x, double y, double z) const {
    const CellCoords g = global_coords(x, y, z);
    return {local(g[0], 0), local(g[1], 1), local(g[2], 2)};
  }

  /// Linear index of cell c (x fastest).
  std::uint64_t index(const CellCoords& c) const {
    return static_cast<std::uint64_t>(c[0]) +
           static_cast<std::uint64_t>(n[0]) *
               (static_cast<std::uint64_t>(c[1]) +
                static_cast<std::uint64_t>(n[1]) * static_cast<std::uint64_t>(c[2]));
  }

  /// Linear index of the cell that holds p (clamped).
  std::uint64_t cell_of(const Vec3& p) const { return index(coords(p)); }

  /// Inverse of index(): the coordinates of linear cell `cell` (< count()).
  CellCoords coords_of(std::uint64_t cell) const {
    const auto nx = static_cast<std::uint64_t>(n[0]);
    const auto ny = static_cast<std::uint64_t>(n[1]);
    const std::uint64_t row = cell / nx;
    return {static_cast<std::int32_t>(cell - row * nx), static_cast<std::int32_t>(row % ny),
            static_cast<std::int32_t>(row / ny)};
  }

  /// Lower corner of cell c.
  Vec3 cell_lower(const CellCoords& c) const {
    return origin + Vec3{(c[0] + first[0]) * cell_size, (c[1] + first[1]) * cell_size,
                         (c[2] + first[2]) * cell_size};
  }

 private:
  /// Global coordinate g on axis a as a local one, clamped into the sub-grid.
  std::int32_t local(std::int32_t g, int a) const {
    std::int32_t l = g - first[a];
    l = l > 0 ? l : 0;
    return l < n[a] - 1 ? l : n[a] - 1;
  }

  /// floor(offset / cell_size) clamped to [0, cells - 1]; NaN maps to 0. Clamped in double
  /// with selects (no branches: the loop over particles vectorises), then truncated, which is
  /// floor for the non-negative value.
  std::int32_t axis_coord(double offset, std::int32_t cells) const {
    double f = offset * inv_cell_size;
    f = f >= 0.0 ? f : 0.0;
    const double top = static_cast<double>(cells - 1);
    f = f < top ? f : top;
    return static_cast<std::int32_t>(f);
  }
};

}  // namespace sph
