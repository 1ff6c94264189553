// Tests of seeded_ik.hpp: every task converges on reachable targets (checked by FK), the answer is a
// closed-form solution for a pose, and the statuses of bad targets are those of solve_ik.
#include "mobmanip/seeded_ik.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.hpp"

namespace {

using mobmanip::Frame;
using mobmanip::IkStatus;
using mobmanip::IkTask;
using mobmanip::PaperArm;
using Q = PaperArm::JointVector;

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return mobmanip::rotation_log(a * b.transpose()).norm();
}

TEST(SeededIk, EveryTaskReachesRandomReachableTargets) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(41);
  for (IkTask task : {IkTask::Position, IkTask::PositionAxis, IkTask::Pose}) {
    mobmanip::IkOptions o;
    o.task = task;
    o.tolerance = 1e-9;
    for (int k = 0; k < 2000; ++k) {
      const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
      const Frame f = arm.tool_pose(q);
      const Q q0 = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
      const auto r = mobmanip::solve_ik_seeded(arm, f, q0, o);
      ASSERT_TRUE(r.ok()) << to_string(r.status) << " task " << static_cast<int>(task) << " q " << q.transpose();
      EXPECT_TRUE(arm.within_limits(r.q));
      const Frame fr = arm.tool_pose(r.q);
      EXPECT_LT((fr.translation - f.translation).norm(), 1e-9 * (1 + 1e-6));
      if (task == IkTask::Pose) {
        EXPECT_LT(angle_between(fr.rotation, f.rotation), 1e-9 * (1 + 1e-6));
      }
      if (task == IkTask::PositionAxis) {  // the chord of an angle below 1e-9 rad
        EXPECT_LT((fr.rotation.col(2) - f.rotation.col(2)).norm(), 1e-9 * (1 + 1e-6));
      }
    }
  }
}

// For a reachable pose the closed form is exact, so the seeded answer is one of its solutions, found in
// the first attempt.
TEST(SeededIk, PoseAnswerIsTheClosedFormSolutionNearestTheSeed) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(42);
  for (int k = 0; k < 500; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const Frame f = arm.tool_pose(q);
    const auto r = mobmanip::solve_ik_seeded(arm, f, q);  // seeded at the configuration itself
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.attempts, 1);
    EXPECT_LT((r.q - q).cwiseAbs().maxCoeff(), 1e-7) << q.transpose();
  }
}

TEST(SeededIk, BadTargetsGetTheStatusesOfSolveIk) {
  const PaperArm arm;
  const Q q0 = Q::Zero();
  mobmanip::IkOptions o;
  o.task = IkTask::Position;
  // beyond the reach sphere: unreachable, as the general solver says
  const Frame far = mobmanip::position_target(Eigen::Vector3d(2.0, 0.0, 0.15));
  EXPECT_EQ(mobmanip::solve_ik_seeded(arm, far, q0, o).status, IkStatus::Unreachable);
  EXPECT_EQ(mobmanip::solve_ik(arm, far, q0, o).status, IkStatus::Unreachable);
  // NaN in the target or the seed
  const Frame nan_target = mobmanip::position_target(Eigen::Vector3d(std::nan(""), 0.0, 0.3));
  EXPECT_EQ(mobmanip::solve_ik_seeded(arm, nan_target, q0, o).status, IkStatus::InvalidInput);
  Q bad = q0;
  bad[2] = std::nan("");
  EXPECT_EQ(mobmanip::solve_ik_seeded(arm, arm.tool_pose(Q::Constant(0.3)), bad, o).status, IkStatus::InvalidInput);
  // a pose the 5-DOF arm cannot take (tool axis out of the arm plane): the fallback's answer, not converged
  Frame twisted = arm.tool_pose(Q::Constant(0.3));
  twisted.rotation = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix() * twisted.rotation;
  o.task = IkTask::Pose;
  o.max_attempts = 5;
  const auto r = mobmanip::solve_ik_seeded(arm, twisted, q0, o);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status, mobmanip::solve_ik(arm, twisted, q0, o).status);
}

}  // namespace
