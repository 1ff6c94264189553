// Tests of detail/sincos_avx2.hpp against long-double std::sin / std::cos and against sincos_n (run only
// where the CPU has AVX2 and FMA).
#include "mobmanip/detail/sincos_avx2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mobmanip/detail/random.hpp"

#ifdef MOBMANIP_HAVE_AVX2_FMA

namespace {

using mobmanip::detail::SplitMix64;

/// Sine and cosine of four angles through sincos_avx2.
__attribute__((target("avx2,fma"))) void sincos4(const double (&x)[4], double (&s)[4], double (&c)[4]) {
  __m256d vs, vc;
  mobmanip::detail::sincos_avx2(_mm256_loadu_pd(x), vs, vc);
  _mm256_storeu_pd(s, vs);
  _mm256_storeu_pd(c, vc);
}

__attribute__((target("avx2,fma"))) bool small4(const double (&x)[4]) {
  return mobmanip::detail::small_angles(_mm256_loadu_pd(x));
}

class SincosAvx2 : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!mobmanip::detail::avx2_fma_available()) GTEST_SKIP() << "no AVX2 / FMA on this CPU";
  }
};

TEST_F(SincosAvx2, WithinTheScalarBoundOfLongDoubleOverTheJointRange) {
  // the bound of sincos_test for sincos_n: 2.3e-16 absolute (values are bounded by 1)
  SplitMix64 rng(11);
  double worst = 0.0;
  for (int i = 0; i < 50000; ++i) {
    double x[4], s[4], c[4];
    for (double& v : x) v = rng.uniform(-11.0, 11.0);
    sincos4(x, s, c);
    for (int l = 0; l < 4; ++l) {
      const long double xl = x[l];
      worst = std::max({worst, std::fabs(static_cast<double>(s[l] - std::sin(xl))),
                        std::fabs(static_cast<double>(c[l] - std::cos(xl)))});
    }
  }
  EXPECT_LT(worst, 2.3e-16);
}

TEST_F(SincosAvx2, AgreesWithSincosNToRounding) {
  // the same reduction and polynomials, fused: a few ulp of 1 apart at most
  SplitMix64 rng(12);
  double worst = 0.0;
  for (int i = 0; i < 50000; ++i) {
    double x[4], s[4], c[4], s_ref[4], c_ref[4];
    for (double& v : x) v = rng.uniform(-1e5, 1e5) * (i % 2 == 0 ? 1.0 : 1e-4);
    sincos4(x, s, c);
    mobmanip::detail::sincos_n<4>(x, s_ref, c_ref);
    for (int l = 0; l < 4; ++l) worst = std::max({worst, std::fabs(s[l] - s_ref[l]), std::fabs(c[l] - c_ref[l])});
  }
  EXPECT_LT(worst, 4.0 * std::numeric_limits<double>::epsilon());
}

TEST_F(SincosAvx2, QuadrantBoundariesAndSigns) {
  const double x[4] = {0.0, M_PI / 2, -M_PI, 3 * M_PI / 2};
  double s[4], c[4];
  sincos4(x, s, c);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_NEAR(s[1], 1.0, 1e-16);
  EXPECT_NEAR(c[1], 0.0, 1e-16);
  EXPECT_NEAR(s[2], 0.0, 2e-16);
  EXPECT_NEAR(c[2], -1.0, 1e-16);
  EXPECT_NEAR(s[3], -1.0, 1e-16);
  EXPECT_NEAR(c[3], 0.0, 2e-16);
}

TEST_F(SincosAvx2, SmallAnglesRejectsLargeAndNonFinite) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(small4({1e5, -1e5, 0.0, -0.0}));
  EXPECT_FALSE(small4({0.0, 0.0, 100001.0, 0.0}));
  EXPECT_FALSE(small4({nan, 0.0, 0.0, 0.0}));
  EXPECT_FALSE(small4({0.0, 0.0, 0.0, -inf}));
}

}  // namespace

#endif
