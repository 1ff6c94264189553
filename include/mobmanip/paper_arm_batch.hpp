#pragma once
/// \file
/// \brief Forward kinematics of the paper's arm over many configurations at once (structure of arrays, SIMD).
///
/// The same closed form as PaperArm::tool_pose, evaluated for blocks of 8 configurations. The portable
/// kernel sends the 40 angles of a block (q1, q2, q2+q3, q2+q3+q4, q5 of each) through one detail::sincos_n,
/// then runs the pose products over the block's lanes; laid out as structure of arrays, every loop
/// vectorises (SSE2 on x86-64). On x86-64 with GCC or Clang a second kernel is written with AVX2 and FMA
/// intrinsics (four configurations per register, detail::sincos_avx2, every multiply-add fused) and chosen
/// at run time when the CPU has both. Same accuracy as the single FK (paper_arm_batch_test: within 1e-15 of it on
/// both paths; the fused path differs by rounding only).

#include <cstddef>
#include <vector>

#include "mobmanip/detail/sincos_avx2.hpp"
#include "mobmanip/paper_arm.hpp"

namespace mobmanip {

/// \brief Many configurations of the paper's arm and their tool poses, structure of arrays.
///
/// q[i][k] is joint i+1 (rad) of configuration k; after tool_poses(), p[r][k] is the tool position's
/// coordinate r (m, arm base frame) and R[3 r + c][k] the tool rotation's entry (r, c).
struct PaperArmBatch {
  std::vector<double> q[5];
  std::vector<double> p[3];
  std::vector<double> R[9];

  /// Sets the number of configurations (allocates; the evaluation does not).
  void resize(std::size_t n) {
    for (auto& v : q) v.resize(n);
    for (auto& v : p) v.resize(n);
    for (auto& v : R) v.resize(n);
  }
  std::size_t size() const { return q[0].size(); }
};

namespace detail {

/// Configurations per block of the batched FK.
inline constexpr int kFkBlock = 8;

/// \brief The batched FK of the kFkBlock configurations k0 .. k0 + kFkBlock - 1: joint i of configuration
/// k0 + l at q[i][k0 + l], the pose entries likewise in p and R. Always inlined, so that each caller
/// compiles it for its own target.
[[gnu::always_inline]] inline void tool_pose_block(const PaperArmParameters& P, const double* const (&q)[5],
                                                   double* const (&p)[3], double* const (&R)[9], std::size_t k0) {
  constexpr int B = kFkBlock;
  double x[5 * B], s[5 * B], c[5 * B];
  // row by row (contiguous copies): q1, q2, q2 + q3, q2 + q3 + q4, q5 of the block
  for (int l = 0; l < B; ++l) x[l] = q[0][k0 + static_cast<std::size_t>(l)];
  for (int l = 0; l < B; ++l) x[B + l] = q[1][k0 + static_cast<std::size_t>(l)];
  for (int l = 0; l < B; ++l) x[2 * B + l] = x[B + l] + q[2][k0 + static_cast<std::size_t>(l)];
  for (int l = 0; l < B; ++l) x[3 * B + l] = x[2 * B + l] + q[3][k0 + static_cast<std::size_t>(l)];
  for (int l = 0; l < B; ++l) x[4 * B + l] = q[4][k0 + static_cast<std::size_t>(l)];
  sincos_n<5 * B>(x, s, c);
  // the pose into a local block first (no aliasing with the caller's arrays: the loop vectorises), then out
  double o[12][B];
  for (int l = 0; l < B; ++l) {
    const double c1 = c[l], s1 = s[l], c2 = c[B + l], s2 = s[B + l], c23 = c[2 * B + l], s23 = s[2 * B + l];
    const double c234 = c[3 * B + l], s234 = s[3 * B + l], c5 = c[4 * B + l], s5 = s[4 * B + l];
    // the tool in the arm plane (PaperArm::planar_position), then PaperArm::planar_pose
    const double r = P.l2 * c2 + P.l3 * c23 + P.l4 * c234 - P.l5 * s234;
    const double h = P.l2 * s2 + P.l3 * s23 + P.l4 * s234 + P.l5 * c234;
    o[0][l] = r * c1;
    o[1][l] = r * s1;
    o[2][l] = P.l1 + h;
    const double x4x = c234 * c1, x4y = c234 * s1, x4z = s234;  // x4; y4 = (-s1, c1, 0)
    o[3][l] = c5 * x4x + s5 * -s1;
    o[4][l] = c5 * -s1 - s5 * x4x;
    o[5][l] = -s234 * c1;
    o[6][l] = c5 * x4y + s5 * c1;
    o[7][l] = c5 * c1 - s5 * x4y;
    o[8][l] = -s234 * s1;
    o[9][l] = c5 * x4z;
    o[10][l] = -s5 * x4z;
    o[11][l] = c234;
  }
  for (int i = 0; i < 3; ++i) {
    for (int l = 0; l < B; ++l) p[i][k0 + static_cast<std::size_t>(l)] = o[i][l];
  }
  for (int i = 0; i < 9; ++i) {
    for (int l = 0; l < B; ++l) R[i][k0 + static_cast<std::size_t>(l)] = o[3 + i][l];
  }
}

/// \brief The batched FK over all of `batch` with `block` (tool_pose_block or a SIMD copy of it): whole
/// blocks in place, the last partial block through a padded copy.
template <class Block>
[[gnu::always_inline]] inline void tool_poses_blocks(const PaperArmParameters& P, PaperArmBatch& batch, Block block) {
  constexpr std::size_t B = kFkBlock;
  const std::size_t n = batch.size(), whole = n - n % B;
  const double* const q[5] = {batch.q[0].data(), batch.q[1].data(), batch.q[2].data(), batch.q[3].data(),
                              batch.q[4].data()};
  double* const p[3] = {batch.p[0].data(), batch.p[1].data(), batch.p[2].data()};
  double* const R[9] = {batch.R[0].data(), batch.R[1].data(), batch.R[2].data(), batch.R[3].data(), batch.R[4].data(),
                        batch.R[5].data(), batch.R[6].data(), batch.R[7].data(), batch.R[8].data()};
  for (std::size_t k0 = 0; k0 < whole; k0 += B) block(P, q, p, R, k0);
  if (whole == n) return;
  double tq[5][B] = {}, tp[3][B], tR[9][B];
  for (int i = 0; i < 5; ++i) {
    for (std::size_t k = whole; k < n; ++k) tq[i][k - whole] = q[i][k];
  }
  const double* const tqp[5] = {tq[0], tq[1], tq[2], tq[3], tq[4]};
  double* const tpp[3] = {tp[0], tp[1], tp[2]};
  double* const tRp[9] = {tR[0], tR[1], tR[2], tR[3], tR[4], tR[5], tR[6], tR[7], tR[8]};
  block(P, tqp, tpp, tRp, 0);
  for (std::size_t k = whole; k < n; ++k) {
    for (int i = 0; i < 3; ++i) p[i][k] = tp[i][k - whole];
    for (int i = 0; i < 9; ++i) R[i][k] = tR[i][k - whole];
  }
}

/// The batched FK compiled for the build's target (SSE2 on x86-64).
inline void tool_poses_baseline(const PaperArmParameters& P, PaperArmBatch& batch) {
  tool_poses_blocks(P, batch, tool_pose_block);
}

#ifdef MOBMANIP_HAVE_AVX2_FMA
#define MOBMANIP_FK_AVX2 1
/// \brief The tool poses of the four configurations k .. k + 3 (AVX2, FMA), the same products as
/// tool_pose_block; every |angle| <= 1e5 (small_angles()).
__attribute__((target("avx2,fma"))) inline void tool_pose_lanes_avx2(const PaperArmParameters& P, const __m256d (&x)[5],
                                                                     double* const (&p)[3], double* const (&R)[9],
                                                                     std::size_t k) {
  __m256d s1, c1, s2, c2, s23, c23, s234, c234, s5, c5;
  sincos_avx2(x[0], s1, c1);
  sincos_avx2(x[1], s2, c2);
  sincos_avx2(x[2], s23, c23);
  sincos_avx2(x[3], s234, c234);
  sincos_avx2(x[4], s5, c5);
  const __m256d l2 = _mm256_set1_pd(P.l2), l3 = _mm256_set1_pd(P.l3), l4 = _mm256_set1_pd(P.l4);
  const __m256d l5 = _mm256_set1_pd(P.l5), minus = _mm256_set1_pd(-0.0);
  // the tool in the arm plane (PaperArm::planar_position), then PaperArm::planar_pose
  const __m256d r =
      _mm256_fnmadd_pd(l5, s234, _mm256_fmadd_pd(l4, c234, _mm256_fmadd_pd(l3, c23, _mm256_mul_pd(l2, c2))));
  const __m256d h =
      _mm256_fmadd_pd(l5, c234, _mm256_fmadd_pd(l4, s234, _mm256_fmadd_pd(l3, s23, _mm256_mul_pd(l2, s2))));
  _mm256_storeu_pd(p[0] + k, _mm256_mul_pd(r, c1));
  _mm256_storeu_pd(p[1] + k, _mm256_mul_pd(r, s1));
  _mm256_storeu_pd(p[2] + k, _mm256_add_pd(_mm256_set1_pd(P.l1), h));
  const __m256d x4x = _mm256_mul_pd(c234, c1), x4y = _mm256_mul_pd(c234, s1);  // x4 = (x4x, x4y, s234)
  _mm256_storeu_pd(R[0] + k, _mm256_fnmadd_pd(s5, s1, _mm256_mul_pd(c5, x4x)));
  _mm256_storeu_pd(R[1] + k, _mm256_fnmsub_pd(c5, s1, _mm256_mul_pd(s5, x4x)));
  _mm256_storeu_pd(R[2] + k, _mm256_xor_pd(_mm256_mul_pd(s234, c1), minus));
  _mm256_storeu_pd(R[3] + k, _mm256_fmadd_pd(s5, c1, _mm256_mul_pd(c5, x4y)));
  _mm256_storeu_pd(R[4] + k, _mm256_fnmadd_pd(s5, x4y, _mm256_mul_pd(c5, c1)));
  _mm256_storeu_pd(R[5] + k, _mm256_xor_pd(_mm256_mul_pd(s234, s1), minus));
  _mm256_storeu_pd(R[6] + k, _mm256_mul_pd(c5, s234));
  _mm256_storeu_pd(R[7] + k, _mm256_xor_pd(_mm256_mul_pd(s5, s234), minus));
  _mm256_storeu_pd(R[8] + k, c234);
}

/// \brief tool_pose_block with AVX2 and FMA, four configurations per register; a block with an angle
/// beyond the fast reduction's range goes through tool_pose_block (its libm fallback).
__attribute__((target("avx2,fma"))) inline void tool_pose_block_avx2(const PaperArmParameters& P,
                                                                     const double* const (&q)[5], double* const (&p)[3],
                                                                     double* const (&R)[9], std::size_t k0) {
  constexpr int kLanes = 4, kGroups = kFkBlock / kLanes;
  __m256d x[kGroups][5];
  bool small = true;
  for (int g = 0; g < kGroups; ++g) {
    const std::size_t k = k0 + static_cast<std::size_t>(g * kLanes);
    x[g][0] = _mm256_loadu_pd(q[0] + k);
    x[g][1] = _mm256_loadu_pd(q[1] + k);
    x[g][2] = _mm256_add_pd(x[g][1], _mm256_loadu_pd(q[2] + k));
    x[g][3] = _mm256_add_pd(x[g][2], _mm256_loadu_pd(q[3] + k));
    x[g][4] = _mm256_loadu_pd(q[4] + k);
    for (const __m256d& v : x[g]) small = small && small_angles(v);
  }
  if (!small) {
    tool_pose_block(P, q, p, R, k0);
    return;
  }
  for (int g = 0; g < kGroups; ++g) tool_pose_lanes_avx2(P, x[g], p, R, k0 + static_cast<std::size_t>(g * kLanes));
}

/// The batched FK compiled for AVX2 and FMA (call only when avx2_fma_available()).
__attribute__((target("avx2,fma"))) inline void tool_poses_avx2(const PaperArmParameters& P, PaperArmBatch& batch) {
  tool_poses_blocks(P, batch, tool_pose_block_avx2);
}
#endif

}  // namespace detail

/// \brief Tool poses of every configuration of `batch` (batch.q -> batch.p, batch.R); never allocates.
inline void tool_poses(const PaperArm& arm, PaperArmBatch& batch) {
#ifdef MOBMANIP_FK_AVX2
  if (detail::avx2_fma_available()) {
    detail::tool_poses_avx2(arm.parameters(), batch);
    return;
  }
#endif
  detail::tool_poses_baseline(arm.parameters(), batch);
}

}  // namespace mobmanip
