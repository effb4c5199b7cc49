#include "sampling/particle_measures.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {
constexpr auto kFluid = static_cast<std::uint8_t>(ParticleType::kFluid);
}

double column_max_z(std::span<const double> pos, std::span<const std::uint8_t> type,
                    const MaxzColumn& c, int dim) {
  const std::int64_t n = static_cast<std::int64_t>(type.size());
  const double r2 = c.dist_limit * c.dist_limit;
  const double z_lo = c.point0.z, z_hi = c.point0.z + c.height;
  double top = -std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(max : top)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    if (type[r] != kFluid) continue;
    const double z = pos[3 * r + 2];
    if (!(z >= z_lo && z <= z_hi)) continue;
    const double dx = pos[3 * r] - c.point0.x;
    const double dy = dim == 3 ? pos[3 * r + 1] - c.point0.y : 0.0;
    if (dx * dx + dy * dy <= r2) top = std::max(top, z);
  }
  return top;
}

double runup_along(std::span<const double> pos, std::span<const std::uint8_t> type,
                   const RunupLine& line, int dim) {
  const std::int64_t n = static_cast<std::int64_t>(type.size());
  Vec3 u = line.point2 - line.point0;
  if (dim == 2) u.y = 0;
  const double length = norm(u);
  u = u * (1.0 / length);
  const double r2 = line.dist_limit * line.dist_limit;
  double top = -std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(max : top)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    if (type[r] != kFluid) continue;
    const double dx = pos[3 * r] - line.point0.x, dz = pos[3 * r + 2] - line.point0.z;
    const double dy = dim == 3 ? pos[3 * r + 1] - line.point0.y : 0.0;
    const double s = dx * u.x + dy * u.y + dz * u.z;
    if (!(s >= 0 && s <= length)) continue;
    const double px = dx - s * u.x, py = dy - s * u.y, pz = dz - s * u.z;
    if (px * px + py * py + pz * pz <= r2) top = std::max(top, s);
  }
  return top;
}

Vec3 runup_point(const RunupLine& line, double s) {
  if (!std::isfinite(s)) return line.point0;
  const Vec3 u = line.point2 - line.point0;
  return line.point0 + u * (s / norm(u));
}

std::uint64_t count_beyond(std::span<const double> pos, std::span<const std::uint8_t> type,
                           const FlowSection& s) {
  const std::int64_t n = static_cast<std::int64_t>(type.size());
  std::uint64_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    if (type[r] != kFluid) continue;
    const double d = (pos[3 * r] - s.point.x) * s.normal.x +
                     (pos[3 * r + 1] - s.point.y) * s.normal.y +
                     (pos[3 * r + 2] - s.point.z) * s.normal.z;
    if (d > 0) ++count;
  }
  return count;
}

}  // namespace sph
