#pragma once
/// \file
/// \brief Teleoperation input, as in the paper's gamepad: a Linux joystick (/dev/input/js*) when one is
/// present, else the keyboard of the terminal on stdin (under the live viewer: the window's keys, with a
/// joystick beside them when one is present). Used by the mission's `<teleop>` task.
///
/// Joystick (the Linux joystick API): axis 1 (left stick up/down) drives forward and back, axis 0 (left
/// stick left/right) turns, axes 3 and 4 (right stick) jog the tool in the arm frame's x and y, axes 2 and 5
/// (triggers) down and up; button 0 stops, button 1 ends the task, button 2 switches the arm between tool
/// and joint mode; in joint mode axis 4 (right stick up/down) turns the selected joint, buttons 4 / 5
/// (the shoulder buttons) select the previous / next joint, and axis 3 and the triggers do nothing.
/// Keyboard: w / s (or up / down arrows) speed up and slow down by a tenth of the full speed, a / d (or left /
/// right) turn more left / right, space stops; i / k, j / l, u / o jog the tool 1 cm in x, y, z of the
/// arm frame; m switches the arm between tool and joint mode, in which i / k turn the selected joint by
/// +-1 degree, j / l select the previous / next joint and u / o do nothing; q ends the task. On a rover
/// without an arm the tool and joint keys do nothing.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace mobmanip::sim {

/// What the operator asks for. Drive values are fractions of the task's full speed and turn rate.
struct TeleopInput {
  double forward = 0.0;                                 ///< -1 .. 1, of the full speed
  double turn = 0.0;                                    ///< -1 .. 1, of the full turn rate, > 0 left
  Eigen::Vector3d tool_rate = Eigen::Vector3d::Zero();  ///< -1 .. 1 per axis, of the full tool speed (joystick)
  Eigen::Vector3d tool_step = Eigen::Vector3d::Zero();  ///< m, tool displacement requested since the last poll
  /// The arm's mode: false, the tool moves in the arm frame through the IK (tool_step, tool_rate); true,
  /// one joint at a time (joint_step, and tool_rate.x() as the joint's rate)
  bool joint_mode = false;
  int joint = 0;            ///< the selected arm joint, from 0 (the task wraps it into the arm's joints)
  double joint_step = 0.0;  ///< rad, turn of the selected joint requested since the last poll
  bool quit = false;
  /// Written by the teleop task before each poll, for devices that show it: the arm's joints (0: the rover
  /// has no arm; -1: not known). A key of one mode and `m` in the same poll both take effect: the task
  /// applies a pending tool_step and a pending joint_step whatever the mode is after the poll.
  int arm_joints = -1;
};

/// A source of operator input.
class TeleopDevice {
 public:
  virtual ~TeleopDevice() = default;
  /// Reads what arrived since the last call (never blocks) into `input`.
  virtual void poll(TeleopInput& input) = 0;
  /// "joystick /dev/input/js0" or "keyboard".
  virtual std::string name() const = 0;

  /// Opens a device: `kind` is auto (a joystick if one opens, else the keyboard when stdin is a terminal),
  /// joystick, keyboard or none. Returns null when there is none.
  static std::unique_ptr<TeleopDevice> open(const std::string& kind);
};

/// \brief A device that reads another one it does not own (which must outlive it): how a run hands the
/// teleop task an input source the caller keeps, such as the live viewer's keyboard (RunOptions::teleop_device).
class BorrowedTeleopDevice : public TeleopDevice {
 public:
  explicit BorrowedTeleopDevice(TeleopDevice& device) : device_(device) {}
  void poll(TeleopInput& input) override { device_.poll(input); }
  std::string name() const override { return device_.name(); }

 private:
  TeleopDevice& device_;
};

/// \brief Several devices read as one: each is polled in turn into the same input, so that the live
/// viewer's keys and a gamepad drive together (a stick sets the speed it points at, a key then changes it).
class CombinedTeleopDevice : public TeleopDevice {
 public:
  /// `devices`: polled in this order (none null).
  explicit CombinedTeleopDevice(std::vector<std::unique_ptr<TeleopDevice>> devices);
  void poll(TeleopInput& input) override;
  /// The devices' names joined by " + " ("viewer keyboard + joystick /dev/input/js0").
  std::string name() const override;

 private:
  std::vector<std::unique_ptr<TeleopDevice>> devices_;
};

/// Why open(kind) finds no device, in words for a message ("no joystick at /dev/input/js0..3 and stdin
/// is not a terminal").
std::string teleop_unavailable_reason(const std::string& kind);

/// Applies one key (a byte; arrow keys arrive as 'A'..'D' after ESC '[') to `input`.
void apply_teleop_key(char key, TeleopInput& input);
/// Applies one Linux joystick event (type: 1 button, 2 axis; value -32767 .. 32767) to `input`.
void apply_teleop_joystick_event(int type, int number, int value, TeleopInput& input);

}  // namespace mobmanip::sim
