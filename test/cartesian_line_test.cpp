// Tests of cartesian_line.hpp: the paper's Fig. 12 motion along Y, limits honoured, failures reported.
#include "mobmanip/cartesian_line.hpp"

#include <gtest/gtest.h>

#include "mobmanip/paper_arm.hpp"

namespace {

using Eigen::Vector3d;
using mobmanip::CartesianLineOptions;
using mobmanip::CartesianLineStatus;
using mobmanip::PaperArm;
using Q = PaperArm::JointVector;

Q start_configuration() {
  Q q;
  q << -0.5, 0.6, -1.2, 0.3, 0.0;  // tool in front of the arm, elbow bent
  return q;
}

Q max_velocity() {
  return Q::Constant(1.0);
}

TEST(CartesianLine, Fig12MoveAlongYStaysOnTheLine) {
  const PaperArm arm;
  const Q q0 = start_configuration();
  const Vector3d p0 = arm.tool_position(q0);
  const Vector3d goal = p0 + Vector3d(0, 0.4, 0);
  const auto line = mobmanip::plan_cartesian_line(arm, q0, goal, max_velocity());
  ASSERT_EQ(line.status, CartesianLineStatus::Ok) << to_string(line.status);
  // kinematic straight line: interpolation between 2 mm samples keeps the tool within 10 um of it
  EXPECT_LT(line.max_deviation, 1e-5);
  // independent check of the reported deviation on every sample
  for (const auto& s : line.samples) {
    EXPECT_LE(mobmanip::distance_to_segment(arm.tool_position(s.q), p0, goal), line.max_deviation + 1e-15);
    EXPECT_TRUE(arm.within_limits(s.q, 1e-12));
  }
  EXPECT_LT((line.samples.front().actual - p0).norm(), 1e-12);
  EXPECT_LT((line.samples.back().actual - goal).norm(), 1e-8);
  EXPECT_EQ(line.failed_at, 1.0);
}

TEST(CartesianLine, CommandedPointMatchesTheJointsAtEverySample) {
  const PaperArm arm;
  const Q q0 = start_configuration();
  const auto line = mobmanip::plan_cartesian_line(arm, q0, arm.tool_position(q0) + Vector3d(0, 0.4, 0), max_velocity());
  ASSERT_TRUE(line.ok());
  for (const auto& s : line.samples) EXPECT_LT((s.commanded - s.actual).norm(), 1e-5) << s.time;
}

TEST(CartesianLine, ShortLineStillStartsAndStopsAtRest) {
  // 1.5 mm, shorter than the 2 mm spacing: rest to rest under a takes at least 2 sqrt(L / a)
  const PaperArm arm;
  const Q q0 = start_configuration();
  const double L = 0.0015;
  CartesianLineOptions o;
  const auto line =
      mobmanip::plan_cartesian_line(arm, q0, arm.tool_position(q0) + Vector3d(0, L, 0), max_velocity(), o);
  ASSERT_TRUE(line.ok());
  EXPECT_GE(line.duration, 2.0 * std::sqrt(L / o.max_tool_acceleration) * (1 - 1e-9));
  EXPECT_EQ((line.samples.front().q - q0).norm(), 0.0);
  EXPECT_GE(line.samples.size(), 3u);
}

TEST(CartesianLine, RespectsJointVelocityAndToolSpeedLimits) {
  const PaperArm arm;
  const Q q0 = start_configuration();
  const Vector3d goal = arm.tool_position(q0) + Vector3d(0.1, 0.3, -0.1);
  CartesianLineOptions o;
  o.max_tool_speed = 0.2;
  const Q vmax(0.5, 0.4, 0.6, 0.8, 1.0);
  const auto line = mobmanip::plan_cartesian_line(arm, q0, goal, vmax, o);
  ASSERT_TRUE(line.ok());
  double peak_speed = 0.0;
  for (std::size_t n = 0; n + 1 < line.samples.size(); ++n) {
    const auto& a = line.samples[n];
    const auto& b = line.samples[n + 1];
    const double h = b.time - a.time;
    ASSERT_GT(h, 0.0);
    for (int i = 0; i < 5; ++i) EXPECT_LE(std::fabs(b.q[i] - a.q[i]) / h, vmax[i] * (1 + 1e-9)) << "joint " << i;
    peak_speed = std::max(peak_speed, (b.commanded - a.commanded).norm() / h);
  }
  EXPECT_LE(peak_speed, o.max_tool_speed * (1 + 1e-9));
  // starts and stops at rest: the first and last intervals are slow (acceleration-limited)
  const auto& s0 = line.samples[0];
  const auto& s1 = line.samples[1];
  EXPECT_LT((s1.commanded - s0.commanded).norm() / (s1.time - s0.time), 0.5 * peak_speed);
  // duration is at least the length over the speed cap
  EXPECT_GE(line.duration, (goal - s0.commanded).norm() / o.max_tool_speed);
}

TEST(CartesianLine, KeepsTheToolAxisWithPositionAxisTask) {
  const PaperArm arm;
  const Q q0 = start_configuration();
  const mobmanip::Frame f0 = arm.tool_pose(q0);
  CartesianLineOptions o;
  o.task = mobmanip::IkTask::PositionAxis;
  // along the radial direction, where a fixed tool axis is reachable
  const Vector3d radial = Vector3d(f0.translation.x(), f0.translation.y(), 0).normalized();
  const auto line = mobmanip::plan_cartesian_line(arm, q0, f0.translation + 0.1 * radial, max_velocity(), o);
  ASSERT_TRUE(line.ok()) << to_string(line.status);
  for (const auto& s : line.samples) {
    EXPECT_GT(arm.tool_pose(s.q).rotation.col(2).dot(f0.rotation.col(2)), 1 - 1e-8);
  }
}

TEST(CartesianLine, UnreachableGoalStopsWhereTheWorkspaceEnds) {
  const PaperArm arm;
  const Q q0 = start_configuration();
  const Vector3d p0 = arm.tool_position(q0);
  const Vector3d goal = p0 + Vector3d(0, 3.0, 0);  // far outside the 1 m reach
  const auto line = mobmanip::plan_cartesian_line(arm, q0, goal, max_velocity());
  EXPECT_EQ(line.status, CartesianLineStatus::IkFailed);
  EXPECT_GT(line.failed_at, 0.0);
  EXPECT_LT(line.failed_at, 0.5);
  // the reach sphere about the shoulder bounds where it can have stopped
  const Vector3d last = p0 + line.failed_at * (goal - p0);
  EXPECT_LE((last - arm.reach_centre()).norm(), arm.reach_bound() + 0.01);
}

TEST(CartesianLine, InvalidInputs) {
  const PaperArm arm;
  const Q q0 = start_configuration();
  const Vector3d goal = arm.tool_position(q0) + Vector3d(0, 0.1, 0);
  EXPECT_EQ(mobmanip::plan_cartesian_line(arm, q0, Vector3d(NAN, 0, 0), max_velocity()).status,
            CartesianLineStatus::InvalidInput);
  Q bad = q0;
  bad[1] = 3.0;  // outside the +-2.6 limits
  EXPECT_EQ(mobmanip::plan_cartesian_line(arm, bad, goal, max_velocity()).status, CartesianLineStatus::InvalidInput);
  EXPECT_EQ(mobmanip::plan_cartesian_line(arm, q0, goal, Q::Zero()).status, CartesianLineStatus::InvalidInput);
  CartesianLineOptions o;
  o.dt = 0;
  EXPECT_EQ(mobmanip::plan_cartesian_line(arm, q0, goal, max_velocity(), o).status, CartesianLineStatus::InvalidInput);
  o = CartesianLineOptions{};
  o.spacing = 1e-12;  // would be 1e11 samples
  const auto tiny = mobmanip::plan_cartesian_line(arm, q0, goal, max_velocity(), o);
  EXPECT_EQ(tiny.status, CartesianLineStatus::InvalidInput);
  EXPECT_EQ(tiny.failed_at, 0.0);
}

}  // namespace
