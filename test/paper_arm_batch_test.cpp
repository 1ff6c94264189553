// Tests of paper_arm_batch.hpp: the batched FK against the single FK (PaperArm::tool_pose), on every code
// path the machine can run, for batch sizes that are and are not multiples of the block.
#include "mobmanip/paper_arm_batch.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace {

using mobmanip::PaperArm;
using mobmanip::PaperArmBatch;

PaperArmBatch random_batch(const PaperArm& arm, std::size_t n, std::uint64_t seed) {
  PaperArmBatch b;
  b.resize(n);
  mobmanip::detail::SplitMix64 rng(seed);
  for (std::size_t k = 0; k < n; ++k) {
    const auto q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    for (int i = 0; i < 5; ++i) b.q[i][k] = q[i];
  }
  return b;
}

// the largest difference of any position (m) or rotation entry from the single FK
double worst_difference(const PaperArm& arm, const PaperArmBatch& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    PaperArm::JointVector q;
    for (int i = 0; i < 5; ++i) q[i] = b.q[i][k];
    const mobmanip::Frame f = arm.tool_pose(q);
    for (int r = 0; r < 3; ++r) {
      worst = std::max(worst, std::fabs(b.p[r][k] - f.translation[r]));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(b.R[3 * r + c][k] - f.rotation(r, c)));
    }
  }
  return worst;
}

TEST(PaperArmBatch, AgreesWithTheSingleFkOnEveryPath) {
  const PaperArm arm;
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{1001}}) {
    PaperArmBatch b = random_batch(arm, n, 50 + n);
    mobmanip::tool_poses(arm, b);
    EXPECT_LT(worst_difference(arm, b), 1e-15) << n;
    PaperArmBatch base = random_batch(arm, n, 50 + n);
    mobmanip::detail::tool_poses_baseline(arm.parameters(), base);
    EXPECT_LT(worst_difference(arm, base), 1e-15) << n;
#ifdef MOBMANIP_FK_AVX2
    if (mobmanip::detail::avx2_available()) {
      PaperArmBatch wide = random_batch(arm, n, 50 + n);
      mobmanip::detail::tool_poses_avx2(arm.parameters(), wide);
      EXPECT_LT(worst_difference(arm, wide), 1e-15) << n;
    }
#endif
  }
}

TEST(PaperArmBatch, HandComputedStretchedArm) {
  // q = 0: the arm stretched along x at the shoulder height, tool axis up (z5 = (0, 0, 1) rotated: -s234 = 0)
  const PaperArm arm;
  PaperArmBatch b;
  b.resize(3);
  for (auto& v : b.q) v.assign(3, 0.0);
  b.q[0][1] = M_PI / 2;  // the second one turned to +y
  mobmanip::tool_poses(arm, b);
  const auto& p = arm.parameters();
  EXPECT_NEAR(b.p[0][0], p.l2 + p.l3 + p.l4, 1e-15);
  EXPECT_NEAR(b.p[2][0], p.l1 + p.l5, 1e-15);
  EXPECT_NEAR(b.p[1][1], p.l2 + p.l3 + p.l4, 1e-15);
  EXPECT_NEAR(b.p[0][1], 0.0, 1e-15);
  EXPECT_NEAR(b.R[8][2], 1.0, 1e-15);  // tool z axis vertical
}

}  // namespace
