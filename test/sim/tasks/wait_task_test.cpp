// The <wait> task: wheels stopped, arm held, done after exactly its duration.

#include "tasks/wait_task.hpp"

#include <gtest/gtest.h>

#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

// The step at which the task reports done, counted from its first step (0), or -1.
long done_step(TaskHarness& h, tasks::WaitTask& wait, long max_steps) {
  for (long k = 0; k < max_steps; ++k) {
    const tasks::TaskResult r = h.step(wait);
    if (r.status == tasks::TaskStatus::Done) return k;
    EXPECT_EQ(r.status, tasks::TaskStatus::Running) << "step " << k;
  }
  return -1;
}

TEST(WaitTask, DoneAfterExactlyItsDuration) {
  // a control period that binary fractions represent exactly: the duration is a whole number of periods
  for (const double duration : {0.0, 1.0 / 64.0, 1.5, 7.25}) {
    TaskHarness h;
    h.dt = 1.0 / 64.0;
    tasks::WaitTask wait(duration);
    EXPECT_EQ(done_step(h, wait, 1000), std::lround(duration / h.dt)) << "duration " << duration;
  }
}

// At 100 Hz the task's clock, a sum of 0.01 s periods, may round below a whole number of periods and
// cost one more step: never earlier than its duration, never a period later.
TEST(WaitTask, AtTheRealControlRateDoneWithinAPeriodOfItsDuration) {
  TaskHarness h;  // 100 Hz
  for (const double duration : {0.3, 1.0, 2.37}) {
    tasks::WaitTask wait(duration);
    const long k = done_step(h, wait, 1000);
    EXPECT_GE(k * h.dt, duration - 1e-9) << duration;
    EXPECT_LE(k * h.dt, duration + h.dt + 1e-9) << duration;
  }
}

TEST(WaitTask, StopsTheWheelsAndHoldsTheArm) {
  TaskHarness h;
  const Vec5 q = (Vec5() << 0.1, 0.4, -0.8, 0.3, 0.2).finished();
  h.place(0.0, 0.0, 0.0, q);
  h.command.wheel_rate.fill(3.0);  // a previous task drove
  h.command.steer.fill(0.2);
  tasks::WaitTask wait(0.5);
  for (int k = 0; k < 10; ++k) {
    h.step(wait);
    for (std::size_t i = 0; i < h.command.wheel_rate.size(); ++i) EXPECT_EQ(h.command.wheel_rate[i], 0.0);
    EXPECT_EQ(h.command.arm_q, q);
    EXPECT_EQ(h.command.arm_qd, Vec5::Zero());
  }
  EXPECT_NEAR(h.rover.state.body.translation.head<2>().norm(), 0.0, 1e-12);  // the body did not move
  EXPECT_FALSE(wait.drives());
}

}  // namespace
}  // namespace mobmanip::sim::test
