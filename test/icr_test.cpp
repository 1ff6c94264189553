// Tests of icr.hpp: hand-computed circles, the tangent circle property over random poses and goals, the
// paper's eq. (11) as printed, Ackermann angles and rates against their closed form, point turn, saturation.
#include "mobmanip/icr.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mobmanip/detail/random.hpp"

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using mobmanip::IcrSolution;
using mobmanip::IcrStatus;
using mobmanip::kWheelCount;
using mobmanip::RockerBogieGeometry;
using mobmanip::RockerBogieModel;
using mobmanip::WheelCommand;
using mobmanip::WheelStatus;

constexpr double kPi = 3.14159265358979323846;

// A random pose (x, y, theta) and goal in the square [-extent, extent]^2, theta in [-4, 4] rad.
struct PoseGoal {
  Vector3d pose;
  Vector2d goal;
};
PoseGoal random_pose_goal(mobmanip::detail::SplitMix64& rng, double extent) {
  PoseGoal out;
  out.pose = Vector3d(rng.uniform(-extent, extent), rng.uniform(-extent, extent), rng.uniform(-4, 4));
  out.goal = Vector2d(rng.uniform(-extent, extent), rng.uniform(-extent, extent));
  return out;
}

TEST(Icr, HandComputedQuarterCircleLeft) {
  const IcrSolution s = mobmanip::solve_icr(Vector3d(0, 0, 0), Vector2d(1, 1));
  EXPECT_EQ(s.status, IcrStatus::Arc);
  EXPECT_NEAR(s.radius, 1.0, 1e-15);
  EXPECT_NEAR(s.curvature, 1.0, 1e-15);
  EXPECT_NEAR((s.centre - Vector2d(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.turn_angle, kPi / 2, 1e-15);
  EXPECT_NEAR(s.arc_length, kPi / 2, 1e-15);
  EXPECT_NEAR(s.reverse_arc_length, 3 * kPi / 2, 1e-14);
}

TEST(Icr, HandComputedRotatedPoseAndRightTurn) {
  // heading +y from (1, 1); goal (0, 2) is 1 ahead and 1 to the left: centre (0, 1)
  IcrSolution s = mobmanip::solve_icr(Vector3d(1, 1, kPi / 2), Vector2d(0, 2));
  EXPECT_EQ(s.status, IcrStatus::Arc);
  EXPECT_NEAR(s.radius, 1.0, 1e-15);
  EXPECT_NEAR((s.centre - Vector2d(0, 1)).norm(), 0.0, 1e-15);
  // heading +x from the origin, goal 2 ahead and 1 right: R = -(4 + 1) / 2
  s = mobmanip::solve_icr(Vector3d(0, 0, 0), Vector2d(2, -1));
  EXPECT_NEAR(s.radius, -2.5, 1e-15);
  EXPECT_NEAR((s.centre - Vector2d(0, -2.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.turn_angle, -2 * std::atan(0.5), 1e-15);
}

TEST(Icr, StraightAheadBesideBehindAndAtGoal) {
  IcrSolution s = mobmanip::solve_icr(Vector3d(1, 2, 0.3), Vector2d(1 + 3 * std::cos(0.3), 2 + 3 * std::sin(0.3)));
  EXPECT_EQ(s.status, IcrStatus::Straight);
  EXPECT_TRUE(std::isinf(s.radius));
  EXPECT_EQ(s.curvature, 0.0);
  EXPECT_NEAR(s.arc_length, 3.0, 1e-14);

  s = mobmanip::solve_icr(Vector3d(0, 0, 0), Vector2d(0, 2));  // beside: a half circle
  EXPECT_EQ(s.status, IcrStatus::GoalBehind);
  EXPECT_NEAR(s.radius, 1.0, 1e-15);
  EXPECT_NEAR(s.turn_angle, kPi, 1e-15);

  s = mobmanip::solve_icr(Vector3d(0, 0, 0), Vector2d(-1, -1));  // behind right: three quarters
  EXPECT_EQ(s.status, IcrStatus::GoalBehind);
  EXPECT_NEAR(s.radius, -1.0, 1e-15);
  EXPECT_NEAR(s.turn_angle, -3 * kPi / 2, 1e-15);
  EXPECT_NEAR(s.arc_length, 3 * kPi / 2, 1e-14);
  EXPECT_NEAR(s.reverse_arc_length, kPi / 2, 1e-14);

  s = mobmanip::solve_icr(Vector3d(0, 0, 0), Vector2d(-2, 0));
  EXPECT_EQ(s.status, IcrStatus::BehindOnLine);
  EXPECT_FALSE(s.ok());
  EXPECT_NEAR(s.reverse_arc_length, 2.0, 1e-15);

  s = mobmanip::solve_icr(Vector3d(0.5, 0.5, 1.0), Vector2d(0.5, 0.5));
  EXPECT_EQ(s.status, IcrStatus::AtGoal);
  EXPECT_EQ(mobmanip::icr_steering(RockerBogieModel(RockerBogieGeometry{}), s, 0.5).status, WheelStatus::InvalidInput);

  EXPECT_EQ(mobmanip::solve_icr(Vector3d(0, std::nan(""), 0), Vector2d(1, 1)).status, IcrStatus::InvalidInput);
  EXPECT_STREQ(mobmanip::to_string(IcrStatus::GoalBehind), "goal_behind");
  EXPECT_STREQ(mobmanip::to_string(IcrStatus::Straight), "straight");
}

TEST(Icr, RandomCirclesPassThroughBothPointsTangentToHeading) {
  mobmanip::detail::SplitMix64 rng(21);
  int arcs = 0;
  for (int n = 0; n < 5000; ++n) {
    const auto [pose, goal] = random_pose_goal(rng, 10.0);
    const IcrSolution s = mobmanip::solve_icr(pose, goal);
    ASSERT_TRUE(s.status == IcrStatus::Arc || s.status == IcrStatus::GoalBehind) << mobmanip::to_string(s.status);
    ++arcs;
    const Vector2d p1 = pose.head<2>(), heading(std::cos(pose.z()), std::sin(pose.z()));
    const double r = std::fabs(s.radius), scale = 1.0 + r;
    EXPECT_NEAR((p1 - s.centre).norm(), r, 1e-12 * scale);
    EXPECT_NEAR((goal - s.centre).norm(), r, 1e-12 * scale);
    EXPECT_NEAR(heading.dot(s.centre - p1), 0.0, 1e-12 * scale);  // tangent at the start
    const double side = heading.x() * (s.centre - p1).y() - heading.y() * (s.centre - p1).x();
    EXPECT_GT(side * s.radius, 0.0);  // centre on the left exactly when R > 0
    // drive the arc: start at p1 with the heading, turn by psi about the centre -> goal
    const double th = pose.z() + s.turn_angle;
    const Vector2d end = p1 + s.radius * Vector2d(std::sin(th) - std::sin(pose.z()), std::cos(pose.z()) - std::cos(th));
    EXPECT_NEAR((end - goal).norm(), 0.0, 1e-11 * scale);
    EXPECT_NEAR(s.arc_length, std::fabs(s.radius * s.turn_angle), 1e-12 * scale);
    EXPECT_GE(s.arc_length, 0.0);
    EXPECT_EQ(s.status == IcrStatus::GoalBehind, std::fabs(s.turn_angle) >= kPi);
  }
  EXPECT_EQ(arcs, 5000);
}

TEST(Icr, PrintedEq11PutsTheCentreOnTheHeadingLine) {
  // eq. (11) as printed: k - y1 - tan(theta) (h - x1) = 0 with both points on the circle
  const Vector3d pose(0.2, -0.4, 0.7);
  const Vector2d goal(2.0, 1.5);
  const Vector2d p1 = pose.head<2>(), heading(std::cos(pose.z()), std::sin(pose.z()));
  // centre p1 + t heading, equidistant: |goal - p1|^2 = 2 t heading.(goal - p1)
  const double t = (goal - p1).squaredNorm() / (2 * heading.dot(goal - p1));
  const Vector2d printed_centre = p1 + t * heading;
  EXPECT_NEAR((printed_centre - goal).norm(), std::fabs(t), 1e-12);               // solves the printed system...
  EXPECT_NEAR(std::fabs(heading.dot(p1 - printed_centre)), std::fabs(t), 1e-12);  // ...radius along heading:
  // that circle crosses the heading at right angles; the corrected one is tangent to it
  const IcrSolution s = mobmanip::solve_icr(pose, goal);
  EXPECT_NEAR(heading.dot(s.centre - p1), 0.0, 1e-12);
  EXPECT_GT((printed_centre - s.centre).norm(), 0.5);
}

RockerBogieGeometry uneven_geometry() {
  RockerBogieGeometry g;
  g.a = 0.5;
  g.c = 0.3;
  g.b = 0.7;
  g.wheel_radius = {{0.1, 0.11, 0.12, 0.12, 0.11, 0.1}};
  return g;
}

TEST(Icr, AckermannAnglesAndRatesMatchClosedFormPerWheel) {
  const RockerBogieGeometry g = uneven_geometry();
  const RockerBogieModel m(g);
  mobmanip::detail::SplitMix64 rng(5);
  int checked = 0;
  for (int n = 0; n < 4000; ++n) {
    const double radius = (rng.uniform() < 0.5 ? -1 : 1) * rng.uniform(1.2, 30.0);
    const double v = rng.uniform(-1.5, 1.5);
    const WheelCommand cmd = mobmanip::icr_steering(m, 1.0 / radius, v);
    ASSERT_EQ(cmd.status, WheelStatus::Ok) << radius;
    const double w = v / radius;
    for (int i = 0; i < kWheelCount; ++i) {
      const Vector2d p = g.wheel_position(i);
      const double expected_gamma = g.steerable[i] ? std::atan(p.x() / (radius - p.y())) : 0.0;
      EXPECT_NEAR(cmd.steering[i], expected_gamma, 1e-13) << "wheel " << i + 1 << " R " << radius;
      const double dist = std::hypot(p.x(), p.y() - radius);
      // rolls forward when the reference point does (|R| > b/2: no wheel passes the ICR)
      EXPECT_NEAR(cmd.rate[i], v / std::fabs(v) * std::fabs(w) * dist / g.wheel_radius[i], 1e-12);
    }
    // inner wheels turn more than outer ones; front and rear turn opposite ways with a and c
    const int inner_front = radius > 0 ? 0 : 5, outer_front = radius > 0 ? 5 : 0;
    EXPECT_GT(std::fabs(cmd.steering[inner_front]), std::fabs(cmd.steering[outer_front]));
    EXPECT_NEAR(std::fabs(cmd.steering[inner_front]), std::atan(g.a / (std::fabs(radius) - g.b / 2)), 1e-13);
    const int inner_rear = radius > 0 ? 2 : 3;
    EXPECT_NEAR(std::fabs(cmd.steering[inner_rear]), std::atan(g.c / (std::fabs(radius) - g.b / 2)), 1e-13);
    EXPECT_LT(cmd.steering[inner_front] * cmd.steering[inner_rear], 0.0);
    ++checked;
  }
  EXPECT_EQ(checked, 4000);
}

TEST(Icr, SteeringFromSolvedIcrIsPerpendicularToEachWheelsLineToTheCentre) {
  const RockerBogieGeometry g = uneven_geometry();
  const RockerBogieModel m(g);
  mobmanip::detail::SplitMix64 rng(8);
  int used = 0;
  for (int n = 0; n < 4000; ++n) {
    const auto [pose, goal] = random_pose_goal(rng, 5.0);
    const IcrSolution s = mobmanip::solve_icr(pose, goal);
    const WheelCommand cmd = mobmanip::icr_steering(m, s, 0.8);
    if (cmd.status != WheelStatus::Ok) {
      EXPECT_EQ(cmd.status, WheelStatus::SteeringSaturated);
      continue;
    }
    ++used;
    const double c = std::cos(pose.z()), sn = std::sin(pose.z());
    for (int i = 0; i < kWheelCount; ++i) {
      const Vector2d p = g.wheel_position(i);
      const Vector2d world(pose.x() + c * p.x() - sn * p.y(), pose.y() + sn * p.x() + c * p.y());
      const double a = pose.z() + cmd.steering[i];
      const Vector2d u(std::cos(a), std::sin(a));
      EXPECT_NEAR(u.dot((world - s.centre).normalized()), 0.0, 1e-10) << "wheel " << i + 1;
    }
  }
  EXPECT_GT(used, 2000);
}

TEST(Icr, StraightCurvatureGivesZeroSteering) {
  const RockerBogieGeometry g = uneven_geometry();
  const RockerBogieModel m(g);
  const IcrSolution s = mobmanip::solve_icr(Vector3d(0, 0, 0.4), Vector2d(2 * std::cos(0.4), 2 * std::sin(0.4)));
  ASSERT_EQ(s.status, IcrStatus::Straight);
  const WheelCommand cmd = mobmanip::icr_steering(m, s, 0.6);
  ASSERT_EQ(cmd.status, WheelStatus::Ok);
  for (int i = 0; i < kWheelCount; ++i) {
    EXPECT_EQ(cmd.steering[i], 0.0);
    EXPECT_NEAR(cmd.rate[i], 0.6 / g.wheel_radius[i], 1e-15);
  }
}

TEST(Icr, PointTurnAnglesAndRates) {
  const RockerBogieGeometry g = uneven_geometry();
  const RockerBogieModel m(g);
  const WheelCommand cmd = mobmanip::point_turn(m, -0.9);  // spinning right
  ASSERT_EQ(cmd.status, WheelStatus::Ok);
  EXPECT_NEAR(cmd.steering[0], -std::atan(g.a / (g.b / 2)), 1e-15);
  EXPECT_NEAR(cmd.steering[5], std::atan(g.a / (g.b / 2)), 1e-15);
  EXPECT_NEAR(cmd.steering[2], std::atan(g.c / (g.b / 2)), 1e-15);
  EXPECT_NEAR(cmd.steering[3], -std::atan(g.c / (g.b / 2)), 1e-15);
  // left side moves forward when spinning right
  EXPECT_NEAR(cmd.rate[1], 0.9 * g.b / 2 / g.wheel_radius[1], 1e-14);
  EXPECT_NEAR(cmd.rate[4], -0.9 * g.b / 2 / g.wheel_radius[4], 1e-14);
  EXPECT_NEAR(cmd.rate[0], 0.9 * std::hypot(g.a, g.b / 2) / g.wheel_radius[0], 1e-14);
}

TEST(Icr, TightArcSaturatesAtSteeringLimit) {
  const RockerBogieGeometry g;  // a = 0.4, b = 0.7, limits +-1.2 rad
  const RockerBogieModel m(g);
  // the inner front wheel reaches 1.2 rad at R = b/2 + a / tan(1.2)
  const double r_limit = g.b / 2 + g.a / std::tan(g.steer_max);
  EXPECT_EQ(mobmanip::icr_steering(m, 1.0 / (r_limit + 1e-6), 0.5).status, WheelStatus::Ok);
  const WheelCommand cmd = mobmanip::icr_steering(m, 1.0 / (r_limit - 1e-3), 0.5);
  EXPECT_EQ(cmd.status, WheelStatus::SteeringSaturated);
  EXPECT_EQ(cmd.saturated_mask, (1u << 0) | (1u << 2));
}

}  // namespace
