// The mission's sequencer (MissionController) against the kinematic rover: tasks in order, each with its own
// clock and time budget, the arm's commanded joints carried from one task to the next.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "mobmanip/sim/controller.hpp"
#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

struct Mission {
  TaskHarness h;
  MissionController controller;
  double time = 0.0;  // s, of the next control step

  /// `edit` changes the world before the mission starts (e.g. what the world format does not offer).
  explicit Mission(const std::string& tasks, const std::function<void(WorldDescription&)>& edit = {}) {
    WorldDescription world = world_from_text(rover_line() + "<ground/><mission>" + tasks + "</mission>");
    if (edit) edit(world);
    controller.start(h.model, world);
  }
  void step() {
    controller.update(h.rover.state, h.command);
    h.rover.apply(h.command, h.dt);
    time += h.dt;
  }
  // s, the time of the control step that ended goal `n` (0-based), or -1
  double until_goal(std::size_t n, double max_time) {
    while (controller.goals().size() <= n && time < max_time) step();
    return controller.goals().size() > n ? time - h.dt : -1.0;
  }
};

TEST(MissionSequencer, RunsTheTasksInOrderEachOnItsOwnClock) {
  Mission m("<wait name=\"a\" duration=\"1\"/><wait name=\"b\" duration=\"0.5\"/><wait name=\"c\" duration=\"0.25\"/>");
  // each wait ends its duration after the step that ended the one before (the first: after the first step)
  EXPECT_NEAR(m.until_goal(0, 10.0), 1.0, 1e-9);
  EXPECT_NEAR(m.until_goal(1, 10.0), 1.5, m.h.dt + 1e-9);
  EXPECT_NEAR(m.until_goal(2, 10.0), 1.75, 2.0 * m.h.dt + 1e-9);
  EXPECT_TRUE(m.controller.finished());
  const std::vector<GoalReport> goals = m.controller.goals();
  ASSERT_EQ(goals.size(), 3u);
  EXPECT_EQ(goals[0].name, "a");
  EXPECT_EQ(goals[1].name, "b");
  EXPECT_EQ(goals[2].name, "c");
  for (const GoalReport& g : goals) EXPECT_TRUE(g.reached);
  EXPECT_TRUE(m.controller.tool_target().array().isNaN().all());
}

TEST(MissionSequencer, EveryTaskHasItsOwnTimeout) {
  // a 1 s wait (its budget 2 s), then drives that cannot arrive: each fails after its own budget
  Mission m(
      "<wait name=\"w\" duration=\"1\"/><drive_to name=\"far\" position=\"100 0\" timeout=\"5\"/>"
      "<turn_in_place name=\"turn\" heading_deg=\"90\" timeout=\"0.5\"/>");
  EXPECT_NEAR(m.until_goal(0, 60.0), 1.0, 1e-9);
  EXPECT_NEAR(m.until_goal(1, 60.0), 1.0 + 5.0, 2.0 * m.h.dt);
  EXPECT_NEAR(m.until_goal(2, 60.0), 6.0 + 0.5, 2.0 * m.h.dt);
  const std::vector<GoalReport> goals = m.controller.goals();
  ASSERT_EQ(goals.size(), 3u);
  EXPECT_FALSE(goals[1].reached);
  EXPECT_FALSE(goals[2].reached);
  // the drive's error: the distance left, from where the body stopped
  EXPECT_NEAR(goals[1].error_m, 100.0 - m.h.rover.state.body.translation.x(), 0.05);
}

TEST(MissionSequencer, TheArmHoldsWhereTheLastTaskLeftIt) {
  Mission m("<arm_joints name=\"j\" q_deg=\"10 40 -60 20 5\"/><wait name=\"w\" duration=\"1\"/>");
  const Vec5 goal = (Vec5() << 10.0, 40.0, -60.0, 20.0, 5.0).finished() * kDegToRad;
  m.until_goal(0, 30.0);
  for (int k = 0; k < 50; ++k) {
    m.step();
    EXPECT_LT((m.h.command.arm_q - goal).norm(), 1e-12);
    EXPECT_EQ(m.h.command.arm_qd, Vec5::Zero());
  }
}

TEST(MissionSequencer, ATaskCutShortLeavesTheArmHeldNotMoving) {
  // a joint move of 1.2 rad (at least 1.875 * 1.2 / 0.75 = 3 s at half the joints' 1.5 rad/s) cut at 0.5 s
  // (arm_joints has no timeout attribute: the budget is set here)
  Mission m("<arm_joints name=\"j\" q_deg=\"0 68.75 0 0 0\"/><wait name=\"w\" duration=\"1\"/>",
            [](WorldDescription& w) { w.mission[0].timeout = 0.5; });
  m.until_goal(0, 30.0);
  ASSERT_FALSE(m.controller.goals()[0].reached);
  const Vec5 cut = m.h.command.arm_q;
  EXPECT_GT(cut[1], 0.0);
  EXPECT_LT(cut[1], 0.5);
  for (int k = 0; k < 50; ++k) {
    m.step();
    EXPECT_EQ(m.h.command.arm_q, cut);
    EXPECT_EQ(m.h.command.arm_qd, Vec5::Zero());
  }
}

TEST(MissionSequencer, DrivingOnlyWhileADriveRolls) {
  Mission m("<wait name=\"w\" duration=\"0.5\"/><drive_to name=\"d\" position=\"1 0\"/>");
  bool drove_while_waiting = false;
  while (m.controller.goals().empty()) {
    m.step();
    drove_while_waiting = drove_while_waiting || m.controller.driving();
  }
  EXPECT_FALSE(drove_while_waiting);
  bool drove = false;
  while (!m.controller.finished() && m.time < 30.0) {
    m.step();
    drove = drove || m.controller.driving();
  }
  EXPECT_TRUE(drove);
  EXPECT_FALSE(m.controller.driving());
  ASSERT_EQ(m.controller.goals().size(), 2u);
  EXPECT_TRUE(m.controller.goals()[1].reached);
}

}  // namespace
}  // namespace mobmanip::sim::test
