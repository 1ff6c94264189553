// Tests of analytic_ik.hpp: FK -> closed-form IK -> FK round trips, branch coverage, limits, agreement with
// the iterative solver.
#include "mobmanip/analytic_ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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
  // front and back shoulders differ in q5 by pi, so that the roll means the same tool frame on both; where
  // the q5 limits cannot give that roll, the solution is marked roll_flipped and its frame is turned half
  // a turn about the tool axis (the same axis)
  const PaperArm arm;
  const Eigen::Matrix3d half_turn = Eigen::AngleAxisd(M_PI, Vector3d::UnitZ()).toRotationMatrix();
  mobmanip::detail::SplitMix64 rng(34);
  int flipped = 0;
  for (int k = 0; k < 5000; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const Frame f = arm.tool_pose(q);
    const auto s = mobmanip::solve_position_pitch(arm, f.translation, pitch_of(f), front_roll_of(q, f));
    EXPECT_GE(s.count, 1);
    for (int i = 0; i < s.count; ++i) {
      const bool flip = s.branch[static_cast<std::size_t>(i)].roll_flipped;
      const Eigen::Matrix3d expected = flip ? Eigen::Matrix3d(f.rotation * half_turn) : f.rotation;
      EXPECT_LT((arm.tool_pose(s.q[static_cast<std::size_t>(i)]).rotation - expected).norm(), 1e-9);
      flipped += flip;
    }
  }
  EXPECT_GT(flipped, 0);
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
    const auto s = mobmanip::solve_position_pitch(arm, f.translation, pitch_of(f));
    bool found = false;
    for (int i = 0; i < s.count; ++i) {
      found = found || (s.q[static_cast<std::size_t>(i)].head<4>() - it.q.head<4>()).cwiseAbs().maxCoeff() < 1e-6;
    }
    EXPECT_TRUE(found) << it.q.transpose();
  }
}

// A configuration whose tool point lies at the signed radial distance d from the base axis: q1, q2, q3, q5
// random, q4 from r = l2 c2 + l3 c23 + hypot(l4, l5) cos(q234 + atan2(l5, l4)) = d. False when no q4 does it
// within the limits.
bool tool_point_off_the_axis_by(const PaperArm& arm, mobmanip::detail::SplitMix64& rng, double d, Q& q) {
  const auto& p = arm.parameters();
  q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
  const double c = (d - p.l2 * std::cos(q[1]) - p.l3 * std::cos(q[1] + q[2])) / std::hypot(p.l4, p.l5);
  if (std::fabs(c) > 1.0) return false;
  const double side = rng.uniform() < 0.5 ? 1.0 : -1.0;
  q[3] = mobmanip::detail::wrap_angle(side * std::acos(c) - std::atan2(p.l5, p.l4) - q[1] - q[2]);
  return arm.within_limits(q);
}

TEST(AnalyticIkPose, ToolPointNearTheBaseAxis) {
  const PaperArm arm;
  const double reach = arm.reach_bound();
  // the reported case: 1e-8 m from the axis
  Q q0;
  q0 << 0.7, 1.58, -0.5, 0.78825050952308606, 0.3;
  const Frame f0 = arm.chain().tool_pose(q0);
  ASSERT_LT(std::hypot(f0.translation.x(), f0.translation.y()), 2e-8);
  const auto s0 = mobmanip::solve_pose(arm, f0);
  ASSERT_EQ(s0.status, AnalyticIkStatus::Ok) << to_string(s0.status);
  EXPECT_TRUE(contains(s0, q0, 1e-9));
  // 1e-9 .. 1e-7 m from the axis, on either side: every pose is found, and every solution reaches it
  mobmanip::detail::SplitMix64 rng(35);
  for (const double d : {1e-9, -3e-9, 1e-8, -1e-8, 3e-8, 1e-7}) {
    int n = 0;
    while (n < 200) {
      Q q;
      if (!tool_point_off_the_axis_by(arm, rng, d, q)) continue;
      ++n;
      const Frame f = arm.chain().tool_pose(q);
      const auto s = mobmanip::solve_pose(arm, f);
      ASSERT_EQ(s.status, AnalyticIkStatus::Ok) << "d " << d << ", q " << q.transpose();
      EXPECT_TRUE(contains(s, q, 1e-9)) << q.transpose();
      for (int i = 0; i < s.count; ++i) {
        const Frame fi = arm.chain().tool_pose(s.q[static_cast<std::size_t>(i)]);
        EXPECT_LT((fi.translation - f.translation).norm(), 1e-12 * reach);
        EXPECT_LT((fi.rotation - f.rotation).norm(), 1e-12);
      }
    }
  }
}

// The tool point on the base axis and the tool axis vertical: the arm plane is free, the hint picks it, and
// q5 takes up the rest of the tool's yaw (q1 + q5 is what the pose fixes there).
TEST(AnalyticIkPose, FreePlaneUsesTheAzimuthHint) {
  const PaperArm arm;
  const auto& p = arm.parameters();
  // q234 = 0 (axis up) and l2 c2 + l3 c23 = -l4 (r = 0): q2 from R cos(q2 + phi) = -l4
  Q q;
  q << 0.2, 0.0, -1.2, 0.0, 0.1;
  const double kx = p.l2 + p.l3 * std::cos(q[2]), ky = p.l3 * std::sin(q[2]);
  q[1] = std::acos(-p.l4 / std::hypot(kx, ky)) - std::atan2(ky, kx);
  q[3] = -q[1] - q[2];
  ASSERT_TRUE(arm.within_limits(q)) << q.transpose();
  const Frame f = arm.chain().tool_pose(q);
  ASSERT_LT(std::hypot(f.translation.x(), f.translation.y()), 1e-15);
  const auto s = mobmanip::solve_pose(arm, f, 1e-9, 0.5);
  ASSERT_TRUE(s.ok()) << to_string(s.status);
  for (int i = 0; i < s.count; ++i) {
    const Q& qi = s.q[static_cast<std::size_t>(i)];
    const double d = mobmanip::detail::wrap_angle(qi[0] - 0.5);
    EXPECT_TRUE(std::fabs(d) < 1e-12 || std::fabs(std::fabs(d) - M_PI) < 1e-12) << qi.transpose();
    const Frame fi = arm.chain().tool_pose(qi);
    EXPECT_LT((fi.translation - f.translation).norm(), 1e-12 * arm.reach_bound());
    EXPECT_LT((fi.rotation - f.rotation).norm(), 1e-12);
  }
  // the front solution: q1 = 0.5, the same q2..q4, q5 = 0.2 + 0.1 - 0.5
  Q expected = q;
  expected[0] = 0.5;
  expected[4] = -0.2;
  EXPECT_TRUE(contains(s, expected, 1e-9));
}

// The plane tolerance is relative to the arm's reach: a pose off the plane by 1e-7 of the reach is not
// reachable, whatever the arm's size, and FK poses of a large arm are reachable.
TEST(AnalyticIkPose, PlaneToleranceIsRelativeToTheReach) {
  for (const double scale : {1e-3, 1.0, 1e3}) {
    mobmanip::PaperArmParameters p;
    p.l1 *= scale, p.l2 *= scale, p.l3 *= scale, p.l4 *= scale, p.l5 *= scale;
    const PaperArm arm(p);
    mobmanip::detail::SplitMix64 rng(36);
    for (int k = 0; k < 500; ++k) {
      const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
      Frame f = arm.tool_pose(q);
      const auto s = mobmanip::solve_pose(arm, f);
      ASSERT_EQ(s.status, AnalyticIkStatus::Ok) << scale << ": " << q.transpose();
      for (int i = 0; i < s.count; ++i) {
        const Frame fi = arm.tool_pose(s.q[static_cast<std::size_t>(i)]);
        EXPECT_LT((fi.translation - f.translation).norm(), 1e-12 * arm.reach_bound());
      }
      // shift the tool point along the plane normal (sin q1, -cos q1, 0) by 1e-7 of the reach
      f.translation += 1e-7 * arm.reach_bound() * Vector3d(std::sin(q[0]), -std::cos(q[0]), 0.0);
      EXPECT_EQ(mobmanip::solve_pose(arm, f).status, AnalyticIkStatus::Unreachable) << scale;
      EXPECT_EQ(mobmanip::solve_pose(arm, f, 1e-6).status, AnalyticIkStatus::Ok) << scale;
    }
  }
}

TEST(AnalyticIkPose, InvalidInputs) {
  const PaperArm arm;
  const Frame good = arm.tool_pose(Q::Constant(0.3));
  ASSERT_TRUE(mobmanip::solve_pose(arm, good).ok());
  EXPECT_EQ(mobmanip::solve_pose(arm, good, NAN).status, AnalyticIkStatus::InvalidInput);
  EXPECT_EQ(mobmanip::solve_pose(arm, good, INFINITY).status, AnalyticIkStatus::InvalidInput);
  EXPECT_EQ(mobmanip::solve_pose(arm, good, -1e-9).status, AnalyticIkStatus::InvalidInput);
  EXPECT_EQ(mobmanip::solve_pose(arm, good, 1e-9, NAN).status, AnalyticIkStatus::InvalidInput);
  Frame bad = good;
  bad.translation.y() = INFINITY;
  EXPECT_EQ(mobmanip::solve_pose(arm, bad).status, AnalyticIkStatus::InvalidInput);
  bad = good;
  bad.rotation *= 3.0;  // scaled
  EXPECT_EQ(mobmanip::solve_pose(arm, bad).status, AnalyticIkStatus::InvalidInput);
  bad = good;
  bad.rotation.col(0) *= -1.0;  // a reflection: orthonormal, det -1
  EXPECT_EQ(mobmanip::solve_pose(arm, bad).status, AnalyticIkStatus::InvalidInput);
  bad = good;
  bad.rotation(0, 1) += 1e-3;  // sheared
  EXPECT_EQ(mobmanip::solve_pose(arm, bad).status, AnalyticIkStatus::InvalidInput);
  // a rotation rounded to float is still a rotation: its axis is off the plane by float rounding, beyond
  // the default tolerance but within 1e-6
  bad = good;
  bad.rotation = good.rotation.cast<float>().cast<double>();
  EXPECT_EQ(mobmanip::solve_pose(arm, bad).status, AnalyticIkStatus::Unreachable);
  EXPECT_TRUE(mobmanip::solve_pose(arm, bad, 1e-6).ok());
  // tolerance 0 is a valid (strict) request
  EXPECT_NE(mobmanip::solve_pose(arm, good, 0.0).status, AnalyticIkStatus::InvalidInput);
  // solve_position_pitch: every argument must be finite
  const Vector3d p = good.translation;
  EXPECT_EQ(mobmanip::solve_position_pitch(arm, p, NAN).status, AnalyticIkStatus::InvalidInput);
  EXPECT_EQ(mobmanip::solve_position_pitch(arm, p, 0.3, INFINITY).status, AnalyticIkStatus::InvalidInput);
  EXPECT_EQ(mobmanip::solve_position_pitch(arm, p, 0.3, 0.0, NAN).status, AnalyticIkStatus::InvalidInput);
  EXPECT_EQ(mobmanip::solve_position_pitch(arm, Vector3d(0.3, -INFINITY, 0.2), 0.3).status,
            AnalyticIkStatus::InvalidInput);
  // large finite angles are angles
  EXPECT_TRUE(mobmanip::solve_position_pitch(arm, p, pitch_of(good) + 2e6 * M_PI, 1e9).ok());
}

// Random orientations at reachable points: mostly impossible for a 5-DOF arm. Whatever the status, an ok
// answer is a real solution: FK of every solution is the target within the tolerance's effect.
TEST(AnalyticIkPose, OkMeansEverySolutionReachesTheTarget) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(37);
  int ok = 0;
  for (int k = 0; k < 2000; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    Frame f = arm.tool_pose(q);
    if (k % 2 == 0) {  // half with a random rotation, half with one tilted out of the plane by up to 1e-8
      Eigen::Quaterniond r(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      f.rotation = r.normalized().toRotationMatrix();
    } else {
      f.rotation = Eigen::AngleAxisd(rng.uniform(-1e-8, 1e-8), f.rotation.col(0)).toRotationMatrix() * f.rotation;
    }
    const auto s = mobmanip::solve_pose(arm, f);
    if (!s.ok()) continue;
    ++ok;
    for (int i = 0; i < s.count; ++i) {
      const Frame fi = arm.tool_pose(s.q[static_cast<std::size_t>(i)]);
      // within the default tolerance 1e-9: the off-plane parts are dropped, the in-plane ones matched
      EXPECT_LT((fi.translation - f.translation).norm(), 2e-9 * arm.reach_bound());
      EXPECT_LT(mobmanip::rotation_log(f.rotation * fi.rotation.transpose()).norm(), 2e-9);
    }
  }
  EXPECT_GT(ok, 0);
  EXPECT_LT(ok, 2000);
}

// The position + pitch task without the closed form: for each q1 whose arm plane holds the target (its
// azimuth or that + pi, by 2 pi within the limits), the tool axis z5 = (-s234 c1, -s234 s1, c234) fixes
// q234; a grid over (q2, q3) with q4 = q234 - q2 - q3 seeds Newton's method on the plane's (r, z) residual.
// Returns q1..q4 of every solution within the limits, once each.
std::vector<Eigen::Vector4d> brute_force_position_axis(const PaperArm& arm, const Vector3d& target,
                                                       const Vector3d& axis) {
  const Q lo = arm.lower_limits(), hi = arm.upper_limits();
  std::vector<Eigen::Vector4d> found;
  const double azimuth = std::atan2(target.y(), target.x());
  constexpr double kStep = 0.04;
  const int n = static_cast<int>(std::ceil((hi[1] - lo[1]) / kStep)) + 1;
  for (double q1 : {azimuth, azimuth + M_PI, azimuth - M_PI, azimuth + 2 * M_PI, azimuth - 2 * M_PI}) {
    if (q1 < lo[0] || q1 > hi[0]) continue;
    const Vector3d u(std::cos(q1), std::sin(q1), 0.0);
    const double q234 = std::atan2(-axis.dot(u), axis.z());
    auto config = [&](double q2, double q3) {
      Q q;
      q << q1, q2, q3, q234 - q2 - q3, 0.0;
      return q;
    };
    auto residual = [&](double q2, double q3) {
      const Vector3d d = arm.tool_position(config(q2, q3)) - target;
      return Eigen::Vector2d(d.dot(u), d.z());
    };
    std::vector<double> cost(static_cast<std::size_t>(n * n));
    auto at = [&](int i, int j) -> double& { return cost[static_cast<std::size_t>(i * n + j)]; };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) at(i, j) = residual(lo[1] + i * kStep, lo[2] + j * kStep).norm();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        bool minimum = at(i, j) < 0.1;
        for (int di = -1; di <= 1 && minimum; ++di)
          for (int dj = -1; dj <= 1 && minimum; ++dj)
            if ((di || dj) && i + di >= 0 && i + di < n && j + dj >= 0 && j + dj < n)
              minimum = at(i, j) <= at(i + di, j + dj);
        if (!minimum) continue;
        Eigen::Vector2d x(lo[1] + i * kStep, lo[2] + j * kStep);
        for (int it = 0; it < 40 && residual(x[0], x[1]).norm() > 1e-14; ++it) {
          constexpr double h = 1e-7;
          Eigen::Matrix2d J;
          J.col(0) = (residual(x[0] + h, x[1]) - residual(x[0] - h, x[1])) / (2 * h);
          J.col(1) = (residual(x[0], x[1] + h) - residual(x[0], x[1] - h)) / (2 * h);
          x -= J.fullPivLu().solve(residual(x[0], x[1]));
        }
        Q q = config(x[0], x[1]);
        q[3] = mobmanip::detail::wrap_angle(q[3]);
        if (q[3] < lo[3]) q[3] += 2 * M_PI;
        if (q[3] > hi[3]) q[3] -= 2 * M_PI;
        if (!arm.within_limits(q)) continue;
        const Frame f = arm.chain().tool_pose(q);
        if ((f.translation - target).norm() > 1e-10 || (f.rotation.col(2) - axis).norm() > 1e-10) continue;
        bool seen = false;
        for (const auto& s : found) seen = seen || (s - q.head<4>()).cwiseAbs().maxCoeff() < 1e-6;
        if (!seen) found.push_back(q.head<4>());
      }
    }
  }
  return found;
}

// Position + pitch with the default roll (0) and with random rolls: every branch that reaches the tool
// point and axis within the limits is returned, including those reaching over the back, whose q5 the
// limits allow only modulo pi; the tool frame is the requested roll's, or its half turn when so marked.
TEST(AnalyticIkPositionPitch, AllBranchesOfABruteForceEnumeration) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(38);
  int brute_total = 0, back_total = 0, flipped_total = 0;
  for (int k = 0; k < 160; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const Frame f = arm.tool_pose(q);
    const Vector3d axis = f.rotation.col(2);
    const std::vector<Eigen::Vector4d> brute = brute_force_position_axis(arm, f.translation, axis);
    brute_total += static_cast<int>(brute.size());
    const double roll = k % 2 == 0 ? 0.0 : rng.uniform(-M_PI, M_PI);
    const auto s = k % 2 == 0 ? mobmanip::solve_position_pitch(arm, f.translation, pitch_of(f))
                              : mobmanip::solve_position_pitch(arm, f.translation, pitch_of(f), roll);
    ASSERT_TRUE(s.ok()) << q.transpose();
    EXPECT_EQ(s.count, static_cast<int>(brute.size())) << q.transpose();
    for (const auto& b : brute) {
      bool in = false;
      for (int i = 0; i < s.count; ++i)
        in = in || (s.q[static_cast<std::size_t>(i)].head<4>() - b).cwiseAbs().maxCoeff() < 1e-7;
      EXPECT_TRUE(in) << "missed " << b.transpose() << " for " << q.transpose();
    }
    // the requested tool frame: y4 = z x u (u the target's radial direction), x = y x z, then the roll
    const Vector3d u = Vector3d(f.translation.x(), f.translation.y(), 0.0).normalized();
    const Vector3d y0 = Vector3d::UnitZ().cross(u), x0 = y0.cross(axis);
    Eigen::Matrix3d frame;
    frame << x0, y0, axis;
    for (int i = 0; i < s.count; ++i) {
      const auto& br = s.branch[static_cast<std::size_t>(i)];
      const Frame fi = arm.chain().tool_pose(s.q[static_cast<std::size_t>(i)]);
      const double r = br.roll_flipped ? roll + M_PI : roll;
      EXPECT_LT((fi.rotation - frame * Eigen::AngleAxisd(r, Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-9);
      EXPECT_LT((fi.translation - f.translation).norm(), 1e-12 * arm.reach_bound());
      EXPECT_TRUE(arm.within_limits(s.q[static_cast<std::size_t>(i)]));
      back_total += br.shoulder_back;
      flipped_total += br.roll_flipped;
      // flipped only where the requested roll does not fit: front q5 = roll, back q5 = roll + pi
      Q want = s.q[static_cast<std::size_t>(i)];
      want[4] = mobmanip::detail::wrap_angle(br.shoulder_back ? roll + M_PI : roll);
      EXPECT_EQ(br.roll_flipped, !arm.within_limits(want)) << q.transpose();
    }
  }
  EXPECT_GT(brute_total, 300);
  EXPECT_GT(back_total, brute_total / 4);
  EXPECT_GT(flipped_total, 0);
}

}  // namespace
