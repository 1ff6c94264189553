// Tests of paper_arm_batch.hpp: the batched FK against the single FK (PaperArm::tool_pose), on every code
// path the machine can run, for batch sizes that are and are not multiples of the block.
#include "mobmanip/paper_arm_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

PaperArm::JointVector joints(const PaperArmBatch& b, std::size_t k) {
  PaperArm::JointVector q;
  for (int i = 0; i < 5; ++i) q[i] = b.q[i][k];
  return q;
}

// the largest difference of any position (m) or rotation entry of configuration k from the single FK
double difference(const PaperArm& arm, const PaperArmBatch& b, std::size_t k) {
  const mobmanip::Frame f = arm.tool_pose(joints(b, k));
  double worst = 0.0;
  for (int r = 0; r < 3; ++r) {
    worst = std::max(worst, std::fabs(b.p[r][k] - f.translation[r]));
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(b.R[3 * r + c][k] - f.rotation(r, c)));
  }
  return worst;
}

double worst_difference(const PaperArm& arm, const PaperArmBatch& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) worst = std::max(worst, difference(arm, b, k));
  return worst;
}

/// Calls check(evaluated batch, path name) with `input` evaluated by tool_poses and by each code path the
/// machine can run.
template <class Check>
void on_every_path(const PaperArm& arm, const PaperArmBatch& input, Check&& check) {
  PaperArmBatch b = input;
  mobmanip::tool_poses(arm, b);
  check(b, "dispatch");
  b = input;
  mobmanip::detail::tool_poses_baseline(arm.parameters(), b);
  check(b, "baseline");
#ifdef MOBMANIP_FK_AVX2
  if (mobmanip::detail::avx2_fma_available()) {
    b = input;
    mobmanip::detail::tool_poses_avx2(arm.parameters(), b);
    check(b, "avx2");
  }
#endif
}

TEST(PaperArmBatch, AgreesWithTheSingleFkOnEveryPath) {
  const PaperArm arm;
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{1001}}) {
    on_every_path(arm, random_batch(arm, n, 50 + n), [&](const PaperArmBatch& b, const char* path) {
      EXPECT_LT(worst_difference(arm, b), 1e-15) << n << " " << path;
    });
  }
}

TEST(PaperArmBatch, AnglesBeyondTheFastReductionAgreeWithTheSingleFk) {
  // a block with a joint at 1e6 rad goes through libm's sin / cos (as the single FK of that configuration
  // does); the bound itself, 1e5 rad, still takes the fast reduction
  const PaperArm arm;
  PaperArmBatch in = random_batch(arm, 24, 77);
  in.q[3][9] = 1e6;
  in.q[0][20] = -1e5;
  on_every_path(arm, in,
                [&](const PaperArmBatch& b, const char* path) { EXPECT_LT(worst_difference(arm, b), 1e-15) << path; });
}

TEST(PaperArmBatch, NanJointSpoilsOnlyWhatItEnters) {
  // a NaN roll (q5) makes the tool x and y axes of its configuration NaN; its position and tool axis (R
  // column 2) do not depend on q5, and the other configurations of the block are unaffected
  const PaperArm arm;
  PaperArmBatch in = random_batch(arm, 16, 78);
  in.q[4][3] = std::numeric_limits<double>::quiet_NaN();
  PaperArm::JointVector q = joints(in, 3);
  q[4] = 0.0;
  const mobmanip::Frame f = arm.tool_pose(q);
  on_every_path(arm, in, [&](const PaperArmBatch& b, const char* path) {
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(b.p[r][3], f.translation[r], 1e-15) << path;
      EXPECT_NEAR(b.R[3 * r + 2][3], f.rotation(r, 2), 1e-15) << path;
      EXPECT_TRUE(std::isnan(b.R[3 * r][3]) && std::isnan(b.R[3 * r + 1][3])) << path;
    }
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (k != 3) {
        EXPECT_LT(difference(arm, b, k), 1e-15) << k << " " << path;
      }
    }
  });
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
