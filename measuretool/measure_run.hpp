#pragma once
// Reads the parts (in parallel over OpenMP threads) and interpolates at the points and free
// surface lines of each: the series every output is written from.

#include <cstdint>
#include <string>
#include <vector>

#include "measuretool/measure_options.hpp"
#include "measuretool/part_list.hpp"
#include "sampling/free_surface.hpp"
#include "sampling/point_sampler.hpp"

namespace sph::measure {

/// The measurements of one part.
struct PartMeasure {
  long index = 0;
  double time = 0;
  std::vector<PointSample> samples;    ///< one per point
  std::vector<SurfacePoint> surfaces;  ///< one per --swl line
  std::vector<double> maxz;            ///< one per --maxz column: the top, -inf when dry
  std::vector<std::uint64_t> beyond;   ///< one per --flow section: fluid particles beyond
  std::vector<double> runup;           ///< one per --runup line: how far up it, -inf when dry
};

/// The whole series, parts in index order.
struct MeasureSeries {
  std::vector<PartMeasure> parts;
  int dim = 3;
  double dp = 0;
  double h = 0;
  double swl_mass_limit = 0;   ///< [kg]
  std::vector<SwlSpec> swl;    ///< with their steps resolved
  std::vector<MaxzSpec> maxz;  ///< with their distances resolved
  std::vector<FlowSpec> flow;
  std::vector<RunupSpec> runup;    ///< with their distances resolved
  double fluid_volume = 0;         ///< one fluid particle's m / rho0 [m^3, m^2 in 2D]
  std::vector<Vec3> probe_points;  ///< the points and every sample point of the lines
  /// Per point: in how many parts it was more than 2h outside the box of all particles.
  std::vector<long> outside_parts;
};

/// Measures every part of `parts` for `o`. Part files are read one at a time (the HDF5 library
/// is not thread-safe) while other threads interpolate. Throws the IoError of the first part
/// (in index order) that fails to read.
MeasureSeries measure_parts(const std::vector<PartFile>& parts, const MeasureOptions& o);

}  // namespace sph::measure
