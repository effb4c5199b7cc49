#pragma once
// Soft contact (DEM) between floating bodies, and between a body and the walls
// (RigidAlgorithm 2; docs/DESIGN.md, "Contact"). Each particle is a sphere of diameter dp; two
// particles of different bodies (or of a body and a wall) closer than dp overlap by
// delta = dp - r and push each other apart with Hertz's normal force and a damping that grows
// as delta^(1/4) (the form of Tsuji et al. 1992, which makes the restitution independent of
// the impact speed):
//
//   F_n = k delta^(3/2) - alpha sqrt(k m*) delta^(1/4) v_n,   F_n >= 0,
//   k = (4/3) E* sqrt(R*),  R* = dp / 4,  1 / E* = (1 - nu_a^2) / E_a + (1 - nu_b^2) / E_b,
//
// e and mu the means of the two materials'. alpha is the one that gives restitution e: the
// impact in units where k = m* = v = 1, x'' = -max(0, x^(3/2) + alpha x^(1/4) x'), ends with
// x' = -e, whatever the units, so alpha(e) is found once by integrating it (the form
// 2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2) of LIGGGHTS is exact for a linear spring only, and
// gives 0.54 for e = 0.5 on Hertz's).
//
// with v_n the normal relative velocity (negative approaching) and m* the effective mass of the
// two bodies (the body's own mass against a wall), shared by the particle contacts the pair
// has at that moment (so that a face resting on a face has the damping of one contact of the
// bodies, not of each particle pair). Friction: Coulomb's, below it a damper that would stop
// the slip in about one step,
//
//   F_t = -min(mu F_n, c_t |v_t|) v_t / |v_t|,   c_t = m_t / dt,
//
// m_t the contact's share of the smallest mass a tangential push meets (at the body's
// surface, the body turning as well as sliding: 1 / (1 / M + R^2 / I_min), R^2 = 1.5 tr(I) / M
// a box's corner, 3 I_yy / M in 2D) and dt
// the last step: stable however stiff the damper is (with x = dt c_t / m <= 1 Symplectic's
// stages leave the slip times 1 - x + x^2 / 2), and a body held by friction creeps at
// F / c_t = g sin(theta) dt M / m_t on a slope, which goes to zero with dt.
// Against a fixed wall whose particles carry their surface normals (gencase writes them for
// RigidAlgorithm 2 as for mDBC), a body particle touches the wall's flat surface instead: one
// contact with the plane of its nearest wall particle, R* = dp / 2 (sphere on a plane), so that
// a body slides on a flat wall rather than over the bumps of its particles.
//
// There is no tangential spring (no contact history to carry across ranks).

#include <cstdint>
#include <vector>

#include "case/case_def.hpp"
#include "core/vec3.hpp"

namespace sph::solver {

/// The constants of a pair of contact materials.
struct ContactPair {
  double e_star = 0;    ///< effective Young's modulus [Pa]
  double alpha = 0;     ///< the damping that gives restitution e (above)
  double friction = 0;  ///< Coulomb coefficient
};

/// One contact's force on particle a and what the time step needs of it.
struct ContactForce {
  Vec3 force{};
  double normal = 0;     ///< |F_n|
  double stiffness = 0;  ///< dF_n / d delta, 1.5 k delta^(1/2) = S_n
};

class ContactModel {
 public:
  /// alpha for restitution e in (0, 1], and the restitution a damping alpha gives.
  static double damping_for(double restitution);
  static double restitution_of(double alpha);

  ContactModel(const std::vector<ContactMaterial>& materials, double dp);

  std::size_t size() const { return materials_.size(); }
  double dp() const { return dp_; }
  const ContactPair& pair(std::size_t a, std::size_t b) const {
    return pairs_[a * materials_.size() + b];
  }
  /// The force on particle a from particle b: `d` = r_a - r_b (|d| < dp), `v` = v_a - v_b,
  /// `m_eff` the contact's share of the effective mass, `c_t` its slip damper. Two spheres:
  /// R* = dp / 4.
  ContactForce force(const ContactPair& p, const Vec3& d, const Vec3& v, double m_eff,
                     double c_t) const;
  /// The force on a sphere of diameter dp from a flat wall (R* = dp / 2): `n` the wall's unit
  /// normal towards the sphere, `distance` of the sphere's centre from the wall's surface.
  ContactForce plane_force(const ContactPair& p, const Vec3& n, double distance, const Vec3& v,
                           double m_eff, double c_t) const;

 private:
  ContactForce normal_force(const ContactPair& p, const Vec3& n, double delta, double r_star,
                            const Vec3& v, double m_eff, double c_t) const;
  std::vector<ContactMaterial> materials_;
  std::vector<ContactPair> pairs_;
  double dp_;
};

}  // namespace sph::solver
