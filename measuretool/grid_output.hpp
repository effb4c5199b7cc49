#pragma once
// --grid: the parts interpolated on a regular grid of points, one part at a time, written as
// VTK image data (DIR/grid_NNNN.vti, DIR/grid.pvd) and HDF5 (DIR/grid_NNNN.h5) for ParaView's
// slices and contours and for scripts; --isosurface adds the free surface as a surface (the
// contour of the kernel sum at a level, VTK's flying edges: DIR/surface_NNNN.vtp, a line set in
// 2D, DIR/surface.pvd). The interpolation is measuretool's (libsph/sampling): the grid's
// points get the numbers --point would give there.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "measuretool/measure_options.hpp"
#include "measuretool/part_list.hpp"

namespace sph::measure {

/// A box of grid points: from `lo`, `count` points per axis `spacing` apart (in 2D one in y).
struct GridSpec {
  Vec3 lo;
  double spacing = 0;
  std::array<std::uint64_t, 3> count{1, 1, 1};
  std::uint64_t points() const { return count[0] * count[1] * count[2]; }
};

/// "x0,y0,z0:x1,y1,z1:spacing" (--grid): the points lo + spacing (i, j, k) that lie in the box
/// (both corners included within spacing / 1000). In 2D (dim 2) y is the corner's and one point
/// thick. Throws InputError for a malformed text, a corner not below the other, a spacing that
/// is not positive.
GridSpec parse_grid(const std::string& text, int dim);

/// The bytes a part's grid holds while it is written (the samples and the VTK arrays).
std::uint64_t grid_bytes(const GridSpec& g);

/// Refuses (InputError naming --grid, before anything is allocated) a grid that needs more
/// than `available` bytes (core/memory.hpp's available_memory_bytes(); 0, unknown, checks
/// nothing), saying how much it needs.
void check_grid_memory(const GridSpec& g, std::uint64_t available, const std::string& text);

/// Samples each part on the grid and writes its files into `dir` (created); with `iso` the
/// contour of the kernel sum at `iso_level` too. Each file under a temporary name renamed when
/// complete. Returns the number of parts written.
std::size_t write_grid_series(const std::vector<PartFile>& parts, const MeasureOptions& o,
                              const GridSpec& g, const std::string& dir, bool iso,
                              double iso_level);

}  // namespace sph::measure
