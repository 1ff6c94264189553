// The <drive_to> task against a kinematic stand-in of the rover: it converges, turns first when the goal is
// behind, follows the ICR circle, ramps its speed, and reports done within its tolerance.

#include "tasks/drive_to_task.hpp"

#include <gtest/gtest.h>

#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

using tasks::DriveToTask;
using tasks::TaskStatus;

double distance_to(const TaskHarness& h, const Eigen::Vector2d& goal) {
  return (goal - h.rover.state.body.translation.head<2>()).norm();
}

TEST(DriveToTask, StraightAheadRampsToCruiseAndStopsWithinTolerance) {
  TaskHarness h;
  const Eigen::Vector2d goal(2.0, 0.0);
  const double cruise = 0.3, tolerance = 0.03, accel = 0.5;
  DriveToTask task(goal, cruise, tolerance, true);
  double peak = 0.0, previous = 0.0, max_rise = 0.0, max_y = 0.0, arrived = -1.0;
  bool drove = false;
  const tasks::TaskResult r = h.run(task, 30.0, [&](const tasks::TaskResult&) {
    const double v = h.rover.commanded_twist.x();
    peak = std::max(peak, v);
    max_rise = std::max(max_rise, v - previous);
    previous = v;
    max_y = std::max(max_y, std::fabs(h.rover.state.body.translation.y()));
    drove = drove || task.drives();
    if (arrived < 0.0 && distance_to(h, goal) <= tolerance) arrived = h.steps * h.dt;
  });
  ASSERT_EQ(r.status, TaskStatus::Done);
  EXPECT_TRUE(drove);
  EXPECT_FALSE(task.drives());  // settled
  EXPECT_LE(distance_to(h, goal), tolerance);
  EXPECT_NEAR(r.error_m, distance_to(h, goal), 1e-12);
  EXPECT_LT(max_y, 1e-9);  // the goal on the heading line: no steering
  EXPECT_NEAR(peak, cruise, 1e-9);
  EXPECT_LE(max_rise, accel * h.dt + 1e-9);  // the ramp: 0.5 m/s^2
  // the speed is the least of the cruise speed, the braking speed sqrt(2 a (d - tol / 2)) + 0.02 and the
  // distance d itself (1 /s), never below 0.04 m/s: 0.6 s ramping up over 0.09 m, cruising to d = 0.3 m
  // (1.61 m), then v = d down to d = 0.04 m (ln(0.3 / 0.04) s), the last 0.01 m at 0.04 m/s
  const double ramp = cruise / accel, cruising = (2.0 - 0.5 * accel * ramp * ramp - 0.3) / cruise;
  EXPECT_NEAR(arrived, ramp + cruising + std::log(0.3 / 0.04) + (0.04 - tolerance) / 0.04, 3.0 * h.dt);
  // then 0.5 s standing still before done
  EXPECT_NEAR(h.steps * h.dt - arrived, 0.5, 2.0 * h.dt);
  for (double w : h.command.wheel_rate) EXPECT_EQ(w, 0.0);
}

TEST(DriveToTask, FollowsTheCircleTangentToTheHeadingThroughTheGoal) {
  TaskHarness h;
  const Eigen::Vector2d goal(2.0, 1.0);
  // a circle tangent to the x axis at the origin through (x, y): centre (0, R), R = (x^2 + y^2) / (2 y)
  const Eigen::Vector2d centre(0.0, (goal.squaredNorm()) / (2.0 * goal.y()));
  const double radius = centre.y();
  DriveToTask task(goal, 0.3, 0.02, false);
  double worst = 0.0;
  const tasks::TaskResult r = h.run(task, 30.0, [&](const tasks::TaskResult&) {
    worst = std::max(worst, std::fabs((h.rover.state.body.translation.head<2>() - centre).norm() - radius));
  });
  ASSERT_EQ(r.status, TaskStatus::Done);
  EXPECT_LE(distance_to(h, goal), 0.02);
  EXPECT_LT(worst, 0.01) << "m off the circle";
  // on that circle the heading at the goal is twice the chord's angle: 2 atan2(1, 2)
  EXPECT_NEAR(h.rover.state.yaw, 2.0 * std::atan2(goal.y(), goal.x()), 0.03);
}

TEST(DriveToTask, GoalBehindTurnsInPlaceTheShorterWayFirst) {
  TaskHarness h;
  const Eigen::Vector2d goal(-2.0, 0.3);  // 171 deg to the left
  DriveToTask task(goal, 0.3, 0.03, true);
  tasks::Polylines lines;
  bool turned = false, moved_while_turning = false, arc_while_turning = false, turned_right = false;
  const tasks::TaskResult r = h.run(task, 60.0, [&](const tasks::TaskResult&) {
    const RoverState& s = h.rover.state;
    const double bearing =
        wrap_angle(std::atan2(goal.y() - s.body.translation.y(), goal.x() - s.body.translation.x()) - s.yaw);
    if (!turned) {
      turned = std::fabs(bearing) < 0.2;
      moved_while_turning = moved_while_turning || s.body.translation.head<2>().norm() > 1e-4;
      turned_right = turned_right || h.rover.commanded_twist.z() < 0.0;
      lines.clear();
      task.overlays(h.model, s, lines);
      arc_while_turning = arc_while_turning || (!turned && !lines.empty());
      EXPECT_FALSE(task.drives());
    }
  });
  ASSERT_EQ(r.status, TaskStatus::Done);
  EXPECT_TRUE(turned);
  EXPECT_FALSE(moved_while_turning);
  EXPECT_FALSE(turned_right);
  EXPECT_FALSE(arc_while_turning);
  EXPECT_LE(distance_to(h, goal), 0.03);
  lines.clear();
  task.overlays(h.model, h.rover.state, lines);
  EXPECT_EQ(lines.size(), 1u);  // the arc, once driving
}

TEST(DriveToTask, AtTheGoalAlreadyIsDoneWithoutMoving) {
  TaskHarness h;
  h.place(1.0, 1.0, 0.5);
  DriveToTask task(Eigen::Vector2d(1.01, 1.0), 0.3, 0.02, false);
  const tasks::TaskResult r = h.step(task);
  EXPECT_EQ(r.status, TaskStatus::Done);
  EXPECT_NEAR(r.error_m, 0.01, 1e-12);
  EXPECT_NEAR(task.error(h.rover.state), 0.01, 1e-12);
}

}  // namespace
}  // namespace mobmanip::sim::test
