// The <turn_in_place> task against a kinematic stand-in of the rover: it turns the shorter way, never faster
// than its rate, slows down proportionally, and stops within its angle tolerance.

#include "tasks/turn_in_place_task.hpp"

#include <gtest/gtest.h>

#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

using tasks::TaskStatus;
using tasks::TurnInPlaceTask;

struct Turned {
  tasks::TaskResult result;
  double total = 0.0;                              // rad, the body's rotation, summed
  double fastest_left = 0.0, fastest_right = 0.0;  // rad/s, commanded
  double moved = 0.0;                              // m, the body origin's largest distance from where it started
};

Turned turn(double from_yaw, double heading, double tolerance, double rate) {
  TaskHarness h;
  h.place(0.5, -0.5, from_yaw);
  TurnInPlaceTask task(heading, tolerance, rate);
  Turned out;
  out.result = h.run(task, 60.0, [&](const tasks::TaskResult&) {
    out.total += h.rover.body_twist.z() * h.dt;
    const double w = h.rover.commanded_twist.z();
    out.fastest_left = std::max(out.fastest_left, w);
    out.fastest_right = std::max(out.fastest_right, -w);
    out.moved = std::max(out.moved, (h.rover.state.body.translation.head<2>() - Eigen::Vector2d(0.5, -0.5)).norm());
  });
  const double err = wrap_angle(heading - h.rover.state.yaw);
  EXPECT_LE(std::fabs(err), tolerance) << "from " << from_yaw << " to " << heading;
  return out;
}

TEST(TurnInPlaceTask, TurnsLeftToNinetyDegreesAndStopsWithinTolerance) {
  const double tol = 2.0 * kDegToRad;
  const Turned t = turn(0.0, 0.5 * kPi, tol, 0.4);
  ASSERT_EQ(t.result.status, TaskStatus::Done);
  EXPECT_NEAR(t.total, 0.5 * kPi, tol);
  EXPECT_EQ(t.fastest_right, 0.0);
  EXPECT_NEAR(t.fastest_left, 0.4, 1e-9);  // capped at its rate
  EXPECT_LT(t.moved, 1e-4);                // in place (the wheels roll once the steering is within 0.05 rad)
}

TEST(TurnInPlaceTask, TurnsTheShorterWayAcrossPi) {
  const double tol = 1.0 * kDegToRad;
  // -170 deg to 170 deg: 20 deg to the right, not 340 to the left
  const Turned t = turn(-170.0 * kDegToRad, 170.0 * kDegToRad, tol, 0.4);
  ASSERT_EQ(t.result.status, TaskStatus::Done);
  EXPECT_NEAR(t.total, -20.0 * kDegToRad, tol);
  EXPECT_EQ(t.fastest_left, 0.0);
  // 100 deg to the left from 30 deg: 130 deg; from 30 deg to -100 deg: 130 deg to the right
  EXPECT_NEAR(turn(30.0 * kDegToRad, 130.0 * kDegToRad, tol, 0.3).total, 100.0 * kDegToRad, tol);
  EXPECT_NEAR(turn(30.0 * kDegToRad, -100.0 * kDegToRad, tol, 0.3).total, -130.0 * kDegToRad, tol);
}

TEST(TurnInPlaceTask, SlowsDownInProportionToTheHeadingError) {
  const double heading = 1.0, rate = 0.6;
  // held at known errors: omega = 2 /s times the error, capped at the rate, at least 0.05 rad/s
  for (const double err : {0.5, 0.2, 0.1, 0.02, -0.1}) {
    TaskHarness g;
    TurnInPlaceTask probe(heading, 0.01, rate);
    // the steering first slews to the point-turn angles with the wheels stopped; then the body turns
    double w = 0.0;
    for (int k = 0; k < 200 && w == 0.0; ++k) {
      g.place(0.0, 0.0, heading - err);
      g.step(probe);
      w = g.rover.commanded_twist.z();
    }
    const double expected = std::copysign(std::max(0.05, std::min(rate, 2.0 * std::fabs(err))), err);
    EXPECT_NEAR(w, expected, 1e-9) << "error " << err;
  }
}

TEST(TurnInPlaceTask, WaitsForTheSteeringBeforeTheWheelsTurn) {
  TaskHarness h;  // the steering straight: the point-turn angles are far from it
  TurnInPlaceTask task(1.0, 0.01, 0.4);
  h.step(task);
  for (double w : h.command.wheel_rate) EXPECT_EQ(w, 0.0);
  EXPECT_GT(std::fabs(h.command.steer[0]), 0.5);  // steering towards the point-turn angle
}

}  // namespace
}  // namespace mobmanip::sim::test
