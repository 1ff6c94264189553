#pragma once
/// \file
/// \brief Forward kinematics of the paper's arm over many configurations at once (structure of arrays, SIMD).
///
/// The same closed form as PaperArm::tool_pose, evaluated for blocks of 8 configurations: the 40 angles of a
/// block (q1, q2, q2+q3, q2+q3+q4, q5 of each) go through one detail::sincos_n, then the pose products run
/// over the block's lanes. Laid out as structure of arrays, every loop vectorises; on x86-64 with GCC or
/// Clang a second copy of the kernel is compiled for AVX2 and chosen at run time when the CPU has it (four
/// lanes instead of two). Same accuracy as the single FK (batch_test: within 1e-15 of it).

#include <cstddef>
#include <vector>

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

/// The batched FK over all of `batch`: whole blocks in place, the last partial block through a padded copy.
[[gnu::always_inline]] inline void tool_poses_blocks(const PaperArmParameters& P, PaperArmBatch& batch) {
  constexpr std::size_t B = kFkBlock;
  const std::size_t n = batch.size(), whole = n - n % B;
  const double* const q[5] = {batch.q[0].data(), batch.q[1].data(), batch.q[2].data(), batch.q[3].data(),
                              batch.q[4].data()};
  double* const p[3] = {batch.p[0].data(), batch.p[1].data(), batch.p[2].data()};
  double* const R[9] = {batch.R[0].data(), batch.R[1].data(), batch.R[2].data(), batch.R[3].data(), batch.R[4].data(),
                        batch.R[5].data(), batch.R[6].data(), batch.R[7].data(), batch.R[8].data()};
  for (std::size_t k0 = 0; k0 < whole; k0 += B) tool_pose_block(P, q, p, R, k0);
  if (whole == n) return;
  double tq[5][B] = {}, tp[3][B], tR[9][B];
  for (int i = 0; i < 5; ++i) {
    for (std::size_t k = whole; k < n; ++k) tq[i][k - whole] = q[i][k];
  }
  const double* const tqp[5] = {tq[0], tq[1], tq[2], tq[3], tq[4]};
  double* const tpp[3] = {tp[0], tp[1], tp[2]};
  double* const tRp[9] = {tR[0], tR[1], tR[2], tR[3], tR[4], tR[5], tR[6], tR[7], tR[8]};
  tool_pose_block(P, tqp, tpp, tRp, 0);
  for (std::size_t k = whole; k < n; ++k) {
    for (int i = 0; i < 3; ++i) p[i][k] = tp[i][k - whole];
    for (int i = 0; i < 9; ++i) R[i][k] = tR[i][k - whole];
  }
}

/// The batched FK compiled for the build's target (SSE2 on x86-64).
inline void tool_poses_baseline(const PaperArmParameters& P, PaperArmBatch& batch) {
  tool_poses_blocks(P, batch);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MOBMANIP_FK_AVX2 1
/// The batched FK compiled for AVX2 (call only when avx2_available()).
__attribute__((target("avx2"))) inline void tool_poses_avx2(const PaperArmParameters& P, PaperArmBatch& batch) {
  tool_poses_blocks(P, batch);
}
/// True when the CPU executes AVX2 (checked once).
inline bool avx2_available() {
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
}
#endif

}  // namespace detail

/// \brief Tool poses of every configuration of `batch` (batch.q -> batch.p, batch.R); never allocates.
inline void tool_poses(const PaperArm& arm, PaperArmBatch& batch) {
#ifdef MOBMANIP_FK_AVX2
  if (detail::avx2_available()) {
    detail::tool_poses_avx2(arm.parameters(), batch);
    return;
  }
#endif
  detail::tool_poses_baseline(arm.parameters(), batch);
}

}  // namespace mobmanip
