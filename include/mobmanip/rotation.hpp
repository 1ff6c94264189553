#pragma once
/// \file
/// \brief Rotation helpers shared by the IK solvers: SO(3) logarithm and direction errors.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace mobmanip {

/// \brief Rotation vector (axis * angle, rad) of R, i.e. log(R) in SO(3); angle in [0, pi].
inline Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(t) axis
  const double s2 = v.norm();                                                        // 2 sin t
  const double c2 = R.trace() - 1.0;                                                 // 2 cos t
  const double angle = std::atan2(s2, c2);
  if (angle < 1e-6) return 0.5 * v;  // sin t / t = 1 - t^2/6: below 1e-12 relative here
  if (angle < 3.0) return (angle / s2) * v;
  // near pi the antisymmetric part vanishes: take the axis from the symmetric part
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// \brief The rotation vector (rad) turning unit direction `from` onto unit direction `to`, about the
/// axis perpendicular to both (the shortest rotation); zero when they coincide.
inline Eigen::Vector3d direction_error(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d axis = from.cross(to);
  const double s = axis.norm();
  const double c = from.dot(to);
  const double angle = std::atan2(s, c);
  if (s > 1e-12) return (angle / s) * axis;
  if (c > 0.0) return axis;  // aligned: (angle / s) -> 1
  // opposite: any axis perpendicular to `from`
  Eigen::Vector3d perp = from.unitOrthogonal();
  return angle * perp;
}

}  // namespace mobmanip
