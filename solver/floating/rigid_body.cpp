#include "solver/floating/rigid_body.hpp"

namespace sph::solver {

RigidBody::RigidBody(const FloatingDef& def, double mass, const Mat3& inertia, int dim,
                     Vec3 gravity)
    : mass_(mass),
      inertia_(inertia),
      inverse_inertia_(inverse(inertia)),
      gravity_(gravity),
      linearvel_(def.linearvel),
      angularvel_(def.angularvel),
      linearforce_(def.linearforce),
      angularforce_(def.angularforce),
      linearvelini_(def.linearvelini),
      angularvelini_(def.angularvelini) {
  for (int i = 0; i < 3; ++i) {
    free_translation_[i] = def.translation_dof[i];
    free_rotation_[i] = def.rotation_dof[i];
  }
  if (dim == 2) {  // the x-z plane: no y translation, rotation about y only
    free_translation_[1] = 0;
    free_rotation_[0] = free_rotation_[2] = 0;
  }
}

Vec3 RigidBody::linear_acceleration(const BodyLoads& fluid, double t) const {
  Vec3 a = (fluid.force + linearforce_.load_at(t)) / mass_ + gravity_;
  const auto imposed = linearvel_.at(t);
  for (int i = 0; i < 3; ++i) {
    a[i] *= free_translation_[i];
    if (imposed[static_cast<std::size_t>(i)]) a[i] = 0;
  }
  return a;
}

Vec3 RigidBody::angular_acceleration(const BodyState& s, const BodyLoads& fluid, double t) const {
  const Mat3 r = rotation_matrix(s.orientation);
  const Vec3 wb = transposed_times(r, s.omega);
  const Vec3 tb = transposed_times(r, fluid.torque + angularforce_.load_at(t));
  Vec3 alpha = times(r, times(inverse_inertia_, tb - cross(wb, times(inertia_, wb))));
  const auto imposed = angularvel_.at(t);
  for (int i = 0; i < 3; ++i) {
    alpha[i] *= free_rotation_[i];
    if (imposed[static_cast<std::size_t>(i)]) alpha[i] = 0;
  }
  return alpha;
}

void RigidBody::constrain(BodyState& s, double t) const {
  const auto v = linearvel_.at(t), w = angularvel_.at(t);
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    s.velocity[i] = v[k] ? *v[k] : s.velocity[i] * free_translation_[i];
    s.omega[i] = w[k] ? *w[k] : s.omega[i] * free_rotation_[i];
  }
}

BodyState RigidBody::initial(const Vec3& center, double t) const {
  BodyState s;
  s.center = center;
  s.velocity = linearvelini_;
  s.omega = angularvelini_;
  constrain(s, t);
  s.velocity_prev = s.velocity;
  s.omega_prev = s.omega;
  return s;
}

BodyState RigidBody::predictor(const BodyState& n, const BodyLoads& loads, double dt,
                               double t) const {
  const double half = 0.5 * dt;
  BodyState s = n;
  s.velocity = n.velocity + half * linear_acceleration(loads, t);
  s.omega = n.omega + half * angular_acceleration(n, loads, t);
  s.center = n.center + half * n.velocity;
  s.orientation = normalised(multiply(rotation_of(half * n.omega), n.orientation));
  constrain(s, t + half);
  return s;
}

BodyState RigidBody::corrector(const BodyState& n, const BodyState& half, const BodyLoads& loads,
                               double dt, double t) const {
  BodyState s = n;
  s.velocity = n.velocity + dt * linear_acceleration(loads, t + 0.5 * dt);
  s.omega = n.omega + dt * angular_acceleration(half, loads, t + 0.5 * dt);
  constrain(s, t + dt);
  s.center = n.center + 0.5 * dt * (n.velocity + s.velocity);
  s.orientation = normalised(multiply(rotation_of(0.5 * dt * (n.omega + s.omega)), n.orientation));
  return s;
}

BodyState RigidBody::verlet(const BodyState& n, const BodyLoads& loads, double dt, bool euler,
                            double t) const {
  const Vec3 a = linear_acceleration(loads, t), alpha = angular_acceleration(n, loads, t);
  const double step = euler ? dt : 2 * dt;
  BodyState s = n;
  s.center = n.center + dt * n.velocity + 0.5 * dt * dt * a;
  s.orientation =
      normalised(multiply(rotation_of(dt * n.omega + 0.5 * dt * dt * alpha), n.orientation));
  s.velocity = (euler ? n.velocity : n.velocity_prev) + step * a;
  s.omega = (euler ? n.omega : n.omega_prev) + step * alpha;
  constrain(s, t + dt);
  s.velocity_prev = n.velocity;
  s.omega_prev = n.omega;
  return s;
}

}  // namespace sph::solver
