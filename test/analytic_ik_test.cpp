// Tests of analytic_ik.hpp: FK -> closed-form IK -> FK round trips, branch coverage, limits, agreement with
// the iterative solver.
#include "mobmanip/analytic_ik.hpp"

#include <gtest/gtest.h>

#include "mobmanip/ik.hpp"
#include "test_util.hpp"

namespace {

using Eigen::Vector3d;
using mobmanip::AnalyticIkStatus;
using mobmanip::Frame;
using mobmanip::PaperArm;
using Q = PaperArm::JointVector;

// The pitch of the tool axis as solve_position_pitch defines it, measured from a pose.
double pitch_of(const Frame& f) {
  const Vector3d u = Vector3d(f.translation.x(), f.translation.y(), 0).normalized();
  const Vector3d a = f.rotation.col(2);
  return std::atan2(a.z(), a.dot(u));
}

// The roll argument that reproduces q's tool frame: q5 on the front shoulder (the arm plane faces the
// tool point), q5 - pi on the back one.
double front_roll_of(const Q& q, const Frame& f) {
  const double r = f.translation.x() * std::cos(q[0]) + f.translation.y() * std::sin(q[0]);
  return r >= 0.0 ? q[4] : q[4] - M_PI;
}

bool contains(const mobmanip::AnalyticIkSolutions& s, const Q& q, double tol) {
  for (int i = 0; i < s.count; ++i) {
    if ((s.q[static_cast<std::size_t>(i)] - q).cwiseAbs().maxCoeff() < tol) return true;
  }
  return false;
}

TEST(AnalyticIk, PositionPitchRoundTripRecoversTheConfigurationAndCoversAllBranches) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(31);
  std::array<int, 4> branch_hits{};
  int total_solutions = 0;
  for (int k = 0; k < 20000; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const Frame f = arm.tool_pose(q);
    const auto s = mobmanip::solve_position_pitch(arm, f.translation, pitch_of(f), front_roll_of(q, f));
    ASSERT_EQ(s.status, AnalyticIkStatus::Ok) << q.transpose();
    EXPECT_TRUE(contains(s, q, 1e-7)) << q.transpose();
    for (int i = 0; i < s.count; ++i) {
      const Q& qi = s.q[static_cast<std::size_t>(i)];
      const Frame fi = arm.tool_pose(qi);
      EXPECT_LT((fi.translation - f.translation).norm(), 1e-10);
      EXPECT_NEAR(pitch_of(fi), pitch_of(f), 1e-9);
      EXPECT_TRUE(arm.within_limits(qi));
      const auto& b = s.branch[static_cast<std::size_t>(i)];
      ++branch_hits[static_cast<std::size_t>(2 * b.shoulder_back + b.elbow_up)];
    }
    total_solutions += s.count;
  }
  for (int b = 0; b < 4; ++b) EXPECT_GT(branch_hits[static_cast<std::size_t>(b)], 1000) << "branch " << b;
  EXPECT_GT(total_solutions, 20000);
}

TEST(AnalyticIk, PoseRoundTripMatchesTheFullOrientation) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(32);
  for (int k = 0; k < 20000; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const Frame f = arm.tool_pose(q);
    const auto s = mobmanip::solve_pose(arm, f);
    ASSERT_EQ(s.status, AnalyticIkStatus::Ok) << q.transpose();
    EXPECT_TRUE(contains(s, q, 1e-7)) << q.transpose();
    for (int i = 0; i < s.count; ++i) {
      const Frame fi = arm.tool_pose(s.q[static_cast<std::size_t>(i)]);
      EXPECT_LT((fi.translation - f.translation).norm(), 1e-10);
      EXPECT_LT((fi.rotation - f.rotation).norm(), 1e-9);
    }
  }
}

TEST(AnalyticIk, HandComputedStretchedArmHasOneElbow) {
  const PaperArm arm;
  const auto& p = arm.parameters();
  // q = 0: tool at (l2 + l3 + l4, 0, l1 + l5), axis up (pitch 90 deg); the front branch is the stretched arm
  const auto s = mobmanip::solve_position_pitch(arm, Vector3d(p.l2 + p.l3 + p.l4, 0, p.l1 + p.l5), M_PI / 2);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(contains(s, Q::Zero(), 1e-6));
  // just beyond the stretched length the front branch has no solution
  const auto far = mobmanip::solve_position_pitch(arm, Vector3d(p.l2 + p.l3 + p.l4 + 1e-3, 0, p.l1 + p.l5), M_PI / 2);
  for (int i = 0; i < far.count; ++i) EXPECT_TRUE(far.branch[static_cast<std::size_t>(i)].shoulder_back);
}

TEST(AnalyticIk, UnreachableOutOfLimitsAndInvalid) {
  const PaperArm arm;
  EXPECT_EQ(mobmanip::solve_position_pitch(arm, Vector3d(2.0, 0, 0.3), 0.0).status, AnalyticIkStatus::Unreachable);
  EXPECT_EQ(mobmanip::solve_position_pitch(arm, Vector3d(NAN, 0, 0.3), 0.0).status, AnalyticIkStatus::InvalidInput);
  EXPECT_EQ(mobmanip::solve_position_pitch(arm, Vector3d(0.5, 0, 0.3), INFINITY).status,
            AnalyticIkStatus::InvalidInput);
  // limits so narrow that the reachable point needs joints outside them
  mobmanip::PaperArmParameters narrow;
  narrow.lower = {{-0.1, -0.1, -0.1, -0.1, -0.1}};
  narrow.upper = {{0.1, 0.1, 0.1, 0.1, 0.1}};
  const PaperArm stiff(narrow);
  Q q;
  q << 0.0, 0.8, -1.2, 0.3, 0.0;
  const Frame f = PaperArm().tool_pose(q);
  const auto s = mobmanip::solve_position_pitch(stiff, f.translation, pitch_of(f));
  EXPECT_EQ(s.status, AnalyticIkStatus::OutOfLimits);
  EXPECT_EQ(s.count, 0);
  EXPECT_GT(s.geometric_count, 0);
  // a pose whose tool axis leaves the arm plane is not reachable by a 5-DOF arm
  Frame bad = PaperArm().tool_pose(q);
  bad.rotation = Eigen::AngleAxisd(0.3, Vector3d::UnitX()).toRotationMatrix() * bad.rotation;
  EXPECT_EQ(mobmanip::solve_pose(arm, bad).status, AnalyticIkStatus::Unreachable);
}

TEST(AnalyticIk, TargetOnTheBaseAxisUsesTheAzimuthHint) {
  const PaperArm arm;
  Q q;
  q << 0.7, 1.2, 0.9, -0.6, 0.0;  // reaches over to a point near the base axis
  const Frame f0 = arm.tool_pose(q);
  // move the target onto the axis and ask for a vertical tool axis: q1 is free, the hint picks it
  const Vector3d on_axis(0, 0, 0.5);
  const auto s = mobmanip::solve_position_pitch(arm, on_axis, -M_PI / 2, 0.0, 0.7);
  ASSERT_TRUE(s.ok()) << to_string(s.status);
  for (int i = 0; i < s.count; ++i) {
    const Q& qi = s.q[static_cast<std::size_t>(i)];
    EXPECT_LT((arm.tool_position(qi) - on_axis).norm(), 1e-10);
    // q1 is the hint (front shoulder) or the hint + pi, wrapped (back shoulder)
    const double d = mobmanip::detail::wrap_angle(qi[0] - 0.7);
    EXPECT_TRUE(std::fabs(d) < 1e-12 || std::fabs(std::fabs(d) - M_PI) < 1e-12) << qi[0];
  }
  (void)f0;
}

TEST(AnalyticIk, EverySolutionReachesTheSameToolFrame) {
  // front and back shoulders differ in q5 by pi, so that the roll means the same tool frame on both
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(34);
  for (int k = 0; k < 5000; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const Frame f = arm.tool_pose(q);
    const auto s = mobmanip::solve_position_pitch(arm, f.translation, pitch_of(f), front_roll_of(q, f));
    EXPECT_GE(s.count, 1);
    for (int i = 0; i < s.count; ++i) {
      EXPECT_LT((arm.tool_pose(s.q[static_cast<std::size_t>(i)]).rotation - f.rotation).norm(), 1e-9);
    }
  }
}

TEST(AnalyticIk, AgreesWithTheIterativeSolver) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(33);
  mobmanip::IkOptions o;
  o.task = mobmanip::IkTask::PositionAxis;
  o.tolerance = 1e-10;
  for (int k = 0; k < 2000; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const Frame f = arm.tool_pose(q);
    const auto it = mobmanip::solve_ik(arm, f, Q::Zero(), o);
    ASSERT_TRUE(it.ok()) << q.transpose();
    // the iterative answer is one of the closed-form branches on q1..q4 (q5 is free in this task)
    // (a roll of pi/2 keeps q5 within the limits on both shoulders: pi/2 and -pi/2)
    const auto s = mobmanip::solve_position_pitch(arm, f.translation, pitch_of(f), M_PI / 2);
    bool found = false;
    for (int i = 0; i < s.count; ++i) {
      found = found || (s.q[static_cast<std::size_t>(i)].head<4>() - it.q.head<4>()).cwiseAbs().maxCoeff() < 1e-6;
    }
    EXPECT_TRUE(found) << it.q.transpose();
  }
}

}  // namespace
