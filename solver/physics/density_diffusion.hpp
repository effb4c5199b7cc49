#pragma once
// Density diffusion evaluators. Fixed interface: `static constexpr const char* name`,
// `static constexpr bool kActive`, a constructor from PhysicsConstants, and the branch-free
// term of drho_a/dt from neighbour b:
//   float term(float drho_ba, float dz, float f_r2, float inv_r2_eta2, float volume_b, float pair)
//   const;
// with drho_ba = rho_b - rho_a, dz = z_a - z_b, f_r2 = f r^2 = r_ab . grad_a W_ab (< 0),
// volume_b = m_b / rho_b and `pair` = 1 where the variant acts on this pair, else 0.

#include "solver/physics/physics_constants.hpp"

namespace sph::solver {

/// No density diffusion.
struct NoDiffusion {
  static constexpr const char* name = "none";
  static constexpr bool kActive = false;
  static constexpr bool kFull = false;
  explicit NoDiffusion(const PhysicsConstants&) {}
  float term(float, float, float, float, float, float) const { return 0; }
};

/// delta-SPH of Molteni & Colagrossi (2009), fluid-fluid pairs:
///   D_a = 2 delta h cs0 sum_b (rho_b - rho_a) (-r_ab . grad_a W_ab) / (r^2 + eta^2) m_b / rho_b,
/// a discrete delta h cs0 Laplacian of the density.
struct MolteniDiffusion {
  static constexpr const char* name = "Molteni-Colagrossi";
  static constexpr bool kActive = true;
  static constexpr bool kFull = false;
  float k;  ///< 2 delta h cs0
  explicit MolteniDiffusion(const PhysicsConstants& c) : k(2 * c.ddt_value * c.h * c.cs0) {}
  float term(float drho_ba, float, float f_r2, float inv_r2_eta2, float volume_b,
             float pair) const {
    return pair * k * drho_ba * (-f_r2) * inv_r2_eta2 * volume_b;
  }
};

/// Fourtakas et al. (2019): Molteni-Colagrossi on the dynamic density only, the hydrostatic
/// difference rho^H_ba = rho0 ((1 + rho0 |g_z| (z_a - z_b) / B)^(1/gamma) - 1) taken out. The
/// power is expanded to second order: over |dz| <= 2h the argument x = rho0 |g| dz / B is
/// below 1e-2 in any weakly compressible case (cs >= 10 sqrt(g H)), so the third-order rest,
/// x^3 (1/gamma)(1/gamma-1)(1/gamma-2)/6, is below 1e-7 of rho0.
/// `Full` (DensityDT 3) acts on fluid-boundary pairs as well; otherwise on fluid-fluid pairs.
template <bool Full>
struct FourtakasDiffusion {
  static constexpr const char* name = Full ? "Fourtakas (full)" : "Fourtakas";
  static constexpr bool kActive = true;
  static constexpr bool kFull = Full;
  float k, rho0, gz_over_b, c1, c2;
  explicit FourtakasDiffusion(const PhysicsConstants& c)
      : k(2 * c.ddt_value * c.h * c.cs0),
        rho0(c.rho0),
        gz_over_b(c.rho0 * -c.gravity[2] / c.b),
        c1(1 / c.gamma),
        c2(0.5f * (1 / c.gamma) * (1 / c.gamma - 1)) {}
  float term(float drho_ba, float dz, float f_r2, float inv_r2_eta2, float volume_b,
             float pair) const {
    const float x = gz_over_b * dz;
    const float rho_h = rho0 * x * (c1 + c2 * x);
    return pair * k * (drho_ba - rho_h) * (-f_r2) * inv_r2_eta2 * volume_b;
  }
};

}  // namespace sph::solver
