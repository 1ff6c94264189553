#pragma once
// The actuators (internal): wheel velocity motors, and position servos on the steering and arm joints,
// each an ODE joint motor (a target velocity reached with at most a force or torque).

#include <ode/ode.h>

#include <array>
#include <vector>

#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace mobmanip::sim::physics {

struct Rover;

/// The gains of a position servo.
struct ServoGains {
  double proportional = 0.0;    ///< 1/s: motor velocity per rad of error
  double integral = 0.0;        ///< 1/s^2: motor velocity per rad s of accumulated error
  double integral_limit = 0.3;  ///< rad/s: the most the integral term adds (anti-windup)
};

/// \brief The servo gains of a proportional gain: the integral gain gain^2 / 4 (critically damped),
/// which removes the steady-state error an iterative solver leaves when a joint carries a load (gravity on
/// the arm), its term capped at 0.3 rad/s.
ServoGains critically_damped_gains(double proportional);

/// What a servo asks of its joint motor this step.
struct MotorCommand {
  double velocity = 0.0;   ///< rad/s (m/s): the motor's target velocity
  double max_force = 0.0;  ///< N m (N): the most the motor may apply to reach it
};

/// \brief A position servo as a velocity motor:
///   v = qd_ff + kp e + ki I,  e = clamp(target, lower, upper) - q,  I = clamp(I + e dt, +-limit / ki),
/// v clamped to +-max_velocity, the motor's force to max_force.
struct ServoLaw {
  ServoGains gains;
  bool clamp_target = false;        ///< targets are clamped to [lower, upper]
  double lower = 0.0, upper = 0.0;  ///< rad, the joint's limits
  double max_velocity = 10.0;       ///< rad/s
  double max_force = 50.0;          ///< N m

  /// \brief The motor command for joint position `q` (rad) towards `target` (rad) with feed-forward rate
  /// `qd_ff` (rad/s), over a step of `dt` (s); `integral` (rad s) is the servo's accumulated error, updated.
  MotorCommand update(double q, double target, double qd_ff, double dt, double& integral) const;
};

/// \brief A drive motor's torque-speed line (a DC motor at full voltage, current limited at stall): at
/// rate w the motor gives at most stall (1 - w / no_load) driving in the direction of w, and at most the
/// stall torque braking against it (plugging: the line's other branch stall (1 + w / no_load) exceeds it).
/// no_load <= 0: a constant limit, the stall torque at any rate.
struct MotorLine {
  double stall = 0.0;    ///< N m, the torque at rest
  double no_load = 0.0;  ///< rad/s, the rate where the driving torque reaches 0; <= 0: no line
  /// N m, the most the motor may apply at rate `rate` (rad/s) to reach `target` (rad/s): the line's
  /// value in the direction the motor pushes (sign of target - rate), within [0, stall].
  double torque_limit(double rate, double target) const;
};

/// The servo of a joint: its limits (revolute ones bound the target), speed (else 10 rad/s) and effort
/// (else 50 N m) from the URDF, `gains` as given.
ServoLaw servo_law_for(const Joint& joint, const ServoGains& gains);

/// \brief The rover's actuators, applied each step before the collision: wheel motors at the commanded
/// rates with the wheels' effort as the stall torque of their MotorLine (RoverModel::wheel_no_load_speed), the steering
/// servos (steer_gain) and the arm servos (arm_gain). A wheel commanded to exactly 0 rad/s brakes: a position servo
/// (brake_gain, critically damped) holds the angle it had when the command became 0, so that the solver's residual does
/// not let it creep.
class Actuators {
 public:
  Actuators(const RoverModel& model, const RoverSpawn& spawn, const Rover& rover);

  /// Sets every motor for `command`, the joints at `joint_position` (rad or m, per model joint); no allocation.
  /// \pre command.arm_q has one value per arm joint, command.arm_qd as many or none (Simulation checks).
  void apply(const RoverCommand& command, const std::vector<double>& joint_position, double dt);
  /// The wheels whose brake holds them this step (commanded 0 rad/s, brake_gain > 0).
  const std::array<bool, kWheelCount>& braking() const { return braking_; }

 private:
  struct Servo {
    dJointID joint = nullptr;  // null: no such joint
    std::size_t index = 0;     // model joint
    ServoLaw law;
    double integral = 0.0;  // rad s
  };
  void drive(Servo& s, double q, double target, double qd_ff, double dt);
  void drive_wheel(std::size_t i, double rate, const std::vector<double>& joint_position, double dt);

  std::array<dJointID, kWheelCount> wheel_joint_{};
  std::array<MotorLine, kWheelCount> wheel_line_{};
  std::array<Servo, kWheelCount> brake_{};         // joint null: no brake
  std::array<bool, kWheelCount> braking_{};        // the brake holds brake_angle_
  std::array<double, kWheelCount> brake_angle_{};  // rad
  std::array<Servo, kWheelCount> steer_{};
  std::array<Servo, kMaxArmJoints> arm_{};
  std::size_t arm_count_ = 0;  // the arm's joints
};

}  // namespace mobmanip::sim::physics
