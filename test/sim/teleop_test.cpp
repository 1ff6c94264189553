// Teleoperation: key and joystick mappings, and the mission's <teleop> task without a device.

#include "mobmanip/sim/teleop.hpp"

#include <gtest/gtest.h>
#include <linux/joystick.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

TEST(Teleop, KeysDriveTurnStopJogAndQuit) {
  TeleopInput in;
  for (int i = 0; i < 3; ++i) apply_teleop_key('w', in);
  EXPECT_NEAR(in.forward, 0.3, 1e-12);
  for (int i = 0; i < 20; ++i) apply_teleop_key('w', in);
  EXPECT_DOUBLE_EQ(in.forward, 1.0);  // capped
  apply_teleop_key('a', in);
  apply_teleop_key('D', in);  // the left arrow (after ESC [)
  EXPECT_NEAR(in.turn, 0.2, 1e-12);
  apply_teleop_key('d', in);
  EXPECT_NEAR(in.turn, 0.1, 1e-12);
  apply_teleop_key(' ', in);
  EXPECT_EQ(in.forward, 0.0);
  EXPECT_EQ(in.turn, 0.0);
  apply_teleop_key('i', in);
  apply_teleop_key('l', in);
  apply_teleop_key('u', in);
  EXPECT_TRUE(in.tool_step.isApprox(Eigen::Vector3d(0.01, -0.01, 0.01)));
  EXPECT_FALSE(in.quit);
  apply_teleop_key('q', in);
  EXPECT_TRUE(in.quit);
}

TEST(Teleop, JoystickAxesAndButtons) {
  TeleopInput in;
  apply_teleop_joystick_event(JS_EVENT_AXIS, 1, -32767, in);  // left stick fully up
  EXPECT_DOUBLE_EQ(in.forward, 1.0);
  apply_teleop_joystick_event(JS_EVENT_AXIS, 0, 16384, in);  // half right
  EXPECT_NEAR(in.turn, -0.5, 1e-3);
  apply_teleop_joystick_event(JS_EVENT_AXIS | JS_EVENT_INIT, 0, 1000, in);  // inside the dead band
  EXPECT_EQ(in.turn, 0.0);
  apply_teleop_joystick_event(JS_EVENT_AXIS, 5, 32767, in);  // right trigger pressed: tool up
  EXPECT_DOUBLE_EQ(in.tool_rate.z(), 1.0);
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 0, 1, in);
  EXPECT_EQ(in.forward, 0.0);
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 1, 0, in);  // released: nothing
  EXPECT_FALSE(in.quit);
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 1, 1, in);
  EXPECT_TRUE(in.quit);
}

// m switches the arm keys to one joint at a time: i / k turn it by a degree, j / l select another
TEST(Teleop, JointModeKeysTurnAndSelectTheJoint) {
  TeleopInput in;
  apply_teleop_key('m', in);
  EXPECT_TRUE(in.joint_mode);
  for (char k : std::string("iiikluo")) apply_teleop_key(k, in);
  EXPECT_NEAR(in.joint_step, 2.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_EQ(in.joint, 1);
  EXPECT_EQ(in.tool_step, Eigen::Vector3d::Zero());  // no tool motion in joint mode (u / o: nothing)
  apply_teleop_key('j', in);
  apply_teleop_key('j', in);
  EXPECT_EQ(in.joint, -1);    // the task wraps it into the arm's joints
  apply_teleop_key('w', in);  // the drive keys are the same in both modes
  EXPECT_NEAR(in.forward, 0.1, 1e-12);
  apply_teleop_key('m', in);
  apply_teleop_key('i', in);
  EXPECT_FALSE(in.joint_mode);
  EXPECT_TRUE(in.tool_step.isApprox(Eigen::Vector3d(0.01, 0.0, 0.0)));
  // the gamepad: button 2 switches, the shoulder buttons 4 / 5 select
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 2, 1, in);
  EXPECT_TRUE(in.joint_mode);
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 5, 1, in);
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 5, 1, in);
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 4, 1, in);
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 4, 0, in);  // released: nothing
  EXPECT_EQ(in.joint, 0);
  apply_teleop_joystick_event(JS_EVENT_BUTTON, 2, 1, in);
  EXPECT_FALSE(in.joint_mode);
}

// a device that replays a fixed list of events on its first poll, and nothing after
class ScriptedDevice : public TeleopDevice {
 public:
  ScriptedDevice(std::string name, std::vector<char> keys, std::vector<std::array<int, 3>> joystick)
      : name_(std::move(name)), keys_(std::move(keys)), joystick_(std::move(joystick)) {}
  void poll(TeleopInput& input) override {
    ++polls;
    for (char k : keys_) apply_teleop_key(k, input);
    for (const auto& e : joystick_) apply_teleop_joystick_event(e[0], e[1], e[2], input);
    keys_.clear();
    joystick_.clear();
  }
  std::string name() const override { return name_; }
  int polls = 0;

 private:
  std::string name_;
  std::vector<char> keys_;
  std::vector<std::array<int, 3>> joystick_;
};

TEST(Teleop, CombinedDevicePollsEachInOrderIntoOneInput) {
  // the keys slow down twice (-0.2), then the stick, polled after them, sets full speed: in the other
  // order the keys would leave 0.8
  auto keys = std::make_unique<ScriptedDevice>("viewer keyboard", std::vector<char>{'a', 'i', 's', 's'},
                                               std::vector<std::array<int, 3>>{});
  // the stick fully up, then the tool up on the right trigger
  auto stick = std::make_unique<ScriptedDevice>(
      "joystick /dev/input/js0", std::vector<char>{},
      std::vector<std::array<int, 3>>{{JS_EVENT_AXIS, 1, -32767}, {JS_EVENT_AXIS, 5, 32767}});
  ScriptedDevice *k = keys.get(), *j = stick.get();
  std::vector<std::unique_ptr<TeleopDevice>> devices;
  devices.push_back(std::move(keys));
  devices.push_back(std::move(stick));
  CombinedTeleopDevice both(std::move(devices));
  EXPECT_EQ(both.name(), "viewer keyboard + joystick /dev/input/js0");
  TeleopInput in;
  both.poll(in);
  EXPECT_EQ(k->polls, 1);
  EXPECT_EQ(j->polls, 1);
  EXPECT_DOUBLE_EQ(in.forward, 1.0);                                // the stick's, after the keys'
  EXPECT_NEAR(in.turn, 0.1, 1e-12);                                 // the key's
  EXPECT_TRUE(in.tool_step.isApprox(Eigen::Vector3d(0.01, 0, 0)));  // the key's jog
  EXPECT_DOUBLE_EQ(in.tool_rate.z(), 1.0);                          // the trigger's
  apply_teleop_key('s', in);  // a key after the stick changes the speed the stick set
  EXPECT_NEAR(in.forward, 0.9, 1e-12);
  both.poll(in);  // nothing new from either
  EXPECT_EQ(k->polls, 2);
  EXPECT_NEAR(in.forward, 0.9, 1e-12);
}

TEST(Teleop, TaskWithoutADeviceEndsAtOnceNotReached) {
  RunOptions o;
  o.world_path = temp_file("teleop.world", "<world duration=\"30\"><rover urdf=\"" + source_path("urdf/rover.urdf") +
                                               "\"/><ground/><mission><teleop name=\"op\" device=\"none\"/>"
                                               "<wait duration=\"0.5\"/></mission></world>");
  const RunSummary s = run_simulation(o);
  EXPECT_EQ(s.outcome, Outcome::Completed);
  ASSERT_EQ(s.goals.size(), 2u);
  EXPECT_EQ(s.goals[0].name, "op");
  EXPECT_FALSE(s.goals[0].reached);
  EXPECT_LT(s.sim_time_s, 1.0);
}

}  // namespace
}  // namespace mobmanip::sim::test
