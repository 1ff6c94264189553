// Tests of detail/sincos.hpp against long-double std::sin / std::cos.
#include "mobmanip/detail/sincos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mobmanip/detail/random.hpp"

namespace {

double ulp_error(double got, long double ref) {
  const double r = static_cast<double>(ref);
  const double ulp = std::nextafter(std::fabs(r), std::numeric_limits<double>::infinity()) - std::fabs(r);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / static_cast<long double>(ulp));
}

TEST(Sincos, WithinTwoUlpOfLongDoubleOverTheJointRange) {
  mobmanip::detail::SplitMix64 rng(7);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = rng.uniform(-8.0, 8.0);
    double s, c;
    mobmanip::detail::sincos(x, s, c);
    const long double xl = x;
    // absolute error near zeros of sin/cos is measured against 1 ulp of 1 (the values are bounded by 1)
    const double es = std::fabs(static_cast<double>(s - std::sin(xl)));
    const double ec = std::fabs(static_cast<double>(c - std::cos(xl)));
    worst = std::max({worst, es, ec});
    if (std::fabs(s) > 0.1) {
      EXPECT_LE(ulp_error(s, std::sin(xl)), 2.0) << x;
    }
    if (std::fabs(c) > 0.1) {
      EXPECT_LE(ulp_error(c, std::cos(xl)), 2.0) << x;
    }
  }
  EXPECT_LT(worst, 2.3e-16);
}

TEST(Sincos, ExactAtSpecialPointsAndLargeArguments) {
  double s, c;
  mobmanip::detail::sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  mobmanip::detail::sincos(-0.0, s, c);
  EXPECT_EQ(c, 1.0);
  // quadrant boundaries and reduction with large k
  for (double x : {M_PI / 2, M_PI, -M_PI, 3 * M_PI / 2, 1000.25, -54321.5, 99999.0}) {
    mobmanip::detail::sincos(x, s, c);
    EXPECT_NEAR(s, std::sin(static_cast<long double>(x)), 4e-16) << x;
    EXPECT_NEAR(c, std::cos(static_cast<long double>(x)), 4e-16) << x;
  }
}

TEST(Sincos, NonFiniteAndHugeFallBack) {
  double s, c;
  mobmanip::detail::sincos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  mobmanip::detail::sincos(std::numeric_limits<double>::infinity(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  mobmanip::detail::sincos(1e12, s, c);
  EXPECT_DOUBLE_EQ(s, std::sin(1e12));
  EXPECT_DOUBLE_EQ(c, std::cos(1e12));
}

}  // namespace
