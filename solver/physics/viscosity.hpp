#pragma once
// Viscosity evaluators. Fixed interface: `static constexpr const char* name`, a constructor
// from PhysicsConstants, and two branch-free scalar terms for the pair (a, b) whose sum the
// loop multiplies by r_ab and v_ab respectively:
//   dv_a/dt += grad_term(...) r_ab + vel_term(...) v_ab
// `bound_b` is 1 for a boundary neighbour, 0 for fluid (it selects ViscoBoundFactor).

#include <algorithm>
#include <cmath>

#include "solver/physics/physics_constants.hpp"

namespace sph::solver {

/// Artificial viscosity (Monaghan 1992), as in DualSPHysics:
///   Pi_ab = -alpha cs0 mu_ab / rho_ab  when v_ab . r_ab < 0 (else 0),
///   mu_ab = h v_ab.r_ab / (r^2 + eta^2),  rho_ab = (rho_a + rho_b) / 2,
///   dv_a/dt += -m_b Pi_ab grad_a W_ab  (grad_a W_ab = f r_ab);  alpha x ViscoBoundFactor against
///   boundaries.
struct ArtificialViscosity {
  static constexpr const char* name = "artificial";
  static constexpr bool kSps = false;
  float alpha, alpha_bound_extra, h_cs0;
  explicit ArtificialViscosity(const PhysicsConstants& c)
      : alpha(c.visco),
        alpha_bound_extra(c.visco * (c.visco_bound_factor - 1)),
        h_cs0(c.h * c.cs0) {}
  float grad_term(float mass_b, float f, float dot_vr, float inv_r2_eta2, float rho_a, float rho_b,
                  float bound_b) const {
    const float a = alpha + alpha_bound_extra * bound_b;
    const float mu = std::min(dot_vr, 0.0f) * inv_r2_eta2;  // zero when the pair separates
    const float pi = -a * h_cs0 * mu * 2.0f / (rho_a + rho_b);
    return -mass_b * pi * f;
  }
  float vel_term(float, float, float, float, float, float, float) const { return 0; }
};

/// Laminar viscosity (Lo & Shao 2002), as in DualSPHysics:
///   dv_a/dt += m_b 4 nu (r_ab . grad_a W_ab) / ((rho_a + rho_b)(r^2 + eta^2)) v_ab,  r_ab . grad W
///   = f r^2.
struct LaminarViscosity {
  static constexpr const char* name = "laminar";
  static constexpr bool kSps = false;
  float four_nu, four_nu_bound_extra;
  explicit LaminarViscosity(const PhysicsConstants& c)
      : four_nu(4 * c.visco), four_nu_bound_extra(4 * c.visco * (c.visco_bound_factor - 1)) {}
  float grad_term(float, float, float, float, float, float, float) const { return 0; }
  float vel_term(float mass_b, float f, float r2, float inv_r2_eta2, float rho_a, float rho_b,
                 float bound_b) const {
    const float nu4 = four_nu + four_nu_bound_extra * bound_b;
    return mass_b * nu4 * (f * r2) * inv_r2_eta2 / (rho_a + rho_b);
  }
};

/// Laminar viscosity with the sub-particle scale (SPS) turbulence model of Dalrymple & Rogers
/// (2006), as in DualSPHysics: the laminar term above, plus the SPS stress
///   dv_a/dt += sum_b m_b (tau_a / rho_a^2 + tau_b / rho_b^2) . grad_a W_ab,
/// the stress over density of each fluid particle (eddy viscosity model, Smagorinsky)
///   tau / rho = 2 nu_t S - (2/3) (nu_t div v + CI dp^2 |S|^2) I,   nu_t = (Cs dp)^2 |S|,
///   S = (grad v + grad v^T) / 2,  |S| = sqrt(2 S : S),  Cs = 0.12, CI = 0.0066,
/// with grad v_a = -sum_b (m_b / rho_b) v_ab (x) grad_a W_ab summed in the same pass. tau
/// computed in one pass is used in the next (ParticleState::tau); boundary particles have none.
/// The loop handles the stress terms (`kSps`); this class gives the laminar part and the
/// stress from the gradient.
struct LaminarSpsViscosity : LaminarViscosity {
  static constexpr const char* name = "laminar+sps";
  static constexpr bool kSps = true;
  float smag, blin;
  explicit LaminarSpsViscosity(const PhysicsConstants& c)
      : LaminarViscosity(c), smag(c.sps_smag), blin(c.sps_blin) {}
  /// tau / rho (xx xy xz yy yz zz) from the velocity gradient sums g (xx, yy, zz: d v_i / d x_i;
  /// xy, xz, yz: d v_i / d x_j + d v_j / d x_i, that is 2 S_ij) of a particle of density rho.
  void stress(const float g[6], float rho, float tau[6]) const {
    const float diag = g[0] * g[0] + g[3] * g[3] + g[5] * g[5];
    const float s2 = diag + diag + g[1] * g[1] + g[2] * g[2] + g[4] * g[4];  // |S|^2
    const float nu_t = smag * std::sqrt(s2);
    const float div = g[0] + g[3] + g[5];
    const float iso = -((2.0f / 3.0f) * nu_t * div + blin * s2);
    const float inv_rho = 1.0f / rho;
    tau[0] = inv_rho * (2 * nu_t * g[0] + iso);
    tau[1] = inv_rho * (nu_t * g[1]);
    tau[2] = inv_rho * (nu_t * g[2]);
    tau[3] = inv_rho * (2 * nu_t * g[3] + iso);
    tau[4] = inv_rho * (nu_t * g[4]);
    tau[5] = inv_rho * (2 * nu_t * g[5] + iso);
  }
};

}  // namespace sph::solver
