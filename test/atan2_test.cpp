// Tests of detail/atan2.hpp against long-double std::atan2.
#include "mobmanip/detail/atan2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mobmanip/detail/random.hpp"

namespace {

// error in units of the last place of the exact value (of 1 ulp of pi / 4 near zero, where the result is tiny)
double ulp_error(double got, long double ref) {
  const double r = std::max(std::fabs(static_cast<double>(ref)), 0.785);
  const double ulp = std::nextafter(r, std::numeric_limits<double>::infinity()) - r;
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / static_cast<long double>(ulp));
}

TEST(Atan2, WithinTwoUlpOfLongDoubleInEveryQuadrant) {
  mobmanip::detail::SplitMix64 rng(8);
  double worst = 0.0;
  for (int n = 0; n < 50000; ++n) {
    double y[4], x[4], a[4];
    for (int i = 0; i < 4; ++i) {
      // magnitudes over several decades, so that every interval of t = min / max is visited
      y[i] = rng.uniform(-1.0, 1.0) * std::pow(10.0, rng.uniform(-3.0, 3.0));
      x[i] = rng.uniform(-1.0, 1.0) * std::pow(10.0, rng.uniform(-3.0, 3.0));
    }
    mobmanip::detail::atan2_n<4>(y, x, a);
    for (int i = 0; i < 4; ++i) {
      const double e = ulp_error(a[i], std::atan2(static_cast<long double>(y[i]), static_cast<long double>(x[i])));
      worst = std::max(worst, e);
      EXPECT_LE(e, 2.0) << y[i] << " " << x[i];
    }
  }
  EXPECT_GT(worst, 0.0);
}

TEST(Atan2, IntervalBoundariesAxesAndZeros) {
  // t on the boundaries of the reduction intervals, the diagonals, the axes and signed zeros: as std::atan2
  const double t[] = {
      0.0, 0.13165249758739586, 0.2679491924311227, 0.41421356237309503, 0.5773502691896257, 0.7673269879789604, 1.0};
  for (double v : t) {
    for (double sy : {1.0, -1.0}) {
      for (double sx : {1.0, -1.0}) {
        for (bool swap : {false, true}) {
          const double y[1] = {sy * (swap ? 1.0 : v)}, x[1] = {sx * (swap ? v : 1.0)};
          double a[1];
          mobmanip::detail::atan2_n<1>(y, x, a);
          EXPECT_NEAR(a[0], std::atan2(y[0], x[0]), 4.5e-16) << y[0] << " " << x[0];
        }
      }
    }
  }
  const double y[4] = {0.0, 0.0, -0.0, -0.0}, x[4] = {1.0, -1.0, 1.0, -1.0};
  double a[4];
  mobmanip::detail::atan2_n<4>(y, x, a);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a[i], std::atan2(y[i], x[i])) << i;
}

TEST(Atan2, NonFiniteFallsBack) {
  const double inf = std::numeric_limits<double>::infinity();
  const double y[3] = {inf, 1.0, std::nan("")}, x[3] = {1.0, -inf, 1.0};
  double a[3];
  mobmanip::detail::atan2_n<3>(y, x, a);
  EXPECT_DOUBLE_EQ(a[0], std::atan2(inf, 1.0));
  EXPECT_DOUBLE_EQ(a[1], std::atan2(1.0, -inf));
  EXPECT_TRUE(std::isnan(a[2]));
}

}  // namespace
