// The floating bodies' rigid-body dynamics (solver/floating/rigid_body.hpp) against closed
// forms, and their reproducible sums (solver/floating/exact_sum.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "solver/floating/contact.hpp"
#include "solver/floating/exact_sum.hpp"
#include "solver/floating/rigid_body.hpp"

namespace sph::solver {
namespace {

FloatingDef free_body() {
  return FloatingDef{};
}

Mat3 diagonal(double a, double b, double c) {
  return {a, 0, 0, 0, b, 0, 0, 0, c};
}

/// Symplectic steps of a body under constant fluid loads, from t = 0.
BodyState run_symplectic(const RigidBody& body, BodyState s, const BodyLoads& loads, double dt,
                         int steps) {
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const BodyState half = body.predictor(s, loads, dt, t);
    s = body.corrector(s, half, loads, dt, t);
  }
  return s;
}

/// A series of rows (time, x, y, z), NaN for an absent component.
FloatingSeries series(std::initializer_list<std::array<double, 4>> rows) {
  FloatingSeries s;
  for (const auto& r : rows) {
    s.time.push_back(r[0]);
    std::array<std::optional<double>, 3> v{};
    for (std::size_t i = 0; i < 3; ++i)
      if (!std::isnan(r[i + 1])) v[i] = r[i + 1];
    s.value.push_back(v);
  }
  return s;
}

Vec3 angular_momentum(const BodyState& s, const Mat3& inertia_body) {
  const Mat3 r = rotation_matrix(s.orientation);
  return times(r, times(inertia_body, transposed_times(r, s.omega)));
}

TEST(Quaternion, RotationOfAnAxisAngleTurnsVectorsAsTheMatrixDoes) {
  const Quaternion q = rotation_of({0, 0, M_PI / 2});
  const Vec3 v = times(rotation_matrix(q), {1, 0, 0});
  EXPECT_NEAR(v.x, 0, 1e-15);
  EXPECT_NEAR(v.y, 1, 1e-15);
  // Composition: two quarter turns are a half turn.
  const Vec3 w = times(rotation_matrix(multiply(q, q)), {1, 0, 0});
  EXPECT_NEAR(w.x, -1, 1e-15);
  EXPECT_NEAR(w.y, 0, 1e-15);
  const Vec3 a = euler_angles(rotation_of({0.3, 0, 0}));
  EXPECT_NEAR(a.x, 0.3, 1e-15);
  const Mat3 m = inverse(diagonal(2, 4, 8));
  EXPECT_DOUBLE_EQ(m[4], 0.25);
  // [[2, 1, 0], [1, 2, 0], [0, 0, 5]] has eigenvalues 1, 3, 5.
  EXPECT_NEAR(smallest_eigenvalue({2, 1, 0, 1, 2, 0, 0, 0, 5}), 1.0, 1e-12);
}

TEST(RigidBody, FallsFreelyAlongTheExactParabola) {
  // Symplectic (position Verlet) is exact for a constant acceleration.
  const RigidBody body(free_body(), 2.0, diagonal(1, 1, 1), 3, {0, 0, -9.81});
  BodyState s = body.initial({0, 0, 1});
  s.velocity = {1, 0, 0};
  const double dt = 1e-3;
  s = run_symplectic(body, s, {}, dt, 1000);
  EXPECT_NEAR(s.center.z, 1 - 0.5 * 9.81, 1e-12);
  EXPECT_NEAR(s.center.x, 1.0, 1e-12);
  EXPECT_NEAR(s.velocity.z, -9.81, 1e-12);
}

TEST(RigidBody, FluidForceBalancingGravityHoldsTheBody) {
  const RigidBody body(free_body(), 3.0, diagonal(1, 1, 1), 2, {0, 0, -9.81});
  const BodyState s =
      run_symplectic(body, body.initial({0.5, 0, 0.2}), {{0, 0, 3.0 * 9.81}, {}}, 1e-3, 100);
  EXPECT_DOUBLE_EQ(s.center.z, 0.2);
  EXPECT_DOUBLE_EQ(s.velocity.z, 0.0);
}

TEST(RigidBody, MasksAndImposedVelocitiesHold) {
  FloatingDef def;
  def.translation_dof = {1, 1, 0};
  def.rotation_dof = {0, 1, 1};
  const double none = std::nan("");
  def.linearvel = series({{0, 0.5, none, none}});
  const RigidBody body(def, 1.0, diagonal(1, 2, 3), 3, {0, 0, -9.81});
  BodyState s = body.initial({0, 0, 0});
  s.omega = {1, 1, 1};
  body.constrain(s, 0);
  EXPECT_EQ(s.omega.x, 0);
  s = run_symplectic(body, s, {{3, 0, 0}, {1, 0, 0}}, 1e-3, 1000);
  EXPECT_DOUBLE_EQ(s.center.z, 0.0);    // translation z masked: gravity does nothing
  EXPECT_NEAR(s.center.x, 0.5, 1e-12);  // the imposed vx, whatever the force
  EXPECT_EQ(s.omega.x, 0);              // a torque about a masked axis does nothing
  // In 2D only x-z translation and rotation about y remain.
  const RigidBody flat(free_body(), 1.0, diagonal(1, 1, 1), 2, {0, -9.81, 0});
  BodyState f = flat.initial({0, 0, 0});
  f = run_symplectic(flat, f, {{0, 0, 0}, {1, 1, 1}}, 1e-3, 10);
  EXPECT_EQ(f.center.y, 0);
  EXPECT_EQ(f.omega.x, 0);
  EXPECT_EQ(f.omega.z, 0);
  EXPECT_GT(f.omega.y, 0);
}

TEST(RigidBody, TorqueFreeSpinKeepsAngularMomentumAndEnergyToSecondOrder) {
  // A spin about no principal axis of an asymmetric body: without the gyroscopic term the
  // angular momentum in the world frame would not be conserved at all. With it the error is
  // the integrator's, second order in dt: halving dt divides it by about 4.
  const Mat3 inertia = diagonal(1, 2, 3);
  const RigidBody body(free_body(), 1.0, inertia, 3, {0, 0, 0});
  const auto errors = [&](double dt) {
    BodyState s = body.initial({0, 0, 0});
    s.omega = {1, 0.2, 0.5};
    const Vec3 l0 = angular_momentum(s, inertia);
    const double e0 = 0.5 * dot(s.omega, l0);
    s = run_symplectic(body, s, {}, dt, static_cast<int>(std::lround(4.0 / dt)));
    const Vec3 l = angular_momentum(s, inertia);
    return std::pair<double, double>{norm(l - l0) / norm(l0),
                                     std::fabs(0.5 * dot(s.omega, l) - e0) / e0};
  };
  const auto [l1, e1] = errors(2e-3);
  const auto [l2, e2] = errors(1e-3);
  EXPECT_LT(l1, 1e-4);
  EXPECT_LT(e1, 1e-4);
  EXPECT_GT(l1 / l2, 3.0);
  EXPECT_LT(l1 / l2, 5.0);
  // The spin really moved about: the body's axes turned by much more than the error.
  BodyState s = body.initial({0, 0, 0});
  s.omega = {1, 0.2, 0.5};
  s = run_symplectic(body, s, {}, 1e-3, 4000);
  EXPECT_GT(norm(s.omega - Vec3{1, 0.2, 0.5}), 0.1);
  const Quaternion& q = s.orientation;
  EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-14);
}

TEST(RigidBody, VerletIsExactOnAConstantAcceleration) {
  // With the velocity at n - 1 the exact one (the leapfrog's second sequence in step), both
  // the 2 dt step and the Euler step follow the parabola.
  const RigidBody body(free_body(), 1.0, diagonal(1, 1, 1), 3, {0, 0, -9.81});
  BodyState s = body.initial({0, 0, 0});
  s.velocity_prev = {0, 0, 9.81e-3};
  for (int k = 0; k < 100; ++k) s = body.verlet(s, {}, 1e-3, k % 40 == 39, k * 1e-3);
  EXPECT_NEAR(s.center.z, -0.5 * 9.81 * 0.01, 1e-12);
  EXPECT_NEAR(s.velocity.z, -9.81 * 0.1, 1e-12);
}

/// An imposed velocity ramp vx = t (rows at 0 and 1 s, held after): the Symplectic centre
/// integrates it by the trapezoid rule, exact for a linear velocity: x = t^2 / 2 to 1 s, then
/// x = 1/2 + (t - 1). vz is imposed 0 to 1 s; a third row at 1 s with z "none" (a jump) frees
/// it from then on, and gravity takes it.
TEST(RigidBody, ImposedVelocitySeriesIsFollowedInTime) {
  const double none = std::nan("");
  FloatingDef def;
  def.linearvel = series({{0, 0, none, 0}, {1, 1, none, 0}, {1, 1, none, none}});
  const RigidBody body(def, 1.0, diagonal(1, 1, 1), 3, {0, 0, -9.81});
  BodyState s = run_symplectic(body, body.initial({0, 0, 0}), {}, 1e-3, 1000);
  EXPECT_NEAR(s.center.x, 0.5, 1e-12);
  EXPECT_NEAR(s.velocity.x, 1.0, 1e-12);
  EXPECT_EQ(s.center.z, 0.0);  // imposed 0 to 1 s
  BodyState later = s;
  for (int k = 1000; k < 1500; ++k) {
    const BodyState half = body.predictor(later, {}, 1e-3, k * 1e-3);
    later = body.corrector(later, half, {}, 1e-3, k * 1e-3);
  }
  EXPECT_NEAR(later.center.x, 1.0, 1e-12);           // held at vx = 1
  EXPECT_NEAR(later.velocity.z, -9.81 * 0.5, 1e-9);  // free from 1 s: falling
}

/// An external force that jumps from 0 to 2 N at 0.5 s (two rows at one time) on a 1 kg body
/// without gravity: v = 2 (t - 0.5) after it, exactly, when the jump falls on a step's start.
TEST(RigidBody, ExternalForceSeriesJumps) {
  FloatingDef def;
  def.linearforce = series({{0, 0, 0, 0}, {0.5, 0, 0, 0}, {0.5, 2, 0, 0}});
  EXPECT_EQ(def.linearforce.load_at(0.25).x, 0);
  EXPECT_EQ(def.linearforce.load_at(0.5).x, 2);  // the later row of the jump
  EXPECT_EQ(def.linearforce.load_at(9).x, 2);    // the last row holds
  const RigidBody body(def, 1.0, diagonal(1, 1, 1), 3, {0, 0, 0});
  const BodyState s = run_symplectic(body, body.initial({0, 0, 0}), {}, 1.0 / 1024, 1024);
  EXPECT_NEAR(s.velocity.x, 1.0, 1e-12);
  EXPECT_NEAR(s.center.x, 0.25, 1e-12);
}

TEST(ExactSum, SameBitsInAnyOrderAndSplit) {
  const Ranks peers = Ranks::of(IoComm::serial());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  std::vector<double> terms(10000);
  for (double& t : terms) t = g(rng) * std::exp(3 * g(rng));
  const auto sum = [&](const std::vector<double>& v, int chunks) {
    ExactSum e({v.size()});
    for (double t : v) e.maxima()[0] = std::max(e.maxima()[0], std::fabs(t));
    e.fix_grid(peers);
    // As threads would: partial integer sums of chunks, added afterwards.
    const std::size_t per = (v.size() + chunks - 1) / chunks;
    for (std::size_t c0 = 0; c0 < v.size(); c0 += per) {
      std::int64_t part = 0;
      for (std::size_t k = c0; k < std::min(v.size(), c0 + per); ++k) part += e.quantise(0, v[k]);
      e.sums()[0] += part;
    }
    return e.finish(peers)[0];
  };
  const double a = sum(terms, 1);
  std::vector<double> shuffled = terms;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  EXPECT_EQ(a, sum(shuffled, 7));
  EXPECT_EQ(a, sum(shuffled, 3));
  long double exact = 0;
  for (double t : terms) exact += t;
  double largest = 0;
  for (double t : terms) largest = std::max(largest, std::fabs(t));
  // Each term moves by at most half the grid's spacing, below max (n + 1) 2^-60.
  EXPECT_LE(std::fabs(a - static_cast<double>(exact)),
            terms.size() * 0.5 * largest * (terms.size() + 1) * std::ldexp(1.0, -60) +
                1e-15 * std::fabs(static_cast<double>(exact)));
}

}  // namespace
}  // namespace sph::solver

namespace sph::solver {
namespace {

ContactMaterial material(double young, double poisson, double e, double mu) {
  ContactMaterial m;
  m.name = "m";
  m.young = young;
  m.poisson = poisson;
  m.restitution = e;
  m.friction = mu;
  return m;
}

TEST(Contact, HertzForceOfTwoSpheresOfDiameterDp) {
  // F = (4/3) E* sqrt(R*) delta^(3/2), R* = dp / 4, 1 / E* = 2 (1 - nu^2) / E; at rest no
  // damping, no friction.
  const ContactModel model({material(1e8, 0.3, 0.5, 0.3)}, 0.01);
  const double delta = 0.0015;
  const ContactForce f = model.force(model.pair(0, 0), {0, 0, 0.01 - delta}, {}, 1.0, 1e3);
  const double e_star = 1e8 / (2 * (1 - 0.09));
  EXPECT_NEAR(f.force.z, 4.0 / 3.0 * e_star * std::sqrt(0.0025) * std::pow(delta, 1.5), 1e-9);
  EXPECT_EQ(f.force.x, 0);
  // Apart: nothing.
  EXPECT_EQ(model.force(model.pair(0, 0), {0, 0, 0.0101}, {}, 1.0, 1e3).normal, 0);
  // Sliding fast: Coulomb's mu F_n against the slip; slowly, the damper c_t v_t below it.
  const ContactForce s = model.force(model.pair(0, 0), {0, 0, 0.01 - delta}, {1, 0, 0}, 1.0, 1e3);
  EXPECT_NEAR(s.force.x, -0.3 * s.normal, 1e-9 * s.normal);
  const ContactForce slow =
      model.force(model.pair(0, 0), {0, 0, 0.01 - delta}, {1e-3, 0, 0}, 1.0, 1e3);
  EXPECT_NEAR(slow.force.x, -1.0, 1e-12);
}

TEST(Contact, DampingGivesTheRestitutionAskedFor) {
  for (double e : {0.2, 0.5, 0.8, 0.95}) {
    const double alpha = ContactModel::damping_for(e);
    EXPECT_NEAR(ContactModel::restitution_of(alpha), e, 1e-6) << e;
  }
  EXPECT_NEAR(ContactModel::restitution_of(0), 1.0, 1e-6);  // undamped: elastic
}

TEST(Contact, ABodyDroppedOnAWallBouncesWithTheRestitution) {
  // One sphere of mass m on a plane, integrated with small steps: the rebound speed over the
  // impact speed is e, whatever the impact speed (the damping's delta^(1/4)).
  const ContactModel model({material(1e7, 0.3, 0.6, 0)}, 0.01);
  for (double speed : {0.1, 1.0, 3.0}) {
    double z = 0.005 + 1e-9, v = -speed;  // the centre just above contact (radius dp / 2)
    const double m = 0.5, dt = 1e-7;
    for (int k = 0; k < 2000000 && !(z > 0.005 && v > 0); ++k) {
      const ContactForce f = model.plane_force(model.pair(0, 0), {0, 0, 1}, z, {0, 0, v}, m, 0);
      v += dt * f.force.z / m;
      z += dt * v;
    }
    EXPECT_NEAR(v / speed, 0.6, 2e-3) << speed;
  }
}

}  // namespace
}  // namespace sph::solver
