#pragma once
/// \file
/// \brief In-place Cholesky solve of a small symmetric positive-definite system (internal).
///
/// The IK normal equations (J^T W J + damping) are SPD by construction, so no pivoting is needed;
/// a plain, fully unrollable Cholesky is several times faster than a pivoting LDLT at these sizes.

#include <Eigen/Core>
#include <cmath>

namespace mobmanip::detail {

/// Solves H x = b for SPD H (N x N, only the lower triangle is read). Returns false, leaving x
/// unspecified, when a pivot is not positive (H not positive definite to working precision).
template <int N>
inline bool cholesky_solve(Eigen::Matrix<double, N, N> H, const Eigen::Matrix<double, N, 1>& b,
                           Eigen::Matrix<double, N, 1>& x) {
  // factor H = L L^T in place (L in the lower triangle, the diagonal holds 1 / L_jj)
  for (int j = 0; j < N; ++j) {
    double d = H(j, j);
    for (int k = 0; k < j; ++k) d -= H(j, k) * H(j, k);
    if (!(d > 0.0)) return false;
    const double inv = 1.0 / std::sqrt(d);
    H(j, j) = inv;
    for (int i = j + 1; i < N; ++i) {
      double s = H(i, j);
      for (int k = 0; k < j; ++k) s -= H(i, k) * H(j, k);
      H(i, j) = s * inv;
    }
  }
  // forward: L y = b
  for (int i = 0; i < N; ++i) {
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= H(i, k) * x[k];
    x[i] = s * H(i, i);
  }
  // backward: L^T x = y
  for (int i = N - 1; i >= 0; --i) {
    double s = x[i];
    for (int k = i + 1; k < N; ++k) s -= H(k, i) * x[k];
    x[i] = s * H(i, i);
  }
  return true;
}

}  // namespace mobmanip::detail
