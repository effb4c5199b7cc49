#pragma once
// Particle shifting (Lind et al. 2012, with the velocity scaling of Skillen et al. 2013), as
// DualSPHysics writes it: each fluid particle moves, besides its advection, by
//   dr = A h |v| dt grad C,   grad C = sum_b (m_b / rho_b) grad_a W_ab,
// down the gradient of the particle concentration C (A < 0, ShiftCoef, usually -2), so that
// the particles spread evenly instead of lining up and clumping. At the free surface grad C
// points into the fluid and would push the particles out of it: with a threshold TFS > 0 on
// the divergence of position div r = -sum_b (m_b / rho_b) r_ab . grad_a W_ab (= dim inside
// the fluid, about half that at the surface) a particle with div r < TFS does not shift and
// one above it shifts by (div r - TFS) / (dim - TFS) of dr. Shifting 1 stops the shift of a
// particle with a boundary particle in its support, Shifting 2 one with a fixed boundary
// particle there, Shifting 3 shifts every fluid particle, the boundary particles counting in C.
//
// The displacement is capped at 0.1 dp, DualSPHysics's bound; there each component is capped
// from above only, here the length of dr, so that a displacement has the same bound in every
// direction. Velocity and density are not corrected for the move.

#include "solver/state/particle_state.hpp"

namespace sph::solver {

struct ShiftSettings {
  int dim = 3;
  double coef = -2;  ///< A (ShiftCoef)
  double tfs = 0;    ///< free-surface threshold on div r (ShiftTFS; 0: none)
  double h = 0;
  double max_distance = 0;  ///< 0.1 dp
};

/// How many rows one call moved, and how many of them it capped at max_distance.
struct ShiftCount {
  std::uint64_t moved = 0, capped = 0;
};

/// Turns the shifting sums the last pass left in d.shift (Derivatives::shift) into each owned
/// fluid row's displacement over dt (x y z in the row's first three entries; the fourth, div r,
/// is kept), from the row's present velocity. Boundary rows get zero.
ShiftCount shifting_displacement(const ParticleState& s, Derivatives& d, double dt,
                                 const ShiftSettings& k);

}  // namespace sph::solver
