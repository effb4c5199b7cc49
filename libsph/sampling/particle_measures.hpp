#pragma once
// Measures made on the particles themselves, not interpolated: the highest fluid particle near
// a vertical line (DualSPHysics's maxz gauge) and the fluid beyond a section (the overtopping
// and discharge gauge, a Breakwater addition). The solver's gauges and measuretool call the
// same functions; each is a maximum or a count, so the result does not depend on the order of
// the particles, nor on how they are split among threads or ranks (a maximum of maxima, a sum
// of integer counts).

#include <cstdint>
#include <limits>
#include <span>

#include "core/vec3.hpp"
#include "io/particle_arrays.hpp"

namespace sph {

/// A vertical column: from point0 up `height`, particles within `dist_limit` of its axis
/// (horizontal distance: |x - x0| in 2D, in the x-y plane in 3D).
struct MaxzColumn {
  Vec3 point0;
  double height = 0;
  double dist_limit = 0;
};

/// The highest z of the fluid particles (ParticleType::kFluid rows of `type`; positions 3 per
/// row) in the column, -infinity when none.
double column_max_z(std::span<const double> pos, std::span<const std::uint8_t> type,
                    const MaxzColumn& c, int dim);

/// A line up a slope, from point0 (in the water, below the still level) to point2 (above the
/// highest run-up); fluid particles within `dist_limit` of it count.
struct RunupLine {
  Vec3 point0, point2;
  double dist_limit = 0;
};

/// How far up the line the water reaches: the largest s = (x - point0) . u over the fluid
/// particles whose distance from the line is at most dist_limit and whose s lies in [0, L]
/// (u the unit vector from point0 to point2, L the line's length); -infinity when none. In 2D
/// the distance is in the x-z plane.
double runup_along(std::span<const double> pos, std::span<const std::uint8_t> type,
                   const RunupLine& line, int dim);

/// The point of the line at distance s from point0 (point0 when s is not finite: dry).
Vec3 runup_point(const RunupLine& line, double s);

/// A section: the plane through `point` with normal `normal` (any length); its far side is
/// where (x - point) . normal > 0. In 2D the plane is a line in the x-z plane (normal.y 0).
struct FlowSection {
  Vec3 point;
  Vec3 normal;
};

/// The fluid particles beyond the section (ParticleType::kFluid rows).
std::uint64_t count_beyond(std::span<const double> pos, std::span<const std::uint8_t> type,
                           const FlowSection& s);

}  // namespace sph
