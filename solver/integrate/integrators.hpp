#pragma once
// Time integration of the owned rows (boundary particles: density only, positions fixed;
// their density is kept >= rho0, as DualSPHysics does for dynamic boundaries). With shifting
// (Derivatives::with_shift) each fluid position also moves by the displacement that
// shifting_displacement() left in Derivatives::shift, as in DualSPHysics.

#include <cstdint>
#include <string>
#include <vector>

#include "case/parameters.hpp"

#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// Symplectic position Verlet (Leimkuhler 1996), as in DualSPHysics.
/// Predictor (from the state at n and its derivatives):
///   rho^{n+1/2} = rho^n + dt/2 D^n,  v^{n+1/2} = v^n + dt/2 F^n,  r^{n+1/2} = r^n + dt/2 v^n.
/// The start-of-step values are kept in the state's *_prev arrays.
void symplectic_predictor(ParticleState& s, const Derivatives& d, double dt, float rho0);
/// Corrector (from the derivatives at n+1/2):
///   eps = -(D^{n+1/2} / rho^{n+1/2}) dt,  rho^{n+1} = rho^n (2 - eps) / (2 + eps),
///   v^{n+1} = v^n + dt F^{n+1/2},  r^{n+1} = r^n + dt (v^{n+1} + v^n) / 2.
void symplectic_corrector(ParticleState& s, const Derivatives& d, double dt, float rho0);

/// Verlet (Verlet 1967) with an Euler step every `verlet_steps` steps, as in DualSPHysics:
///   r^{n+1} = r^n + dt v^n + dt^2/2 F^n,
///   v^{n+1} = v^{n-1} + 2 dt F^n,  rho^{n+1} = rho^{n-1} + 2 dt D^n     (Verlet step)
///   v^{n+1} = v^n + dt F^n,        rho^{n+1} = rho^n + dt D^n           (Euler step)
/// The state's vel_prev/rho_prev hold the values at n-1 and are updated.
void verlet_step(ParticleState& s, const Derivatives& d, double dt, bool euler, float rho0);

/// Allocates the history arrays an integrator needs (Symplectic: pos, vel, rho; Verlet: vel, rho
/// set to the current values, so the first step behaves as an Euler step would).
void allocate_history(ParticleState& s, int step_algorithm);

/// What the run log should warn of in the integrator's settings: Verlet with density diffusion
/// and more than 10 steps between Euler steps (docs/STABILITY.md, "Why Verlet's margin depends
/// on VerletSteps": the 2 dt step grows the sign-alternating solution a damping term has, which
/// only the Euler step removes). `cfl` is the case's CFL number, quoted in the text.
std::vector<std::string> integrator_warnings(const Parameters& p, double cfl);

}  // namespace sph::solver
