#pragma once
// A floating body's rigid-body dynamics (docs/DESIGN.md, "Floating bodies"): the Newton and
// Euler equations of a rigid body under the fluid's force and torque, gravity and external
// loads, advanced with the fluid's integrator so that the coupling keeps its order.
//
//   M dV/dt = F + M g + F_ext,    dc/dt = V
//   I_b dw_b/dt + w_b x (I_b w_b) = tau_b      (body frame: w_b = R^T w, tau_b = R^T tau)
//   dq/dt = 1/2 (0, w) q                       (unit quaternion, body to world)
//
// with the gyroscopic term w_b x (I_b w_b) that DualSPHysics leaves out (it matters for a body
// spinning about an axis that is not a principal one, or about two axes at once: a tumbling
// block, a buoy rolling and yawing; in 2D it is zero). Degrees of freedom masked in the
// case (translationDOF, rotationDOF, world axes) get no acceleration and keep velocity zero;
// in 2D (x-z plane) the body translates in x and z and turns about y only. Imposed velocities
// and external loads may vary in time (FloatingSeries): each stage takes the loads at the
// time its accelerations belong to and imposes the velocities at the time it advances to.

#include <array>
#include <optional>

#include "case/case_def.hpp"
#include "core/rotation.hpp"
#include "core/vec3.hpp"

namespace sph::solver {

/// What moves: the pose and its rates, in the world frame.
struct BodyState {
  Vec3 center{}, velocity{}, omega{};
  Quaternion orientation{};            ///< body frame to world (identity at t = 0)
  Vec3 velocity_prev{}, omega_prev{};  ///< Verlet: the values at n - 1
};

/// The loads on a body, world frame, torque about its centre.
struct BodyLoads {
  Vec3 force{}, torque{};
};

class RigidBody {
 public:
  /// `inertia`: about the centre at t = 0 in world axes (the body frame then).
  RigidBody(const FloatingDef& def, double mass, const Mat3& inertia, int dim, Vec3 gravity);

  double mass() const { return mass_; }
  /// dV/dt and dw/dt at `s` under the fluid's loads `fluid` and the external ones at `t`,
  /// masked (and zero where a velocity is imposed at `t`).
  Vec3 linear_acceleration(const BodyLoads& fluid, double t) const;
  Vec3 angular_acceleration(const BodyState& s, const BodyLoads& fluid, double t) const;

  /// Symplectic, as the fluid (solver/integrate/integrators.hpp), from t (the state n): the
  /// predictor from the state at n and the loads at n, to t + dt/2; the corrector from n and
  /// the loads at n + 1/2 (time t + dt/2), to t + dt.
  BodyState predictor(const BodyState& n, const BodyLoads& loads, double dt, double t) const;
  BodyState corrector(const BodyState& n, const BodyState& half, const BodyLoads& loads, double dt,
                      double t) const;
  /// Verlet (an Euler step when `euler`), as the fluid, from t to t + dt.
  BodyState verlet(const BodyState& n, const BodyLoads& loads, double dt, bool euler,
                   double t) const;

  /// The masks and the velocities imposed at `t` applied to a state's rates.
  void constrain(BodyState& s, double t) const;
  /// The state at time `t` (the run's start) from the case: centre, initial velocities (masked).
  BodyState initial(const Vec3& center, double t = 0) const;

 private:
  double mass_;
  Mat3 inertia_, inverse_inertia_;
  Vec3 gravity_;
  std::array<double, 3> free_translation_{}, free_rotation_{};
  FloatingSeries linearvel_, angularvel_;
  FloatingSeries linearforce_, angularforce_;
  Vec3 linearvelini_{}, angularvelini_{};
};

}  // namespace sph::solver
