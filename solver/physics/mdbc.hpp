#pragma once
// The modified dynamic boundary condition (mDBC) of English et al. (2022), as DualSPHysics
// applies it: at the start of each step (the Symplectic predictor's pass; every Verlet step)
// the density of a boundary particle is extrapolated from the fluid around its ghost node,
// the particle's mirror image in the boundary surface (position + normal, the normals come
// from gencase):
//   [rho_g, -grad rho_g] = A^-1 [sum_j m_j W_gj, sum_j m_j grad W_gj],
//   A = sum_j V_j [[W_gj, W_gj d_j^T], [grad W_gj, grad W_gj d_j^T]],  d_j = x_g - x_j,
// over the fluid particles j within 2h of the ghost node (V_j = m_j / rho_j, grad W_gj =
// F(r) d_j), the first-order consistent (linear) kernel correction of Liu & Liu (2006); then
//   rho_b = rho_g + grad rho_g . (x_b - x_g).
// Where det A < 1e-3 (a ghost node near the free surface) the Shepard value sum m W / sum V W
// is used; a ghost node with no fluid gives rho0; one whose kernel sum sum V W is below
// MdbcThreshold keeps the particle's density. A moving body's normals turn with it
// (MotionSet::move).
//
// The boundary velocity (parameter SlipMode), with v_w the wall's own velocity (zero, or the
// body's motion at the particle) and u = v_g - v_w the fluid's velocity at the ghost node
// relative to the wall, v_g = sum V W v / sum V W (Shepard, the zeroth order, as DualSPHysics):
//   1  v_b = v_w: the fluid is held by the boundary's pressure, which matches the fluid's at
//      the wall; the viscous terms see a wall at rest in its own frame (partial slip);
//   2  no-slip, v_b = v_w - u: the mirror image of the fluid's velocity, both components
//      reversed, so that the velocity interpolated on the wall's surface is the wall's;
//   3  free slip, v_b = v_w + u - 2 (u . n) n (n the unit normal): the tangential component
//      kept and the normal one reversed, so that the wall exerts no shear.
// A ghost node without fluid (or below MdbcThreshold) gives v_b = v_w. Scenes in SlipMode 1
// run none of this (a template parameter): no velocity is read or summed.
//
// A.J.C. English, J.M. Dominguez, R. Vacondio, A.J.C. Crespo, P.K. Stansby, S.J. Lind,
// L. Chiapponi, M. Gomez-Gesteira, "Modified dynamic boundary conditions (mDBC) for
// general-purpose smoothed particle hydrodynamics (SPH): application to tank sloshing, dam
// break and fish pass problems", Comp. Part. Mech. 9 (2022) 1-15.
//
// Determinism: each corrected particle writes only its own density (and velocity), and its sums run
// over its neighbour ranges in (cell, id) order in double precision, so the result is the same for
// any number of threads and, with a complete halo around the ghost node, of ranks.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "case/case_def.hpp"
#include "core/scratch_arena.hpp"
#include "neighbour/cell_list.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

struct MdbcSettings {
  int dim = 3;
  bool cubic = false;  ///< kernel: cubic spline, else Wendland
  double h = 0;
  double rho0 = 1000;
  double mass_fluid = 0;
  double threshold = 0;  ///< MdbcThreshold: least sum V W at the ghost node
  double determinant_limit = 1e-3;
  double dp = 0;      ///< particle spacing (the no-penetration band is dp / 4)
  int slip_mode = 1;  ///< SlipMode: 1 the wall's velocity, 2 no-slip, 3 free slip

  /// The settings of a case (its parameters and resolved constants; dp the particle files').
  static MdbcSettings of(const CaseDef& c, const ResolvedConstants& k, double dp);
};

/// How the corrected particles of one call went.
struct MdbcCount {
  std::uint64_t first_order = 0;   ///< det A >= limit
  std::uint64_t zeroth_order = 0;  ///< Shepard value
  std::uint64_t dry = 0;           ///< no fluid at the ghost node: rho0
  std::uint64_t kept = 0;          ///< kernel sum below MdbcThreshold: unchanged
};

/// The density extrapolated to a boundary particle at `xb` whose ghost node is `xg`, from the
/// fluid particles `j` (positions xj, 3 per particle; densities rhoj) given; `*how` says which
/// branch (0 first order, 1 zeroth order, 2 dry, 3 kept). `current` is returned when kept.
/// For the tests and for mdbc_correct, which calls it with each particle's candidates.
double mdbc_density(const MdbcSettings& s, const double* xb, const double* xg,
                    std::span<const double> xj, std::span<const float> rhoj, float current,
                    int* how);

/// The velocity of a boundary particle in SlipMode 2 or 3 (settings.slip_mode; 1 returns the
/// wall's) whose ghost node is `xg` and normal `normal`, the wall moving at `wall_vel`, from the
/// fluid particles given (positions 3 per particle, densities, velocities 3 per particle): the
/// direct sums, for the tests.
void mdbc_velocity(const MdbcSettings& s, const double* xg, const float* normal,
                   const float* wall_vel, std::span<const double> xj, std::span<const float> rhoj,
                   std::span<const float> vj, float out[3]);

/// Corrects the density of the boundary rows with a non-zero normal among `targets` (sorted
/// positions of `cells`; empty: every position) from the fluid rows of `s` in `cells`, and in
/// SlipMode 2 or 3 their velocity, from `wall_vel` (the wall's own velocity, 3 per state row;
/// empty: every wall at rest). `row_of_sorted` maps a sorted position to its state row (empty:
/// the same). Each target must be an owned row; the state's rows must hold every particle
/// within 2h of its ghost node. Scratch (4 bytes per sorted position: fluid counts, to skip
/// neighbour ranges without fluid) from `scratch`.
MdbcCount mdbc_correct(ParticleState& s, const CellList& cells,
                       std::span<const std::uint32_t> row_of_sorted,
                       std::span<const std::uint32_t> targets, const MdbcSettings& settings,
                       ScratchArena& scratch, std::span<const float> wall_vel = {});
/// Same, with scratch of its own.
MdbcCount mdbc_correct(ParticleState& s, const CellList& cells,
                       std::span<const std::uint32_t> row_of_sorted,
                       std::span<const std::uint32_t> targets, const MdbcSettings& settings,
                       std::span<const float> wall_vel = {});

/// The no-penetration condition (parameter NoPenetration 1): a fluid particle closer than dp/4
/// to a wall's surface may not move further into it. For each fluid row among `targets` the
/// walls are the nearest boundary particle with a normal within the particle's support and the
/// nearest one whose normal is not within 45 degrees of the first's (the other wall of a
/// corner); for each, with n the unit normal, d = (x_i - x_b) . n - |normal|/2 the distance of
/// the fluid particle from the surface (a normal is twice its particle's distance to the
/// surface) and
/// v_n = (v_i - v_b) . n, an approach v_n < 0 is scaled by 1 - f, f = clamp(1 - 4 d / dp, 0, 1):
/// untouched at dp/4 and further, stopped on the surface and behind it. The change goes on
/// the velocity (and on vel_prev when `verlet`, whose leapfrog steps from it). Each fluid
/// particle writes only its own velocity from the boundary particles' positions, velocities
/// and normals (rows of `s` in `cells`), so the result is the same for any thread count and,
/// with the halo's normals, any rank count; rows without a normal (a halo that does not carry
/// them) are an Error. Returns the number of particles changed.
std::uint64_t mdbc_no_penetration(ParticleState& s, const CellList& cells,
                                  std::span<const std::uint32_t> row_of_sorted,
                                  std::span<const std::uint32_t> targets,
                                  const MdbcSettings& settings, bool verlet, ScratchArena& scratch);

/// Lines for run.log about the slip mode with the case's viscosity model (empty: none): the
/// no-slip wall with artificial viscosity, which docs/VALIDATION.md found to let water out
/// through the walls of a violent flow.
std::vector<std::string> mdbc_warnings(int boundary, int slip_mode, int visco_treatment);

}  // namespace sph::solver
