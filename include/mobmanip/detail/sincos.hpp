#pragma once
/// \file
/// \brief Fast, accurate sine and cosine of one argument in one call (internal).
///
/// Cody-Waite reduction by pi/2 with a three-part constant, then the Taylor polynomials of sin (to x^15)
/// and cos (to x^16) on [-pi/4, pi/4], evaluated by Estrin's scheme (detail/polynomial.hpp: the evaluation
/// is latency-bound). The truncation error there is below 5e-17; the result is within 2.3e-16 of the exact
/// value for |x| <= 1e5 (sincos_test; about 2.5 ulp at worst, 2 ulp where |value| > 0.1). Larger or
/// non-finite arguments fall back to std::sin / std::cos (NaN stays NaN).

#include <cmath>
#include <cstdint>
#include <cstring>

#include "mobmanip/detail/polynomial.hpp"

namespace mobmanip::detail {

/// The constants of the reduction and the polynomials, shared by sincos_n and the SIMD copies.
struct SincosConstants {
  static constexpr double kMaxReduced = 1e5;  ///< |x| up to which the reduction is accurate
  static constexpr double kTwoOverPi = 0.63661977236758134308;
  // pi/2 = hi + mid + lo, hi and mid with 32 significant bits so that k * hi and k * mid are exact
  // for |k| < 2^21 (split computed with mpmath at 60 digits).
  static constexpr double kPio2Hi = 0x1.921fb544p+0;
  static constexpr double kPio2Mid = 0x1.0b4611a6p-34;
  static constexpr double kPio2Lo = 0x1.3198a2e037073p-69;
  // adding 1.5 * 2^52 rounds to the nearest integer and leaves it in the low mantissa bits
  static constexpr double kRound = 6755399441055744.0;
  // the Taylor coefficients after the leading terms, in powers of r^2
  static constexpr double kSin[7] = {-1.0 / 6.0,        1.0 / 120.0,        -1.0 / 5040.0,         1.0 / 362880.0,
                                     -1.0 / 39916800.0, 1.0 / 6227020800.0, -1.0 / 1307674368000.0};
  static constexpr double kCos[7] = {1.0 / 24.0,        -1.0 / 720.0,         1.0 / 40320.0,         -1.0 / 3628800.0,
                                     1.0 / 479001600.0, -1.0 / 87178291200.0, 1.0 / 20922789888000.0};
};

/// Sine and cosine of M angles (rad) at once. Written as element-wise loops over straight-line code so
/// that the compiler vectorises them (SSE2: two angles per instruction); same accuracy as sincos().
template <int M>
inline void sincos_n(const double (&x)[M], double (&s)[M], double (&c)[M]) noexcept {
  using K = SincosConstants;
  bool small = true;
  for (int i = 0; i < M; ++i) small = small && (std::fabs(x[i]) <= K::kMaxReduced);  // false for NaN / inf
  if (!small) {
    for (int i = 0; i < M; ++i) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
    return;
  }
  double sr[M], cr[M];
  std::uint64_t quadrant[M];
  for (int i = 0; i < M; ++i) {
    const double shifted = x[i] * K::kTwoOverPi + K::kRound;
    std::memcpy(&quadrant[i], &shifted, sizeof(double));
    const double k = shifted - K::kRound;
    const double r = ((x[i] - k * K::kPio2Hi) - k * K::kPio2Mid) - k * K::kPio2Lo;
    const double r2 = r * r;
    // sin r = r (1 - r^2/3! + r^4/5! - ... - r^14/15!): truncation below 5e-17 on [-pi/4, pi/4]
    sr[i] = r + r * r2 * estrin(r2, K::kSin);
    // cos r = 1 - r^2/2! + r^4/4! - ... + r^16/16!
    cr[i] = 1.0 - 0.5 * r2 + r2 * r2 * estrin(r2, K::kCos);
  }
  // quadrant k mod 4: swap sin/cos on odd k and flip signs, without branches (random joint angles
  // would mispredict a switch)
  for (int i = 0; i < M; ++i) {
    const std::uint64_t q = quadrant[i];
    const std::uint64_t swap = 0 - (q & 1);
    std::uint64_t bs, bc;
    std::memcpy(&bs, &sr[i], sizeof bs);
    std::memcpy(&bc, &cr[i], sizeof bc);
    const std::uint64_t out_s = ((bs & ~swap) | (bc & swap)) ^ ((q & 2) << 62);
    const std::uint64_t out_c = ((bc & ~swap) | (bs & swap)) ^ (((q + 1) & 2) << 62);
    std::memcpy(&s[i], &out_s, sizeof(double));
    std::memcpy(&c[i], &out_c, sizeof(double));
  }
}

/// Sine and cosine of x (rad), computed together.
inline void sincos(double x, double& s, double& c) noexcept {
  const double xs[1] = {x};
  double ss[1], cs[1];
  sincos_n<1>(xs, ss, cs);
  s = ss[0];
  c = cs[0];
}

}  // namespace mobmanip::detail
