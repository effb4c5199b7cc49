#include "gencase/transform.hpp"

#include <cmath>
#include <numbers>

namespace sph::gencase {

Transform Transform::translation(const Vec3& d) {
  Transform t;
  t.t_ = d;
  return t;
}

Transform Transform::rotation(double degrees, const Vec3& axis) {
  Transform t;
  const double len = norm(axis);
  if (len == 0) return t;
  const Vec3 u = axis / len;
  const double a = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a), k = 1 - c;
  t.m_ = {{{c + u.x * u.x * k, u.x * u.y * k - u.z * s, u.x * u.z * k + u.y * s},
           {u.y * u.x * k + u.z * s, c + u.y * u.y * k, u.y * u.z * k - u.x * s},
           {u.z * u.x * k - u.y * s, u.z * u.y * k + u.x * s, c + u.z * u.z * k}}};
  // Exact zeros and ones for quarter turns keep lattice-aligned shapes on the lattice.
  for (auto& row : t.m_) {
    for (double& v : row) {
      if (std::abs(v) < 1e-15) v = 0;
      if (std::abs(v - 1) < 1e-15) v = 1;
      if (std::abs(v + 1) < 1e-15) v = -1;
    }
  }
  return t;
}

Transform Transform::scaling(const Vec3& s) {
  Transform t;
  t.m_ = {{{s.x, 0, 0}, {0, s.y, 0}, {0, 0, s.z}}};
  return t;
}

Transform Transform::then_local(const Transform& o) const {
  Transform r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m_[i][j] = m_[i][0] * o.m_[0][j] + m_[i][1] * o.m_[1][j] + m_[i][2] * o.m_[2][j];
    }
  }
  r.t_ = apply(o.t_);
  return r;
}

Vec3 Transform::apply_linear(const Vec3& v) const {
  return {m_[0][0] * v.x + m_[0][1] * v.y + m_[0][2] * v.z,
          m_[1][0] * v.x + m_[1][1] * v.y + m_[1][2] * v.z,
          m_[2][0] * v.x + m_[2][1] * v.y + m_[2][2] * v.z};
}

Vec3 Transform::apply(const Vec3& p) const {
  return apply_linear(p) + t_;
}

Transform Transform::inverse() const {
  const auto& a = m_;
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  Transform r;
  r.m_ = {{{(a[1][1] * a[2][2] - a[1][2] * a[2][1]) / det,
            (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det,
            (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det},
           {(a[1][2] * a[2][0] - a[1][0] * a[2][2]) / det,
            (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det,
            (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det},
           {(a[1][0] * a[2][1] - a[1][1] * a[2][0]) / det,
            (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det,
            (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det}}};
  r.t_ = -r.apply_linear(t_);
  return r;
}

bool Transform::axis_aligned() const {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j && m_[i][j] != 0) return false;
    }
    if (m_[i][i] <= 0) return false;
  }
  return true;
}

double Transform::uniform_scale() const {
  // Columns of a rotation times a uniform scale are orthogonal with equal lengths.
  const Vec3 c0{m_[0][0], m_[1][0], m_[2][0]}, c1{m_[0][1], m_[1][1], m_[2][1]},
      c2{m_[0][2], m_[1][2], m_[2][2]};
  const double l0 = norm(c0), l1 = norm(c1), l2 = norm(c2);
  const double tol = 1e-12 * l0;
  if (std::abs(l0 - l1) > tol || std::abs(l0 - l2) > tol) return -1;
  if (std::abs(dot(c0, c1)) > tol * l0 || std::abs(dot(c0, c2)) > tol * l0 ||
      std::abs(dot(c1, c2)) > tol * l0) {
    return -1;
  }
  return l0;
}

bool Transform::identity() const {
  return axis_aligned() && uniform_scale() == 1 && t_ == Vec3{};
}

}  // namespace sph::gencase
