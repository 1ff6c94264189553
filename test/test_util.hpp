#pragma once
// Shared helpers of the unit tests: random configurations and comparisons.

#include <Eigen/Core>

#include "mobmanip/detail/random.hpp"

namespace mobmanip::test {

/// A uniformly random joint vector within [lo, hi] (element-wise).
template <int N>
Eigen::Matrix<double, N, 1> random_in(detail::SplitMix64& rng, const Eigen::Matrix<double, N, 1>& lo,
                                      const Eigen::Matrix<double, N, 1>& hi) {
  Eigen::Matrix<double, N, 1> q;
  for (int i = 0; i < N; ++i) q[i] = rng.uniform(lo[i], hi[i]);
  return q;
}

}  // namespace mobmanip::test
