// Tests of cartesian_line.hpp: the paper's Fig. 12 motion along Y, limits honoured, failures reported.
#include "mobmanip/cartesian_line.hpp"

#include <gtest/gtest.h>

#include "line_test_util.hpp"
#include "mobmanip/paper_arm.hpp"
#include "test_util.hpp"

namespace {

using Eigen::Vector3d;
using mobmanip::CartesianLineOptions;
using mobmanip::CartesianLineStatus;
using mobmanip::PaperArm;
using Q = PaperArm::JointVector;
using mobmanip::test::line_start_configuration;

Q max_velocity() {
  return Q::Constant(1.0);
}

TEST(CartesianLine, Fig12MoveAlongYStaysOnTheLine) {
  const PaperArm arm;
  const Q q0 = line_start_configuration();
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
  const Q q0 = line_start_configuration();
  const auto line = mobmanip::plan_cartesian_line(arm, q0, arm.tool_position(q0) + Vector3d(0, 0.4, 0), max_velocity());
  ASSERT_TRUE(line.ok());
  for (const auto& s : line.samples) EXPECT_LT((s.commanded - s.actual).norm(), 1e-5) << s.time;
}

TEST(CartesianLine, ShortLineStillStartsAndStopsAtRest) {
  // 1.5 mm, shorter than the 2 mm spacing: rest to rest under a takes at least 2 sqrt(L / a)
  const PaperArm arm;
  const Q q0 = line_start_configuration();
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
  const Q q0 = line_start_configuration();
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

// Position of each sample along the line (m from the start), from its commanded point.
std::vector<double> path_positions(const mobmanip::CartesianLine<5>& line, const Vector3d& p0, const Vector3d& goal) {
  const Vector3d u = (goal - p0).normalized();
  std::vector<double> s;
  for (const auto& sample : line.samples) s.push_back((sample.commanded - p0).dot(u));
  return s;
}

// The tool acceleration along the line, from the planned samples alone: the second divided difference of
// the path position s(t) over three neighbouring samples equals s'' somewhere between them, so its
// magnitude is bounded by the acceleration limit on every interval (also for the shorter last one); and
// a motion that starts and ends at rest under that limit has covered at most a t^2 / 2 after t and has at
// most a (T - t)^2 / 2 left before the end T.
void expect_tool_acceleration_within_limit(const mobmanip::CartesianLine<5>& line, const Vector3d& p0,
                                           const Vector3d& goal, double a_max) {
  const std::vector<double> s = path_positions(line, p0, goal);
  const double length = (goal - p0).norm();
  const double T = line.duration;
  ASSERT_GE(s.size(), 3u);
  double peak = 0.0;
  for (std::size_t n = 0; n + 2 < s.size(); ++n) {
    const double t0 = line.samples[n].time, t1 = line.samples[n + 1].time, t2 = line.samples[n + 2].time;
    const double v01 = (s[n + 1] - s[n]) / (t1 - t0), v12 = (s[n + 2] - s[n + 1]) / (t2 - t1);
    const double a = 2.0 * (v12 - v01) / (t2 - t0);
    peak = std::max(peak, std::fabs(a));
    EXPECT_LE(std::fabs(a), a_max * (1 + 1e-6) + 1e-9) << "interval " << n << " at t = " << t1;
  }
  // not vacuous: the profile uses the limit (it accelerates at a_max from rest)
  EXPECT_GT(peak, 0.9 * a_max);
  for (std::size_t n = 0; n < s.size(); ++n) {
    const double t = line.samples[n].time;
    EXPECT_LE(s[n], 0.5 * a_max * t * t * (1 + 1e-9) + 1e-12) << "starting faster than a_max allows, t = " << t;
    EXPECT_LE(length - s[n], 0.5 * a_max * (T - t) * (T - t) * (1 + 1e-9) + 1e-12)
        << "arriving faster than a_max allows, t = " << t;
  }
  // at rest at the end: the last sample is the goal at the duration, with zero joint rates
  EXPECT_NEAR(line.samples.back().time, T, 1e-12);
  EXPECT_LT((line.samples.back().commanded - goal).norm(), 1e-12);
  EXPECT_EQ(line.samples.back().qd, Q::Zero());
}

TEST(CartesianLine, ToolAccelerationWithinTheLimitOnEveryInterval) {
  const PaperArm arm;
  const Q q0 = line_start_configuration();
  const Vector3d p0 = arm.tool_position(q0);
  {  // Fig. 12: 0.4 m along Y, the tool speed cap binds (accelerate, cruise, brake)
    const Vector3d goal = p0 + Vector3d(0, 0.4, 0);
    const CartesianLineOptions o;
    const auto line = mobmanip::plan_cartesian_line(arm, q0, goal, max_velocity(), o);
    ASSERT_TRUE(line.ok());
    expect_tool_acceleration_within_limit(line, p0, goal, o.max_tool_acceleration);
  }
  {  // tight joint speed limits that change along the line: the profile also brakes before slow stretches
    const Vector3d goal = p0 + Vector3d(0.1, 0.3, -0.1);
    CartesianLineOptions o;
    o.max_tool_speed = 0.2;
    o.max_tool_acceleration = 0.5;
    const auto line = mobmanip::plan_cartesian_line(arm, q0, goal, Q(0.5, 0.4, 0.6, 0.8, 1.0), o);
    ASSERT_TRUE(line.ok());
    expect_tool_acceleration_within_limit(line, p0, goal, o.max_tool_acceleration);
  }
}

// qd is the joint velocity over the next interval: the forward difference of q over time, zero at the end
// (the arm stops there), and within the joint speed limits.
TEST(CartesianLine, JointRatesAreTheFiniteDifferencesOfTheJoints) {
  const PaperArm arm;
  const Q q0 = line_start_configuration();
  const Q vmax(0.5, 0.4, 0.6, 0.8, 1.0);
  CartesianLineOptions o;
  o.dt = 0.013;  // not a divisor of the duration: the last interval is shorter
  const auto line = mobmanip::plan_cartesian_line(arm, q0, arm.tool_position(q0) + Vector3d(0.1, 0.3, -0.1), vmax, o);
  ASSERT_TRUE(line.ok());
  ASSERT_GE(line.samples.size(), 3u);
  double peak = 0.0;
  for (std::size_t n = 0; n + 1 < line.samples.size(); ++n) {
    const auto& a = line.samples[n];
    const auto& b = line.samples[n + 1];
    const Q fd = (b.q - a.q) / (b.time - a.time);
    EXPECT_LE((a.qd - fd).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + fd.cwiseAbs().maxCoeff())) << "sample " << n;
    for (int i = 0; i < 5; ++i) EXPECT_LE(std::fabs(a.qd[i]), vmax[i] * (1 + 1e-9)) << "joint " << i;
    peak = std::max(peak, a.qd.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(peak, 0.1);  // the joints do move
  EXPECT_EQ(line.samples.back().qd, Q::Zero());
}

// The branch jumps: a line passing 3 cm from the base axis turns the base joint by ds / 3 cm per 2 mm
// sample there. The tool's azimuth is q1 (the arm plane; docs/kinematics.md), so the first sample whose
// base-joint step exceeds max_joint_jump follows from the geometry alone; the other joints move far less.
TEST(CartesianLine, BranchJumpNearTheBaseAxisIsReported) {
  const PaperArm arm;
  Q q0;
  q0 << 0.0, 1.9, -1.2, -0.6, 0.0;  // raised and bent: the tool 18 cm in front of the base axis
  const Vector3d p0 = arm.tool_position(q0);
  ASSERT_GT(p0.x(), 0.0);
  const double x0 = 0.03;  // the line x = x0 from y = -0.18 to y = +0.18, at the height of q0's tool
  Q q_start = q0;
  const double r = p0.x();
  ASSERT_GT(r, x0);
  q_start[0] = -std::acos(x0 / r);  // the same folded arm turned so that its tool is at (x0, -sqrt(r^2 - x0^2))
  const Vector3d start = arm.tool_position(q_start);
  ASSERT_NEAR(start.x(), x0, 1e-12);
  ASSERT_NEAR(std::atan2(start.y(), start.x()), q_start[0], 1e-12);
  const Vector3d goal(x0, -start.y(), start.z());
  CartesianLineOptions o;
  const double length = (goal - start).norm();
  const int intervals = static_cast<int>(std::ceil(length / o.spacing));
  o.max_joint_jump = 0.03;
  // predicted: the first sample k whose azimuth step exceeds the limit
  double margin = HUGE_VAL;
  const int first = mobmanip::test::first_azimuth_step_over(start, goal, intervals, o.max_joint_jump, margin);
  ASSERT_GT(first, 1);
  ASSERT_GT(margin, 1e-4);  // no sample sits on the threshold
  const auto jump = mobmanip::plan_cartesian_line(arm, q_start, goal, max_velocity(), o);
  EXPECT_EQ(jump.status, CartesianLineStatus::JointJump) << to_string(jump.status);
  EXPECT_STREQ(to_string(jump.status), "joint_jump");
  EXPECT_DOUBLE_EQ(jump.failed_at, (first - 1.0) / intervals);
  EXPECT_TRUE(jump.samples.empty());
  // with the default limit the same line plans, and its base joint turns by 2 acos(x0 / r) in all
  const auto ok = mobmanip::plan_cartesian_line(arm, q_start, goal, max_velocity());
  ASSERT_EQ(ok.status, CartesianLineStatus::Ok) << to_string(ok.status);
  EXPECT_NEAR(ok.samples.back().q[0] - q_start[0], 2.0 * std::asin(-start.y() / r), 1e-6);
}

TEST(CartesianLine, KeepsTheToolAxisWithPositionAxisTask) {
  const PaperArm arm;
  const Q q0 = line_start_configuration();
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
  const Q q0 = line_start_configuration();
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
  const Q q0 = line_start_configuration();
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
