// What the mission tasks share (tasks/motion.cpp): the arm's IK, started from the closed form for an arm of
// the paper's family, against the same call on the same arm treated as a general five-joint chain.

#include "tasks/motion.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

// Tool points of random in-limit configurations (arm frame), each solved once from the stretched arm
// (q = 0) without restarts, as a task's first step would; with the tool axis of the configuration too.
struct Counts {
  int ok = 0, false_success = 0;
};

Counts solve_all(const RoverModel& model, bool with_axis) {
  std::mt19937_64 rng(7);
  Counts c;
  for (int k = 0; k < 300; ++k) {
    Vec5 q_true;
    for (int i = 0; i < 5; ++i) {
      std::uniform_real_distribution<double> u(model.arm.joint(i).lower, model.arm.joint(i).upper);
      q_true[i] = u(rng);
    }
    const Frame tool = model.arm.tool_pose(q_true);
    const Eigen::Vector3d axis = tool.rotation.col(2);
    Vec5 q;
    if (!tasks::arm_ik(model, tool.translation, Vec5::Zero(), q, false, with_axis ? &axis : nullptr)) continue;
    const Frame got = model.arm.tool_pose(q);
    const bool meets = (got.translation - tool.translation).norm() <= 2e-5 &&
                       (!with_axis || got.rotation.col(2).dot(axis) >= 1.0 - 1e-8) && model.arm.within_limits(q);
    ++(meets ? c.ok : c.false_success);
  }
  return c;
}

TEST(ArmIk, APaperFamilyArmIsSolvedFromItsClosedForm) {
  const RoverModel& paper = rover_model();
  ASSERT_TRUE(paper.arm_closed_form.has_value());
  RoverModel general = paper;  // the same chain, solved as any five-joint arm
  general.arm_closed_form.reset();
  for (const bool with_axis : {false, true}) {
    const Counts closed = solve_all(paper, with_axis), iterative = solve_all(general, with_axis);
    std::printf("%s: closed form %d / 300, iterative %d / 300\n", with_axis ? "position + axis" : "position", closed.ok,
                iterative.ok);
    EXPECT_EQ(closed.false_success, 0);
    EXPECT_EQ(iterative.false_success, 0);
    EXPECT_EQ(closed.ok, 300) << "every reachable point, in one call from the stretched arm";
    EXPECT_LT(iterative.ok, closed.ok);
  }
}

}  // namespace
}  // namespace mobmanip::sim::test
