#pragma once
/// \file
/// \brief atan2 of several independent arguments at once (internal), for the closed-form IK.
///
/// One atan2 is latency-bound (libm's takes about 20 ns); the closed-form IK needs up to nine, mostly
/// independent of each other, so they are computed together, two per SSE2 instruction.
///
/// Method: t = min(|x|, |y|) / max(|x|, |y|) in [0, 1]; atan t = atan c_k + atan((t - c_k) / (1 + t c_k))
/// with c_k = tan(k pi / 12) (k = 0..3, chosen by comparisons), which leaves |t'| <= tan(pi / 24) = 0.1317,
/// where the Taylor series of atan to t'^17 is within 1e-17 relative (evaluated by Estrin's scheme); then
/// the octant: pi/2 - a when |y| > |x|, pi - a when x < 0, the sign of y. Within 2 ulp of the exact value
/// for finite arguments (atan2_test); non-finite arguments, and targets without SSE2, use std::atan2.

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "mobmanip/detail/polynomial.hpp"

namespace mobmanip::detail {

#if defined(__SSE2__) && defined(__GNUC__)
/// atan2 of two pairs (y, x), SSE2; finite arguments.
inline __m128d atan2_pd(__m128d y, __m128d x) noexcept {
  // c_k = tan(k pi / 12) as doubles, and atan of those doubles (computed with mpmath at 50 digits)
  constexpr double kC1 = 0x1.126145e9ecd56p-2, kC2 = 0x1.279a74590331cp-1;
  constexpr double kA1 = 0x1.0c152382d7365p-2, kA2 = 0x1.0c152382d7365p-1, kA3 = 0x1.921fb54442d18p-1;
  // the interval boundaries tan((2k + 1) pi / 24)
  constexpr double kB0 = 0.13165249758739586, kB1 = 0.41421356237309503, kB2 = 0.7673269879789604;
  constexpr double kPio2Hi = 0x1.921fb54442d18p+0, kPio2Lo = 0x1.1a62633145c07p-54;
  constexpr double kPiHi = 0x1.921fb54442d18p+1, kPiLo = 0x1.1a62633145c07p-53;
  constexpr double kAtan[8] = {-1.0 / 3.0,  1.0 / 5.0,  -1.0 / 7.0,  1.0 / 9.0,
                               -1.0 / 11.0, 1.0 / 13.0, -1.0 / 15.0, 1.0 / 17.0};
  const __m128d sign = _mm_set1_pd(-0.0), one = _mm_set1_pd(1.0);
  const __m128d ax = _mm_andnot_pd(sign, x), ay = _mm_andnot_pd(sign, y);
  // t = num / den = min / max in [0, 1] (0 for x = y = 0)
  const __m128d num = _mm_min_pd(ax, ay);
  const __m128d den = _mm_max_pd(_mm_max_pd(ax, ay), _mm_set1_pd(std::numeric_limits<double>::denorm_min()));
  // the nearest c_k: masks of t beyond each boundary, nested (g2 within g1 within g0)
  const __m128d g0 = _mm_cmpgt_pd(num, den * kB0), g1 = _mm_cmpgt_pd(num, den * kB1);
  const __m128d g2 = _mm_cmpgt_pd(num, den * kB2);
  const __m128d in1 = _mm_andnot_pd(g1, g0), in2 = _mm_andnot_pd(g2, g1);
  const __m128d c =
      _mm_or_pd(_mm_or_pd(_mm_and_pd(in1, _mm_set1_pd(kC1)), _mm_and_pd(in2, _mm_set1_pd(kC2))), _mm_and_pd(g2, one));
  const __m128d base = _mm_or_pd(_mm_or_pd(_mm_and_pd(in1, _mm_set1_pd(kA1)), _mm_and_pd(in2, _mm_set1_pd(kA2))),
                                 _mm_and_pd(g2, _mm_set1_pd(kA3)));
  // u = (t - c) / (1 + t c), written with num and den (one division)
  const __m128d u = (num - c * den) / (den + c * num);
  const __m128d u2 = u * u;
  // atan u = u - u^3/3 + u^5/5 - ... - u^15/15 + u^17/17
  __m128d a = base + (u + u * u2 * estrin(u2, kAtan));
  // |y| > |x|: atan(|y| / |x|) = pi/2 - atan(|x| / |y|)
  const __m128d swap = _mm_and_pd(_mm_cmpgt_pd(ay, ax), one);
  a = (swap * kPio2Hi + (1.0 - 2.0 * swap) * a) + swap * kPio2Lo;
  // x < 0 (or -0): pi - a (the sign bit of x as 0 or 1)
  const __m128d left = _mm_and_pd(_mm_castsi128_pd(_mm_srai_epi32(_mm_castpd_si128(x), 31)), one);
  a = (left * kPiHi + (1.0 - 2.0 * left) * a) + left * kPiLo;
  // the sign of y
  return _mm_or_pd(a, _mm_and_pd(sign, y));
}
#endif

/// \brief atan2(y[i], x[i]) (rad, in [-pi, pi]) for i < M, computed together (two at a time with SSE2;
/// elsewhere, and for non-finite arguments, std::atan2).
template <int M>
inline void atan2_n(const double (&y)[M], const double (&x)[M], double (&out)[M]) noexcept {
  bool finite = true;
  for (int i = 0; i < M; ++i) finite = finite && std::isfinite(x[i]) && std::isfinite(y[i]);
#if defined(__SSE2__) && defined(__GNUC__)
  if (finite) {
    for (int i = 0; i < M; i += 2) {
      const int j = i + 1 < M ? i + 1 : i;  // an odd count repeats the last argument
      double pair[2];
      _mm_storeu_pd(pair, atan2_pd(_mm_set_pd(y[j], y[i]), _mm_set_pd(x[j], x[i])));
      out[i] = pair[0];
      if (j != i) out[j] = pair[1];
    }
    return;
  }
#endif
  for (int i = 0; i < M; ++i) out[i] = std::atan2(y[i], x[i]);
}

}  // namespace mobmanip::detail
