#pragma once
// Rotations as unit quaternions and 3 x 3 matrices: the floating bodies' orientation (the
// solver's rigid-body dynamics and partvtk's body boxes share this one convention: a
// quaternion turns the body frame into the world's, world = R(q) body).

#include <array>

#include "core/vec3.hpp"

namespace sph {

using Mat3 = std::array<double, 9>;  ///< row-major

struct Quaternion {
  double w = 1, x = 0, y = 0, z = 0;
};

Quaternion multiply(const Quaternion& a, const Quaternion& b);
/// The rotation by |theta| about theta / |theta| (identity for theta = 0).
Quaternion rotation_of(const Vec3& theta);
Quaternion conjugate(const Quaternion& q);
Quaternion normalised(const Quaternion& q);
Mat3 rotation_matrix(const Quaternion& q);
Vec3 times(const Mat3& m, const Vec3& v);
Vec3 transposed_times(const Mat3& m, const Vec3& v);
Mat3 inverse(const Mat3& m);
/// The smallest eigenvalue of a symmetric matrix (Jacobi rotations).
double smallest_eigenvalue(const Mat3& m);
/// Roll, pitch and yaw (radians; x, y, z in turn: R = Rz(yaw) Ry(pitch) Rx(roll)).
Vec3 euler_angles(const Quaternion& q);

}  // namespace sph
