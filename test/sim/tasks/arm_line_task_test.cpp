// The <arm_line> task: the commanded tool path stays on the line, the end is reached, a tool that leaves
// the line fails the task; in the arm, body and world frames, with and without a start point.

#include "tasks/arm_line_task.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

using tasks::ArmLineTask;
using tasks::TaskStatus;

// worlds/arm_line.world: the arm's start and the end of its line (arm frame)
const Vec5 kStart = (Vec5() << -28.647890, 34.377468, -68.754935, 17.188734, 0.0).finished() * kDegToRad;
const Eigen::Vector3d kEnd(0.568987, -0.010839, 0.269231);

MissionTask line_task(const Eigen::Vector3d& to, TaskFrame frame, double speed = 0.05, double tolerance = 0.005) {
  MissionTask t;
  t.type = MissionTask::Type::ArmLine;
  t.point = to;
  t.frame = frame;
  t.speed = speed;
  t.tolerance = tolerance;
  return t;
}

// the arm-frame point of the arm at q
Eigen::Vector3d arm_tool(const RoverModel& model, const Vec5& q) {
  return model.arm.tool_pose(q).translation;
}

struct Followed {
  tasks::TaskResult result;
  std::vector<Eigen::Vector3d> commanded;  // arm frame: the tool of the commanded joints, every step
  long steps = 0;
};

template <class OnStep>
Followed follow(TaskHarness& h, ArmLineTask& task, OnStep on_step) {
  Followed f;
  f.result = h.run(task, 120.0, [&](const tasks::TaskResult& r) {
    f.commanded.push_back(arm_tool(h.model, h.command.arm_q));
    for (double w : h.command.wheel_rate) EXPECT_EQ(w, 0.0);
    on_step(r);
  });
  f.steps = h.steps;
  return f;
}
Followed follow(TaskHarness& h, ArmLineTask& task) {
  return follow(h, task, [](const tasks::TaskResult&) {});
}

double peak_speed(const std::vector<Eigen::Vector3d>& path, double dt) {
  double peak = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) peak = std::max(peak, (path[i] - path[i - 1]).norm() / dt);
  return peak;
}

TEST(ArmLineTask, InTheArmFramePlannedOnTheLineToItsEnd) {
  TaskHarness h;
  h.place(0.0, 0.0, 0.0, kStart);
  const Eigen::Vector3d from = arm_tool(h.model, kStart);
  const double tol = 0.005, speed = 0.05;
  ArmLineTask task(line_task(kEnd, TaskFrame::Arm, speed, tol));
  const Followed f = follow(h, task);
  ASSERT_EQ(f.result.status, TaskStatus::Done) << f.result.reason;
  EXPECT_TRUE(task.planned());
  double worst = 0.0;
  for (const Eigen::Vector3d& p : f.commanded) worst = std::max(worst, distance_to_segment(p, from, kEnd));
  EXPECT_LT(worst, tol);
  EXPECT_LT((f.commanded.back() - kEnd).norm(), tol);
  EXPECT_LE(f.result.error_m, tol);
  EXPECT_LE(peak_speed(f.commanded, h.dt), speed * 1.01);
  // at most the peak speed the whole way: no sooner than L / v, then 0.5 s holding the end
  EXPECT_GE(f.steps * h.dt, (kEnd - from).norm() / speed + 0.5);
}

TEST(ArmLineTask, InTheWorldFrameSolvedStepByStepWithAMinimumJerkLaw) {
  TaskHarness h;
  h.place(1.0, -2.0, 0.7, kStart);
  const Frame arm_world = h.rover.state.body * h.model.arm_base;
  const Eigen::Vector3d from = arm_world.rotation * arm_tool(h.model, kStart) + arm_world.translation;
  const Eigen::Vector3d to = arm_world.rotation * kEnd + arm_world.translation;
  const double tol = 0.005, speed = 0.04;
  ArmLineTask task(line_task(to, TaskFrame::World, speed, tol));
  std::vector<Eigen::Vector3d> targets;
  std::vector<Vec5> q, qd;
  const Followed f = follow(h, task, [&](const tasks::TaskResult&) {
    targets.push_back(task.tool_target());
    q.push_back(h.command.arm_q);
    qd.push_back(h.command.arm_qd);
  });
  ASSERT_EQ(f.result.status, TaskStatus::Done) << f.result.reason;
  EXPECT_FALSE(task.planned());
  for (const Eigen::Vector3d& p : targets) EXPECT_LT(distance_to_segment(p, from, to), 1e-12);
  double worst = 0.0;
  for (const Eigen::Vector3d& p : f.commanded)
    worst = std::max(worst, distance_to_segment(p, arm_tool(h.model, kStart), kEnd));
  EXPECT_LT(worst, tol);
  EXPECT_LT((targets.back() - to).norm(), 1e-12);
  // minimum jerk over T = 1.875 L / v peaks at exactly v; the end held 0.5 s after T
  const double T = 1.875 * (to - from).norm() / speed;
  EXPECT_NEAR(peak_speed(targets, h.dt), speed, 0.002 * speed);
  EXPECT_NEAR(f.steps * h.dt, T + 0.5, 3.0 * h.dt);
  // the feed-forward rate of each step is the next step's solution's difference
  const auto line_steps = static_cast<std::size_t>(T / h.dt) - 1;
  for (std::size_t k = 0; k + 1 < line_steps; ++k) EXPECT_LT((qd[k] - (q[k + 1] - q[k]) / h.dt).norm(), 1e-9) << k;
}

TEST(ArmLineTask, FromAStartPointInTheBodyFrameFirstMovesThereThenFollowsTheLine) {
  TaskHarness h;
  h.place(0.0, 0.0, 0.0, kStart);
  // body frame = the arm frame moved by the arm base (no rotation on this rover)
  ASSERT_TRUE(h.model.arm_base.rotation.isIdentity(1e-12));
  const Eigen::Vector3d from_arm(0.45, 0.1, 0.2), to_arm(0.5, -0.1, 0.3);
  MissionTask t = line_task(to_arm + h.model.arm_base.translation, TaskFrame::Body);
  t.from = from_arm + h.model.arm_base.translation;
  t.has_from = true;
  const Frame arm_world = h.rover.state.body * h.model.arm_base;
  const Eigen::Vector3d from_world = arm_world.rotation * from_arm + arm_world.translation;
  ArmLineTask task(t);
  long line_start = -1;  // the first step whose target is not the start point: the line's
  const Followed f = follow(h, task, [&](const tasks::TaskResult&) {
    if (line_start < 0 && (task.tool_target() - from_world).norm() > 1e-12) line_start = h.steps - 1;
  });
  ASSERT_EQ(f.result.status, TaskStatus::Done) << f.result.reason;
  ASSERT_GT(line_start, 0);
  EXPECT_LT((f.commanded[static_cast<std::size_t>(line_start) - 1] - from_arm).norm(), 1e-4);  // at the start
  for (std::size_t k = static_cast<std::size_t>(line_start); k < f.commanded.size(); ++k)
    EXPECT_LT(distance_to_segment(f.commanded[k], from_arm, to_arm), 0.005) << k;
  EXPECT_LT((f.commanded.back() - to_arm).norm(), 0.005);
}

TEST(ArmLineTask, AStartPointOutOfReachFailsAtOnce) {
  TaskHarness h;
  h.place(0.0, 0.0, 0.0, kStart);
  MissionTask t = line_task(kEnd, TaskFrame::Arm);
  t.from = Eigen::Vector3d(2.0, 0.0, 0.0);
  t.has_from = true;
  ArmLineTask task(t);
  const tasks::TaskResult r = h.step(task);
  EXPECT_EQ(r.status, TaskStatus::Failed);
  EXPECT_NE(std::string(r.reason), "");
  EXPECT_EQ(h.command.arm_q, kStart);
}

TEST(ArmLineTask, AToolThatLeavesTheLineOnTheWayFailsIt) {
  TaskHarness h;
  h.place(0.0, 0.0, 0.0, kStart);
  const Eigen::Vector3d from = arm_tool(h.model, kStart);
  // the measured tool 1 cm off the commanded one, across the line, over the middle third of the way (the
  // arm frame at the world's orientation here): the end is reached, the way was not followed
  const Eigen::Vector3d across = (kEnd - from).unitOrthogonal() * 0.01;
  ArmLineTask task(line_task(kEnd, TaskFrame::Arm, 0.05, 0.005));
  ASSERT_TRUE(h.rover.state.body.rotation.isIdentity(1e-12) && h.model.arm_base.rotation.isIdentity(1e-12));
  const Followed f = follow(h, task, [&](const tasks::TaskResult&) {
    const double along = (arm_tool(h.model, h.command.arm_q) - from).dot(kEnd - from) / (kEnd - from).squaredNorm();
    if (along > 1.0 / 3.0 && along < 2.0 / 3.0) h.rover.state.tool += across;
  });
  EXPECT_EQ(f.result.status, TaskStatus::Failed);
  EXPECT_NEAR(f.result.error_m, 0.01, 1e-3);
  EXPECT_LT((f.commanded.back() - kEnd).norm(), 0.005);
}

TEST(ArmLineTask, AToolShortOfTheEndFailsIt) {
  TaskHarness h;
  h.place(0.0, 0.0, 0.0, kStart);
  const Eigen::Vector3d from = arm_tool(h.model, kStart);
  // the measured tool 1 cm behind the commanded one along the line once at its end: on the way, short of it
  const Eigen::Vector3d back = -(kEnd - from).normalized() * 0.01;
  ArmLineTask task(line_task(kEnd, TaskFrame::Arm, 0.05, 0.005));
  const Followed f = follow(h, task, [&](const tasks::TaskResult&) {
    if ((arm_tool(h.model, h.command.arm_q) - kEnd).norm() < 1e-3) h.rover.state.tool += back;
  });
  EXPECT_EQ(f.result.status, TaskStatus::Failed);
  EXPECT_LT(f.result.error_m, 0.005);  // the deviation from the segment: small
}

}  // namespace
}  // namespace mobmanip::sim::test
