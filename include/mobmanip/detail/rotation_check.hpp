#pragma once
/// \file
/// \brief Input check shared by the IK solvers: is a 3x3 matrix a rotation (internal).

#include <Eigen/Core>
#include <Eigen/LU>

namespace mobmanip::detail {

/// Orthonormality allowed of a target rotation, ||R^T R - I||_F (dimensionless, so relative to the unit
/// columns): a rotation assembled from rounded data passes, a scaled, sheared or reflected matrix fails.
inline constexpr double kRotationTolerance = 1e-6;

/// \brief True when R is a rotation matrix: orthonormal within kRotationTolerance and det R > 0 (not a
/// reflection). False for any NaN / inf entry.
inline bool is_rotation(const Eigen::Matrix3d& R) {
  // ||R^T R - I||_F^2 from the six distinct column products, det R = c0 . (c1 x c2)
  const Eigen::Vector3d c0 = R.col(0), c1 = R.col(1), c2 = R.col(2);
  const double d00 = c0.squaredNorm() - 1.0, d11 = c1.squaredNorm() - 1.0, d22 = c2.squaredNorm() - 1.0;
  const double d01 = c0.dot(c1), d02 = c0.dot(c2), d12 = c1.dot(c2);
  const double err2 = d00 * d00 + d11 * d11 + d22 * d22 + 2.0 * (d01 * d01 + d02 * d02 + d12 * d12);
  return err2 < kRotationTolerance * kRotationTolerance && c0.dot(c1.cross(c2)) > 0.0;
}

}  // namespace mobmanip::detail
