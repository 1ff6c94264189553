#pragma once
/// \file
/// \brief Fast, accurate sine and cosine of one argument in one call (internal).
///
/// Cody-Waite reduction by pi/2 with a three-part constant, then the Taylor polynomials of sin (to x^15)
/// and cos (to x^16) on [-pi/4, pi/4]. The truncation error there is below 5e-17, so the result is within
/// about 1 ulp of the correctly rounded value for |x| <= 1e5. Larger or non-finite arguments fall back to
/// std::sin / std::cos (NaN stays NaN).

#include <cmath>

namespace mobmanip::detail {

/// Sine and cosine of x (rad), computed together.
inline void sincos(double x, double& s, double& c) noexcept {
  if (!(std::fabs(x) <= 1e5)) {  // also catches NaN and inf
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0.63661977236758134308;
  // pi/2 = hi + mid + lo, hi and mid with 32 significant bits so that k * hi and k * mid are exact
  // for |k| < 2^21 (split computed with mpmath at 60 digits).
  constexpr double kPio2Hi = 0x1.921fb544p+0;
  constexpr double kPio2Mid = 0x1.0b4611a6p-34;
  constexpr double kPio2Lo = 0x1.3198a2e037073p-69;
  const double k = std::nearbyint(x * kTwoOverPi);
  const double r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double r2 = r * r;
  // sin r = r (1 - r^2/3! + r^4/5! - ... - r^14/15!)
  double ps = -1.0 / 1307674368000.0;
  ps = ps * r2 + 1.0 / 6227020800.0;
  ps = ps * r2 - 1.0 / 39916800.0;
  ps = ps * r2 + 1.0 / 362880.0;
  ps = ps * r2 - 1.0 / 5040.0;
  ps = ps * r2 + 1.0 / 120.0;
  ps = ps * r2 - 1.0 / 6.0;
  const double sr = r + r * r2 * ps;
  // cos r = 1 - r^2/2! + r^4/4! - ... + r^16/16!
  double pc = 1.0 / 20922789888000.0;
  pc = pc * r2 - 1.0 / 87178291200.0;
  pc = pc * r2 + 1.0 / 479001600.0;
  pc = pc * r2 - 1.0 / 3628800.0;
  pc = pc * r2 + 1.0 / 40320.0;
  pc = pc * r2 - 1.0 / 720.0;
  pc = pc * r2 + 1.0 / 24.0;
  const double cr = 1.0 - 0.5 * r2 + r2 * r2 * pc;
  switch (static_cast<long>(k) & 3) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

}  // namespace mobmanip::detail
