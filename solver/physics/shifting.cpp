#include "solver/physics/shifting.hpp"

#include <cmath>
#include <cstdint>

namespace sph::solver {

ShiftCount shifting_displacement(const ParticleState& s, Derivatives& d, double dt,
                                 const ShiftSettings& k) {
  const std::int64_t n = static_cast<std::int64_t>(s.owned);
  const double surface_span = k.dim - k.tfs;  // > 0: the case reader holds TFS below dim
  std::uint64_t moved = 0, capped = 0;
#pragma omp parallel for schedule(static) reduction(+ : moved, capped)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    float* sh = d.shift.data() + 4 * r;
    const double div = sh[3];
    double scale = 0;
    if (static_cast<ParticleType>(s.type[r]) == ParticleType::kFluid &&
        div != Derivatives::kShiftBlocked) {
      const double vx = s.vel[3 * r], vy = k.dim == 3 ? s.vel[3 * r + 1] : 0.0,
                   vz = s.vel[3 * r + 2];
      scale = k.coef * k.h * std::sqrt(vx * vx + vy * vy + vz * vz) * dt;
      if (k.tfs > 0) scale = div < k.tfs ? 0.0 : scale * (div - k.tfs) / surface_span;
    }
    double dx = scale * sh[0], dy = scale * sh[1], dz = scale * sh[2];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (len > k.max_distance) {
      const double f = k.max_distance / len;
      dx *= f;
      dy *= f;
      dz *= f;
      ++capped;
    }
    sh[0] = static_cast<float>(dx);
    sh[1] = static_cast<float>(dy);
    sh[2] = static_cast<float>(dz);
    moved += len > 0 ? 1 : 0;
  }
  return ShiftCount{moved, capped};
}

}  // namespace sph::solver
