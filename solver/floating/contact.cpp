#include "solver/floating/contact.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace sph::solver {

double ContactModel::restitution_of(double alpha) {
  // x'' = -max(0, x^(3/2) + alpha x^(1/4) x'), x(0) = 0, x'(0) = 1, RK4 until x < 0 again; the
  // undamped contact lasts 3.22 time units, so a step of 1e-4 resolves it.
  const auto accel = [alpha](double x, double v) {
    if (x <= 0) return 0.0;
    return -std::max(0.0, x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v);
  };
  double x = 0, v = 1;
  const double h = 1e-4;
  for (int k = 0; k < 10000000; ++k) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double x_new = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_new = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x_new < 0 && k > 0) return -v_new;
    x = x_new;
    v = v_new;
  }
  return 0;
}

double ContactModel::damping_for(double restitution) {
  if (restitution >= 1) return 0;
  double lo = 0, hi = 1;
  while (restitution_of(hi) > restitution) hi *= 2;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ContactModel::ContactModel(const std::vector<ContactMaterial>& materials, double dp)
    : materials_(materials), dp_(dp) {
  const std::size_t n = materials_.size();
  pairs_.resize(n * n);
  std::map<double, double> alpha;  // by restitution: a few distinct values
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      const ContactMaterial& ma = materials_[a];
      const ContactMaterial& mb = materials_[b];
      ContactPair& p = pairs_[a * n + b];
      p.e_star = 1.0 / ((1 - ma.poisson * ma.poisson) / ma.young +
                        (1 - mb.poisson * mb.poisson) / mb.young);
      const double e = 0.5 * (ma.restitution + mb.restitution);
      if (!alpha.count(e)) alpha[e] = damping_for(e);
      p.alpha = alpha[e];
      p.friction = 0.5 * (ma.friction + mb.friction);
    }
  }
}

ContactForce ContactModel::force(const ContactPair& p, const Vec3& d, const Vec3& v, double m_eff,
                                 double c_t) const {
  const double r = norm(d);
  if (!(r > 0) || !(r < dp_)) return {};
  return normal_force(p, d / r, dp_ - r, 0.25 * dp_, v, m_eff, c_t);
}

ContactForce ContactModel::plane_force(const ContactPair& p, const Vec3& n, double distance,
                                       const Vec3& v, double m_eff, double c_t) const {
  const double delta = 0.5 * dp_ - distance;
  if (!(delta > 0)) return {};
  return normal_force(p, n, delta, 0.5 * dp_, v, m_eff, c_t);
}

ContactForce ContactModel::normal_force(const ContactPair& p, const Vec3& n, double delta,
                                        double r_star, const Vec3& v, double m_eff,
                                        double c_t) const {
  ContactForce out;
  const double k = (4.0 / 3.0) * p.e_star * std::sqrt(r_star);
  const double root = std::sqrt(delta);
  const double v_n = dot(v, n);
  const double f_n = std::max(0.0, k * delta * root - p.alpha * std::sqrt(k * m_eff * root) * v_n);
  Vec3 f = n * f_n;
  const Vec3 v_t = v - n * v_n;
  const double speed_t = norm(v_t);
  if (speed_t > 0 && p.friction > 0)
    f += v_t * (-std::min(p.friction * f_n, c_t * speed_t) / speed_t);
  out.force = f;
  out.normal = f_n;
  out.stiffness = 1.5 * k * root;
  return out;
}

}  // namespace sph::solver
