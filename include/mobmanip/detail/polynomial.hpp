#pragma once
/// \file
/// \brief Polynomial evaluation by Estrin's scheme (internal), for the elementary functions in detail/.
///
/// Horner's rule needs K - 1 dependent multiply-adds; Estrin's scheme pairs the coefficients and combines
/// the pairs with z^2, z^4, ..., a dependency depth of about log2(K) multiply-adds. The short elementary
/// functions here (sincos_n, atan2_n) are latency-bound, so this is what makes them fast. The terms are
/// the same; only the order of the additions differs.

namespace mobmanip::detail {

/// \brief c[0] + c[1] z + ... + c[K-1] z^(K-1), by Estrin's scheme (K <= 8).
///
/// T is double, or a SIMD vector of doubles with arithmetic operators (GCC / Clang vector types such as
/// __m128d), evaluated lane by lane.
template <class T, int K>
inline T estrin(T z, const double (&c)[K]) noexcept {
  static_assert(K >= 1 && K <= 8, "up to eight coefficients");
  T p[4];  // pairs c[2j] + c[2j+1] z
  constexpr int kPairs = (K + 1) / 2;
  for (int j = 0; j < kPairs; ++j) p[j] = 2 * j + 1 < K ? c[2 * j] + c[2 * j + 1] * z : T{} + c[2 * j];
  if (kPairs == 1) return p[0];
  const T z2 = z * z;
  const T q0 = p[0] + p[1] * z2;
  if (kPairs == 2) return q0;
  const T q1 = kPairs == 3 ? p[2] : p[2] + p[3] * z2;
  return q0 + q1 * (z2 * z2);
}

}  // namespace mobmanip::detail
