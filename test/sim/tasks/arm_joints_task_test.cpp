// The <arm_joints> task: a minimum-jerk joint move as slow as half the joints' speed limits need.

#include "tasks/arm_joints_task.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

const Vec5 kFrom = (Vec5() << 0.0, 0.3, -0.6, 0.2, 0.0).finished();
const Vec5 kTo = (Vec5() << -0.5, 0.6, -1.2, 0.3, 0.4).finished();

// the move's duration from the URDF's joint speed limits: a minimum-jerk move of dq over T peaks at
// 1.875 dq / T, kept within half the limit; 0.5 s at least
double expected_duration(const RoverModel& model, const Vec5& from, const Vec5& to) {
  double t = 0.5;
  for (int i = 0; i < 5; ++i)
    t = std::max(t, 1.875 * std::fabs(to[i] - from[i]) / (0.5 * model.arm.joint(i).max_velocity));
  return t;
}

struct Recorded {
  std::vector<Vec5> q, qd;
  long done_step = -1;
};

Recorded run_move(TaskHarness& h, const Vec5& goal) {
  Recorded rec;
  tasks::ArmJointsTask task(goal);
  for (long k = 0; k < 2000 && rec.done_step < 0; ++k) {
    const tasks::TaskResult r = h.step(task);
    rec.q.push_back(h.command.arm_q);
    rec.qd.push_back(h.command.arm_qd);
    for (double w : h.command.wheel_rate) EXPECT_EQ(w, 0.0);
    if (r.status == tasks::TaskStatus::Done) rec.done_step = k;
  }
  return rec;
}

TEST(ArmJointsTask, MinimumJerkFromTheCommandedJointsToTheGoal) {
  TaskHarness h;
  h.dt = 1.0 / 64.0;  // exact sample times
  h.place(0.0, 0.0, 0.0, kFrom);
  const double T = expected_duration(h.model, kFrom, kTo);
  ASSERT_GT(T, 0.5) << "the test wants a move the speed limits slow down";
  const Recorded rec = run_move(h, kTo);
  ASSERT_GE(rec.done_step, 0);
  // s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5: s(0) = 0, s(1/2) = 1/2, s(1) = 1, zero rate at both ends
  EXPECT_LT((rec.q.front() - kFrom).norm(), 1e-12);
  EXPECT_LT(rec.qd.front().norm(), 1e-12);
  const auto at = [&](double t) { return static_cast<std::size_t>(std::lround(t / h.dt)); };
  const double t_half = h.dt * std::floor(0.5 * T / h.dt);  // the sample at or before T / 2
  const double tau = t_half / T, s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
  EXPECT_LT((rec.q[at(t_half)] - (kFrom + s * (kTo - kFrom))).norm(), 1e-9);
  const std::size_t end = at(h.dt * std::ceil(T / h.dt));
  EXPECT_LT((rec.q[end] - kTo).norm(), 1e-12);
  EXPECT_LT(rec.qd[end].norm(), 1e-12);
  // the peak rate of each joint: 1.875 dq / T, half the limit for the slowest joint
  for (int i = 0; i < 5; ++i) {
    double peak = 0.0;
    for (const Vec5& v : rec.qd) peak = std::max(peak, std::fabs(v[i]));
    EXPECT_NEAR(peak, 1.875 * std::fabs(kTo[i] - kFrom[i]) / T, 2e-3 * std::fabs(kTo[i] - kFrom[i]) / T + 1e-12) << i;
    EXPECT_LE(peak, 0.5 * h.model.arm.joint(i).max_velocity + 1e-9) << i;
  }
  // done 0.3 s after the end of the move, the goal held
  EXPECT_NEAR(rec.done_step * h.dt, h.dt * std::floor((T + 0.3) / h.dt) + h.dt, h.dt + 1e-9);
  EXPECT_LT((h.arm_q - kTo).norm(), 1e-12);
}

TEST(ArmJointsTask, ShortMoveTakesHalfASecond) {
  TaskHarness h;
  h.dt = 1.0 / 64.0;
  h.place(0.0, 0.0, 0.0, kFrom);
  Vec5 goal = kFrom;
  goal[4] += 0.01;
  const Recorded rec = run_move(h, goal);
  // 0.5 s move + 0.3 s: done at the first step after 0.8 s
  EXPECT_EQ(rec.done_step, std::lround(0.8 / h.dt) + 1);
  EXPECT_LT((rec.q[std::lround(0.25 / h.dt)] - 0.5 * (kFrom + goal)).norm(), 1e-12);
}

}  // namespace
}  // namespace mobmanip::sim::test
