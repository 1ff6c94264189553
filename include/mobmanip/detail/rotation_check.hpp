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
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < kRotationTolerance && R.determinant() > 0.0;
}

}  // namespace mobmanip::detail
