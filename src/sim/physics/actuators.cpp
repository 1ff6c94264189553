// The actuators: wheel motors and position servos.

#include "actuators.hpp"

#include <algorithm>

#include "rover_builder.hpp"

namespace mobmanip::sim::physics {

ServoGains critically_damped_gains(double proportional) {
  return ServoGains{proportional, 0.25 * proportional * proportional, 0.3};
}

MotorCommand ServoLaw::update(double q, double target, double qd_ff, double dt, double& integral) const {
  if (clamp_target) target = std::clamp(target, lower, upper);
  const double e = target - q;
  const double ki = gains.integral, cap = gains.integral_limit;
  integral = std::clamp(integral + e * dt, -cap / ki, cap / ki);
  const double v = qd_ff + gains.proportional * e + ki * integral;
  return MotorCommand{std::clamp(v, -max_velocity, max_velocity), max_force};
}

double MotorLine::torque_limit(double rate, double target) const {
  if (no_load <= 0.0) return stall;
  const double pushing = target >= rate ? rate : -rate;  // the rate along the direction the motor pushes
  return stall * std::clamp(1.0 - pushing / no_load, 0.0, 1.0);
}

ServoLaw servo_law_for(const Joint& joint, const ServoGains& gains) {
  ServoLaw law;
  law.gains = gains;
  law.clamp_target = joint.type == JointType::Revolute && joint.upper > joint.lower;
  law.lower = joint.lower;
  law.upper = joint.upper;
  law.max_velocity = joint.velocity > 0.0 ? joint.velocity : 10.0;
  law.max_force = joint.effort > 0.0 ? joint.effort : 50.0;
  return law;
}

Actuators::Actuators(const RoverModel& model, const RoverSpawn& spawn, const Rover& rover) {
  const ServoGains steer_gains = critically_damped_gains(spawn.steer_gain);
  const ServoGains arm_gains = critically_damped_gains(spawn.arm_gain);
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    wheel_joint_[i] = rover.wheel_joint[i];
    const auto wj = static_cast<std::size_t>(model.wheel_joints[i]);
    wheel_line_[i] = MotorLine{model.joints[wj].effort, model.wheel_no_load_speed};
    if (spawn.brake_gain > 0.0) {
      brake_[i].joint = rover.wheel_joint[i];
      brake_[i].index = wj;
      brake_[i].law = servo_law_for(model.joints[wj], critically_damped_gains(spawn.brake_gain));
    }
    if (!rover.steer_joint[i]) continue;
    steer_[i].joint = rover.steer_joint[i];
    steer_[i].index = static_cast<std::size_t>(model.steer_joints[i]);
    steer_[i].law = servo_law_for(model.joints[steer_[i].index], steer_gains);
  }
  arm_count_ = model.arm_joints.size();
  for (std::size_t i = 0; i < arm_count_; ++i) {
    const int ji = model.arm_joints[i];
    if (!rover.joint_ids[static_cast<std::size_t>(ji)]) continue;
    arm_[i].joint = rover.joint_ids[static_cast<std::size_t>(ji)];
    arm_[i].index = static_cast<std::size_t>(ji);
    arm_[i].law = servo_law_for(model.joints[arm_[i].index], arm_gains);
  }
}

void Actuators::drive(Servo& s, double q, double target, double qd_ff, double dt) {
  const MotorCommand m = s.law.update(q, target, qd_ff, dt, s.integral);
  dJointSetHingeParam(s.joint, dParamVel, m.velocity);
  dJointSetHingeParam(s.joint, dParamFMax, m.max_force);
}

void Actuators::drive_wheel(std::size_t i, double rate, const std::vector<double>& joint_position, double dt) {
  Servo& b = brake_[i];
  const auto set_motor = [&](double velocity) {
    const double now = dJointGetHingeAngleRate(wheel_joint_[i]);
    dJointSetHingeParam(wheel_joint_[i], dParamVel, velocity);
    dJointSetHingeParam(wheel_joint_[i], dParamFMax, wheel_line_[i].torque_limit(now, velocity));
  };
  if (rate != 0.0 || !b.joint) {
    braking_[i] = false;
    set_motor(rate);
    return;
  }
  const double q = joint_position[b.index];
  if (!braking_[i]) {  // the command just became 0: hold here
    braking_[i] = true;
    brake_angle_[i] = q;
    b.integral = 0.0;
  }
  set_motor(b.law.update(q, brake_angle_[i], 0.0, dt, b.integral).velocity);
}

void Actuators::apply(const RoverCommand& command, const std::vector<double>& joint_position, double dt) {
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    drive_wheel(i, command.wheel_rate[i], joint_position, dt);
    Servo& s = steer_[i];
    if (s.joint) drive(s, joint_position[s.index], command.steer[i], 0.0, dt);
  }
  const bool feed_forward = command.arm_qd.size() > 0;
  for (std::size_t i = 0; i < arm_count_; ++i) {
    Servo& s = arm_[i];
    const auto k = static_cast<Eigen::Index>(i);
    if (s.joint) drive(s, joint_position[s.index], command.arm_q[k], feed_forward ? command.arm_qd[k] : 0.0, dt);
  }
}

}  // namespace mobmanip::sim::physics
