#pragma once
// The <teleop> task: an operator drives the base and jogs the tool from a joystick or the keyboard.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "mobmanip/sim/teleop.hpp"
#include "mobmanip/sim/world.hpp"
#include "task.hpp"

namespace mobmanip::sim::tasks {

/// \brief The paper's gamepad (docs/world-format.md, teleop): the operator's body twist (forward at `speed`
/// times the stick, turning at `rate` times the stick) goes through the inverse wheel model, the wheels
/// waiting for the steering; the tool target (arm frame) moves by the jog steps and 0.1 m/s times the
/// tool rates, through the position IK (out of reach: it stays); in joint mode (TeleopInput::joint_mode) the
/// selected joint turns by the joint steps and kJointRate times the tool rate's x, within its limits, and
/// the tool target follows the tool. Done after `duration` or when the operator
/// quits. The device opens at the task's first step: without one (device="none") the task fails at once;
/// an auto, joystick or keyboard device that does not open is an input error naming the world's line.
class TeleopTask : public Task {
 public:
  /// Opens a device of a kind (TeleopDevice::open by default), null when there is none.
  using Opener = std::function<std::unique_ptr<TeleopDevice>(const std::string& kind)>;

  /// `task`: name, line, duration, speed, rate, device; `world_path` names the file in messages.
  TeleopTask(const MissionTask& task, std::string world_path, Opener open = &TeleopDevice::open);

  /// \throws InputError when a device is needed and none opens.
  void start(TaskContext& ctx) override;
  TaskResult step(TaskContext& ctx) override;
  void advance(double dt) override { time_ += dt; }
  /// True while a device is open.
  bool real_time() const override { return device_ != nullptr; }
  Eigen::Vector3d tool_target() const override { return tool_target_; }

  /// rad/s, the selected joint's rate at a full stick in joint mode
  static constexpr double kJointRate = 0.5;

 private:
  void jog_tool(TaskContext& ctx);
  void turn_joint(TaskContext& ctx);

  MissionTask task_;
  std::string world_path_;
  Opener open_;
  std::unique_ptr<TeleopDevice> device_;
  TeleopInput input_;
  Eigen::Vector3d jog_target_ = Eigen::Vector3d::Zero();  // m, arm frame
  Eigen::Vector3d tool_target_ = Eigen::Vector3d::Constant(kNaN);
  double time_ = 0.0;  // s
};

}  // namespace mobmanip::sim::tasks
