#pragma once
/// \file
/// \brief Sine and cosine of four angles in one AVX2 register, with fused multiply-adds (internal).
///
/// The same method as sincos_n (detail/sincos.hpp): Cody-Waite reduction by pi/2 with the three-part
/// constant, the Taylor polynomials of sin (to x^15) and cos (to x^16) on [-pi/4, pi/4] by Estrin's scheme,
/// branch-free quadrant selection; here every multiply-add is one FMA (one rounding instead of two) and the
/// quadrant is applied with blends. Results agree with sincos_n to rounding (a few ulp at most; sincos_avx2_test).
/// Only for |x| <= 1e5 (the reduction's range), checked by the caller with small_angles(); x86-64 with GCC
/// or Clang, call only when the CPU has AVX2 and FMA (avx2_fma_available()).

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MOBMANIP_HAVE_AVX2_FMA 1

#include <immintrin.h>

#include "mobmanip/detail/sincos.hpp"

namespace mobmanip::detail {

/// True when the CPU executes AVX2 and FMA (checked once).
inline bool avx2_fma_available() {
  static const bool available = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return available;
}

/// c[0] + c[1] z + ... + c[K-1] z^(K-1) lane by lane, by Estrin's scheme with z^2 and z^4 given (K = 7).
__attribute__((target("avx2,fma"))) inline __m256d estrin7_fma(__m256d z, __m256d z2, __m256d z4,
                                                               const double (&c)[7]) noexcept {
  const __m256d p0 = _mm256_fmadd_pd(_mm256_set1_pd(c[1]), z, _mm256_set1_pd(c[0]));
  const __m256d p1 = _mm256_fmadd_pd(_mm256_set1_pd(c[3]), z, _mm256_set1_pd(c[2]));
  const __m256d p2 = _mm256_fmadd_pd(_mm256_set1_pd(c[5]), z, _mm256_set1_pd(c[4]));
  const __m256d q0 = _mm256_fmadd_pd(p1, z2, p0);
  const __m256d q1 = _mm256_fmadd_pd(_mm256_set1_pd(c[6]), z2, p2);
  return _mm256_fmadd_pd(q1, z4, q0);
}

/// True when every lane of x has |x| <= 1e5 (false for NaN and inf).
__attribute__((target("avx2,fma"))) inline bool small_angles(__m256d x) noexcept {
  const __m256d magnitude = _mm256_andnot_pd(_mm256_set1_pd(-0.0), x);
  return _mm256_movemask_pd(_mm256_cmp_pd(magnitude, _mm256_set1_pd(SincosConstants::kMaxReduced), _CMP_LE_OQ)) == 0xf;
}

/// \brief Sine `s` and cosine `c` of the four angles x (rad), each |x| <= 1e5 (small_angles()).
__attribute__((target("avx2,fma"))) inline void sincos_avx2(__m256d x, __m256d& s, __m256d& c) noexcept {
  using K = SincosConstants;
  const __m256d round = _mm256_set1_pd(K::kRound);
  const __m256d shifted = _mm256_fmadd_pd(x, _mm256_set1_pd(K::kTwoOverPi), round);
  const __m256d k = _mm256_sub_pd(shifted, round);
  __m256d r = _mm256_fnmadd_pd(k, _mm256_set1_pd(K::kPio2Hi), x);
  r = _mm256_fnmadd_pd(k, _mm256_set1_pd(K::kPio2Mid), r);
  r = _mm256_fnmadd_pd(k, _mm256_set1_pd(K::kPio2Lo), r);
  const __m256d r2 = _mm256_mul_pd(r, r), r4 = _mm256_mul_pd(r2, r2), r8 = _mm256_mul_pd(r4, r4);
  const __m256d sr = _mm256_fmadd_pd(_mm256_mul_pd(r, r2), estrin7_fma(r2, r4, r8, K::kSin), r);
  const __m256d cr = _mm256_fmadd_pd(r4, estrin7_fma(r2, r4, r8, K::kCos),
                                     _mm256_fnmadd_pd(_mm256_set1_pd(0.5), r2, _mm256_set1_pd(1.0)));
  // quadrant q = k mod 4 in the low bits of `shifted`: odd q swaps sin and cos (blend on bit 0 moved to
  // the sign bit), q = 2, 3 negates sin and q = 1, 2 negates cos (bit 1 of q, of q + 1, to the sign bit)
  const __m256i q = _mm256_castpd_si256(shifted);
  const __m256d swap = _mm256_castsi256_pd(_mm256_slli_epi64(q, 63));
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d flip_s = _mm256_and_pd(_mm256_castsi256_pd(_mm256_slli_epi64(q, 62)), sign);
  const __m256d flip_c =
      _mm256_and_pd(_mm256_castsi256_pd(_mm256_slli_epi64(_mm256_add_epi64(q, _mm256_set1_epi64x(1)), 62)), sign);
  s = _mm256_xor_pd(_mm256_blendv_pd(sr, cr, swap), flip_s);
  c = _mm256_xor_pd(_mm256_blendv_pd(cr, sr, swap), flip_c);
}

}  // namespace mobmanip::detail

#endif
