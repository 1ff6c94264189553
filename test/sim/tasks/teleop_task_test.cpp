// The <teleop> task with a scripted input device: the operator's twist through the inverse wheel model, the
// tool jogged in the arm frame, quit and duration; without a device it fails or refuses to start.

#include "tasks/teleop_task.hpp"

#include <gtest/gtest.h>
#include <linux/joystick.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "task_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

using tasks::TaskStatus;
using tasks::TeleopTask;

/// Keys typed between polls: script[i] arrives at the i-th poll.
class ScriptedDevice : public TeleopDevice {
 public:
  explicit ScriptedDevice(std::vector<std::string> script) : script_(std::move(script)) {}
  void poll(TeleopInput& input) override {
    if (polls_ < script_.size())
      for (char key : script_[polls_]) apply_teleop_key(key, input);
    ++polls_;
  }
  std::string name() const override { return "script"; }

 private:
  std::vector<std::string> script_;
  std::size_t polls_ = 0;
};

MissionTask teleop(double duration = 60.0, const std::string& device = "auto") {
  MissionTask t;
  t.type = MissionTask::Type::Teleop;
  t.name = "op";
  t.line = 7;
  t.duration = duration;
  t.speed = 0.4;
  t.rate = 0.6;
  t.device = device;
  return t;
}

TeleopTask scripted(const MissionTask& t, std::vector<std::string> script) {
  return TeleopTask(t, "/worlds/op.world", [script](const std::string&) {
    return std::unique_ptr<TeleopDevice>(std::make_unique<ScriptedDevice>(script));
  });
}

TEST(TeleopTask, FiveTimesForwardDrivesAtHalfTheFullSpeed) {
  TaskHarness h;
  TeleopTask task = scripted(teleop(), {"wwwww"});
  for (int k = 0; k < 50; ++k) ASSERT_EQ(h.step(task).status, TaskStatus::Running);
  // 0.5 of 0.4 m/s straight ahead: every wheel at v / r, steered straight
  for (std::size_t i = 0; i < h.command.wheel_rate.size(); ++i) {
    EXPECT_NEAR(h.command.wheel_rate[i], 0.5 * 0.4 / h.model.geometry.wheel_radius[i], 1e-12) << i;
    EXPECT_NEAR(h.command.steer[i], 0.0, 1e-12) << i;
  }
  EXPECT_NEAR(h.rover.state.body.translation.x(), 0.2 * 50 * h.dt, 1e-9);
  EXPECT_TRUE(task.real_time());
}

TEST(TeleopTask, TurningRollsTheMiddleWheelsAtOmegaBOverTwoR) {
  TaskHarness h;
  TeleopTask task = scripted(teleop(), {"aaa"});  // 0.3 of 0.6 rad/s, to the left
  h.step(task);
  for (double w : h.command.wheel_rate) EXPECT_EQ(w, 0.0);  // the steering turns first
  for (int k = 0; k < 100; ++k) h.step(task);
  const double omega = 0.3 * 0.6, b = h.model.geometry.b;
  // the middle wheels (2 and 5, unsteered) at (0, +-b/2): omega x p = (-+omega b / 2, 0)
  EXPECT_NEAR(h.command.wheel_rate[1], -omega * b / (2.0 * h.model.geometry.wheel_radius[1]), 1e-12);
  EXPECT_NEAR(h.command.wheel_rate[4], omega * b / (2.0 * h.model.geometry.wheel_radius[4]), 1e-12);
  EXPECT_NEAR(h.rover.commanded_twist.z(), omega, 1e-9);
  EXPECT_NEAR(h.rover.commanded_twist.head<2>().norm(), 0.0, 1e-9);
}

TEST(TeleopTask, JogsTheToolOneCentimetrePerKeyInTheArmFrame) {
  TaskHarness h;
  const Vec5 q0 = (Vec5() << 0.1, 0.6, -1.2, 0.5, 0.0).finished();
  h.place(2.0, 1.0, 0.8, q0);  // a turned body: the arm frame is not the world's
  TeleopTask task = scripted(teleop(), {"", "i", "", "u", std::string(100, 'i')});
  const Frame arm_world = h.rover.state.body * h.model.arm_base;
  std::vector<Eigen::Vector3d> targets;
  for (int k = 0; k < 5; ++k) {
    h.step(task);
    targets.push_back(task.tool_target());
    EXPECT_LT((tool_point(h.model, h.rover.state.body, h.command.arm_q) - targets.back()).norm(), 1e-4) << k;
  }
  const Eigen::Vector3d start = tool_point(h.model, h.rover.state.body, q0);
  EXPECT_LT((targets[0] - start).norm(), 1e-12);
  EXPECT_LT((targets[1] - (start + arm_world.rotation * Eigen::Vector3d(0.01, 0.0, 0.0))).norm(), 1e-12);
  EXPECT_LT((targets[3] - (targets[2] + arm_world.rotation * Eigen::Vector3d(0.0, 0.0, 0.01))).norm(), 1e-12);
  EXPECT_LT((targets[4] - targets[3]).norm(), 1e-12);  // a metre further is out of reach: the tool stays
}

// The right stick held fully forward (axis 4 at -32767: tool rate +1 along the arm frame's x, or the
// selected joint's rate +1 in joint mode, which button 2 switches to at the first poll when `joints`)
class Stick : public TeleopDevice {
 public:
  explicit Stick(bool joints) : joints_(joints) {}
  void poll(TeleopInput& input) override {
    if (joints_ && !input.joint_mode) apply_teleop_joystick_event(JS_EVENT_BUTTON, 2, 1, input);
    apply_teleop_joystick_event(JS_EVENT_AXIS, 4, -32767, input);
  }
  std::string name() const override { return "stick"; }

 private:
  bool joints_;
};

// the task on a harness with the arm at q0 and the stick held
TeleopTask stick_task(TaskHarness& h, const Vec5& q0, bool joints) {
  h.place(0.0, 0.0, 0.0, q0);
  return TeleopTask(teleop(), "/worlds/op.world",
                    [joints](const std::string&) { return std::make_unique<Stick>(joints); });
}

TEST(TeleopTask, TheRightStickMovesTheToolAtATenthOfAMetrePerSecond) {
  TaskHarness h;
  const Vec5 q0 = (Vec5() << 0.1, 0.6, -1.2, 0.5, 0.0).finished();
  TeleopTask task = stick_task(h, q0, false);
  for (int k = 0; k < 20; ++k) h.step(task);
  const Frame arm_world = h.rover.state.body * h.model.arm_base;
  const Eigen::Vector3d moved =
      arm_world.rotation.transpose() * (task.tool_target() - tool_point(h.model, h.rover.state.body, q0));
  EXPECT_LT((moved - Eigen::Vector3d(0.1 * 20 * h.dt, 0.0, 0.0)).norm(), 1e-12);  // 20 steps of 1 mm
}

// Joint mode: the selected joint turns by a degree per key within its limits, the others hold, and the tool
// target follows the tool (forward kinematics), so that tool mode goes on from where the joint left it.
TEST(TeleopTask, JointModeTurnsTheSelectedJointByADegreePerKey) {
  TaskHarness h;
  const Vec5 q0 = (Vec5() << 0.1, 0.6, -1.2, 0.5, 0.0).finished();
  h.place(1.0, -0.5, 0.4, q0);
  const double deg = 3.14159265358979323846 / 180.0;
  TeleopTask task = scripted(teleop(), {"mll", "iii", "k", "jjj", "i", std::string(400, 'k'), "mi"});
  std::vector<Vec5> q;
  std::vector<Eigen::Vector3d> targets;
  for (int k = 0; k < 7; ++k) {
    ASSERT_EQ(h.step(task).status, TaskStatus::Running);
    q.push_back(h.command.arm_q);
    targets.push_back(task.tool_target());
    const double tolerance = k < 6 ? 1e-12 : 1e-4;  // the joints' forward kinematics; the IK's tolerance
    EXPECT_LT((tool_point(h.model, h.rover.state.body, h.command.arm_q) - targets.back()).norm(), tolerance) << k;
  }
  EXPECT_EQ(q[0], q0);  // selecting moves nothing
  Vec5 expected = q0;
  expected[2] += 3.0 * deg;  // joint 3 (index 2): three degrees
  EXPECT_LT((q[1] - expected).cwiseAbs().maxCoeff(), 1e-15);
  expected[2] -= deg;
  EXPECT_LT((q[2] - expected).cwiseAbs().maxCoeff(), 1e-15);
  expected[4] += deg;  // three to the left of index 2 wraps to the last joint
  EXPECT_LT((q[4] - expected).cwiseAbs().maxCoeff(), 1e-15);
  expected[4] = h.model.arm.joint(4).lower;  // 400 degrees down: stops at the limit
  EXPECT_LT((q[5] - expected).cwiseAbs().maxCoeff(), 1e-15);
  // back in tool mode, i moves the tool 1 cm along the arm frame's x from where the joints left it
  const Frame arm_world = h.rover.state.body * h.model.arm_base;
  EXPECT_LT((targets[6] - (targets[5] + arm_world.rotation * Eigen::Vector3d(0.01, 0.0, 0.0))).norm(), 1e-12);
}

// A jog key and m typed within one control period: the jog of the mode it was typed in is not lost.
TEST(TeleopTask, AKeyAndTheModeSwitchInOnePollBothTakeEffect) {
  TaskHarness h;
  const Vec5 q0 = (Vec5() << 0.1, 0.6, -1.2, 0.5, 0.0).finished();
  h.place(0.5, 0.2, 0.3, q0);
  const double deg = 3.14159265358979323846 / 180.0;
  TeleopTask task = scripted(teleop(), {"im", "im"});
  const Frame arm_world = h.rover.state.body * h.model.arm_base;
  const Eigen::Vector3d start = tool_point(h.model, h.rover.state.body, q0);
  h.step(task);  // tool mode: 1 cm along x (to the IK's tolerance), then joint mode (the target is the tool)
  const Eigen::Vector3d jogged = tool_point(h.model, h.rover.state.body, h.command.arm_q);
  EXPECT_LT((jogged - (start + arm_world.rotation * Eigen::Vector3d(0.01, 0.0, 0.0))).norm(), 1e-4);
  EXPECT_LT((task.tool_target() - jogged).norm(), 1e-12);
  const Vec5 after_jog = h.command.arm_q;
  h.step(task);  // joint mode: joint 1 a degree, then tool mode
  Vec5 expected = after_jog;
  expected[0] += deg;
  EXPECT_LT((h.command.arm_q - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((tool_point(h.model, h.rover.state.body, h.command.arm_q) - task.tool_target()).norm(), 1e-12);
}

// The task tells the device how many arm joints there are (a viewer shows "no arm" for 0).
TEST(TeleopTask, TellsTheDeviceTheArmsJointCount) {
  struct Recorder : TeleopDevice {
    std::vector<int> seen;
    void poll(TeleopInput& input) override { seen.push_back(input.arm_joints); }
    std::string name() const override { return "recorder"; }
  };
  auto* recorder = new Recorder;
  std::unique_ptr<TeleopDevice> owned(recorder);
  TaskHarness h;
  TeleopTask task(teleop(), "/worlds/op.world", [&owned](const std::string&) { return std::move(owned); });
  h.step(task);
  h.step(task);
  EXPECT_EQ(recorder->seen, (std::vector<int>{5, 5}));
}

TEST(TeleopTask, InJointModeTheRightStickTurnsTheJointAtHalfARadianPerSecond) {
  TaskHarness h;
  const Vec5 q0 = (Vec5() << 0.1, 0.6, -1.2, 0.5, 0.0).finished();
  TeleopTask task = stick_task(h, q0, true);  // joint 1
  for (int k = 0; k < 20; ++k) h.step(task);
  Vec5 expected = q0;
  expected[0] += TeleopTask::kJointRate * 20 * h.dt;
  EXPECT_LT((h.command.arm_q - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TeleopTask, EndsWhenTheOperatorQuitsOrAfterItsDuration) {
  {
    TaskHarness h;
    TeleopTask task = scripted(teleop(), {"ww", "", "q"});
    EXPECT_EQ(h.step(task).status, TaskStatus::Running);
    EXPECT_EQ(h.step(task).status, TaskStatus::Running);
    EXPECT_EQ(h.step(task).status, TaskStatus::Done);
    for (double w : h.command.wheel_rate) EXPECT_EQ(w, 0.0);
    EXPECT_FALSE(task.real_time());  // the device closed
  }
  TaskHarness h;
  h.dt = 1.0 / 64.0;
  TeleopTask task = scripted(teleop(0.5), {"w"});
  long k = 0;
  while (h.step(task).status == TaskStatus::Running && k < 1000) ++k;
  EXPECT_EQ(k, 32);  // 0.5 s of 1/64 s periods
}

TEST(TeleopTask, WithoutADevice) {
  TaskHarness h;
  const auto none = [](const std::string&) { return std::unique_ptr<TeleopDevice>(); };
  TeleopTask skipped(teleop(60.0, "none"), "/worlds/op.world", none);  // skipped: failed at once
  h.command.wheel_rate.fill(1.0);
  const tasks::TaskResult r = h.step(skipped);
  EXPECT_EQ(r.status, TaskStatus::Failed);
  for (double w : h.command.wheel_rate) EXPECT_EQ(w, 0.0);
  EXPECT_FALSE(skipped.real_time());
  TeleopTask needed(teleop(60.0, "auto"), "/worlds/op.world", none);  // a device was asked for
  try {
    h.step(needed);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("/worlds/op.world:7: <teleop> 'op' needs an input device (device=\"auto\")", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace mobmanip::sim::test
