// The <reach> task against a kinematic stand-in of the rover: from where it stands the tool comes onto the
// point along its axis from an approach point above it; out of reach the task drives to a stand-off point,
// turns to face the target, then moves the arm; where no base pose helps it fails with the goal's error.

#include "tasks/reach_task.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

using tasks::ReachTask;
using tasks::TaskStatus;

// the tool frame's z axis (the axis the IK aligns) in the world, for the commanded joints
Eigen::Vector3d tool_axis(const TaskHarness& h) {
  return (h.rover.state.body * h.model.arm_base * h.model.arm.tool_pose(h.command.arm_q)).rotation.col(2);
}

TEST(ReachTask, FromWhereItStandsApproachesAlongTheToolAxisOntoThePoint) {
  TaskHarness h;
  const Eigen::Vector3d point(0.75, 0.1, 0.2);  // 0.55 m ahead of the arm base, 0.29 m below it
  const double tolerance = 0.005;
  ReachTask task(point, tolerance, 0.05, 0.3);
  std::vector<Eigen::Vector3d> targets, commanded;
  bool drove = false;
  const tasks::TaskResult r = h.run(task, 60.0, [&](const tasks::TaskResult&) {
    drove = drove || task.drives() || h.rover.commanded_twist.norm() > 0.0;
    targets.push_back(task.tool_target());
    commanded.push_back(tool_point(h.model, h.rover.state.body, h.command.arm_q));
  });
  ASSERT_EQ(r.status, TaskStatus::Done) << r.reason;
  EXPECT_FALSE(drove);
  EXPECT_EQ(task.repositions(), 0);
  EXPECT_NEAR(r.error_m, (h.rover.state.tool - point).norm(), 1e-12);
  EXPECT_LE(r.error_m, 0.5 * tolerance);
  // the first target is the point itself (planning), then the approach point 8 cm back along the tool axis,
  // tilted at most 60 deg from straight down: at least 4 cm above the point
  std::size_t i = 0;
  while (i < targets.size() && targets[i] == point) ++i;
  ASSERT_LT(i, targets.size());
  const Eigen::Vector3d approach = targets[i];
  EXPECT_NEAR((approach - point).norm(), 0.08, 1e-12);
  EXPECT_GE(approach.z() - point.z(), 0.08 * std::cos(60.0 * kDegToRad) - 1e-12);
  // then the line onto the point: the targets on the segment, the commanded tool too
  while (i < targets.size() && targets[i] == approach) ++i;
  ASSERT_LT(i, targets.size());
  for (std::size_t k = i; k < targets.size(); ++k) {
    EXPECT_LT(distance_to_segment(targets[k], approach, point), 1e-9) << k;
    EXPECT_LT(distance_to_segment(commanded[k], approach, point), 1e-4) << k;
  }
  EXPECT_GT(tool_axis(h).dot((point - approach).normalized()), std::cos(0.5 * kDegToRad));
  tasks::Polylines lines;
  task.overlays(h.model, h.rover.state, lines);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_LT((lines[0].front() - approach).norm(), 1e-12);
  EXPECT_LT((lines[0].back() - point).norm(), 1e-12);
}

TEST(ReachTask, OutOfReachDrivesThenTurnsToFaceTheTargetThenMovesTheArm) {
  TaskHarness h;
  const Eigen::Vector3d point(3.2, 0.8, 0.45);
  const double tolerance = 0.01;
  ReachTask task(point, tolerance, 0.05, 0.3);
  const Vec5 q0 = h.arm_q;
  long last_drive = -1, last_base = -1, first_arm = -1;
  bool arm_moved_with_base = false, arc_while_driving = true;
  double yaw_at_drive_end = 0.0;
  Eigen::Vector2d at_drive_end = Eigen::Vector2d::Zero();
  const tasks::TaskResult r = h.run(task, 150.0, [&](const tasks::TaskResult&) {
    const long k = h.steps;
    const bool base = h.rover.commanded_twist.norm() > 0.0, arm = h.command.arm_q != q0;
    if (task.drives()) {
      last_drive = k;
      yaw_at_drive_end = h.rover.state.yaw;
      at_drive_end = h.rover.state.body.translation.head<2>();
      tasks::Polylines lines;
      task.overlays(h.model, h.rover.state, lines);
      arc_while_driving = arc_while_driving && lines.size() == 1 && lines[0].size() >= 2;
    }
    if (base) last_base = k;
    if (arm && first_arm < 0) first_arm = k;
    arm_moved_with_base = arm_moved_with_base || (arm && base);
  });
  ASSERT_EQ(r.status, TaskStatus::Done) << r.reason;
  EXPECT_EQ(task.repositions(), 1);
  EXPECT_LE(r.error_m, tolerance);
  EXPECT_NEAR(r.error_m, (h.rover.state.tool - point).norm(), 1e-12);
  // drive, then turn in place, then the arm: never the arm while the base moves
  ASSERT_GT(last_drive, 0);
  EXPECT_GT(last_base, last_drive);
  EXPECT_GT(first_arm, last_base);
  EXPECT_FALSE(arm_moved_with_base);
  EXPECT_TRUE(arc_while_driving);
  // the stand-off point is on the line from the start to the target (within the drive's 1.5 cm), the turn
  // in place from there, to face along that line (within the turn's 0.02 rad)
  const Eigen::Vector2d dir = point.head<2>().normalized(), end = h.rover.state.body.translation.head<2>();
  EXPECT_LT(std::fabs(dir.x() * at_drive_end.y() - dir.y() * at_drive_end.x()), 0.015 + 1e-3);
  EXPECT_LT((end - at_drive_end).norm(), 1e-3);
  EXPECT_GT(std::fabs(wrap_angle(h.rover.state.yaw - yaw_at_drive_end)), 0.02);
  EXPECT_LE(std::fabs(wrap_angle(h.rover.state.yaw - std::atan2(dir.y(), dir.x()))), 0.02);
  EXPECT_FALSE(task.drives());
}

TEST(ReachTask, WaitsUpToTwoSecondsForTheBaseToSettle) {
  TaskHarness h;
  ReachTask task(Eigen::Vector3d(0.75, 0.1, 0.2), 0.005, 0.05, 0.3);
  const Eigen::Vector3d rolling(0.03, 0.0, 0.0);  // faster than 0.02 m/s: the base has not settled
  h.rover.state.linear_velocity = rolling;
  double first_arm = -1.0;
  h.run(task, 10.0, [&](const tasks::TaskResult&) {
    if (first_arm < 0.0 && h.command.arm_q != Vec5::Zero()) first_arm = (h.steps - 1) * h.dt;
    h.rover.state.linear_velocity = rolling;
  });
  EXPECT_NEAR(first_arm, 2.0, h.dt + 1e-9);
}

TEST(ReachTask, OutOfReachEverywhereFailsWithTheGoalError) {
  TaskHarness h;
  const Eigen::Vector3d point(1.0, 0.0, 3.0);  // 2.5 m above the arm
  ReachTask task(point, 0.01, 0.05, 0.3);
  const tasks::TaskResult r = h.run(task, 200.0);
  ASSERT_EQ(r.status, TaskStatus::Failed);
  EXPECT_NE(std::string(r.reason), "");
  EXPECT_EQ(task.repositions(), 2);
  EXPECT_NEAR(r.error_m, (h.rover.state.tool - point).norm(), 1e-12);
  EXPECT_NEAR(task.error(h.rover.state), r.error_m, 1e-12);
}

}  // namespace
}  // namespace mobmanip::sim::test
