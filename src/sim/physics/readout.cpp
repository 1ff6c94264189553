// The state readout: continuous joint positions, the RoverState.

#include "readout.hpp"

#include <algorithm>
#include <cmath>

#include "mobmanip/angles.hpp"
#include "ode_convert.hpp"

namespace mobmanip::sim::physics {
namespace {

std::size_t idx(int i) {
  return static_cast<std::size_t>(i);
}

}  // namespace

double wrapped_angle_step(double angle, double previous) {
  return wrap_angle(angle - previous);  // the step between two readings in [-pi, pi): the shorter way round
}

JointTracker::JointTracker(const RoverModel& model, const Rover& rover)
    : model_(model), rover_(rover), unwrapped_(model.joints.size(), 0.0), previous_(model.joints.size(), 0.0) {
  for (std::size_t j = 0; j < unwrapped_.size(); ++j)
    if (rover.joint_ids[j]) unwrapped_[j] = rover.joint_initial[j];
}

void JointTracker::update() {
  for (std::size_t j = 0; j < rover_.joint_ids.size(); ++j) {
    const dJointID id = rover_.joint_ids[j];
    if (!id) continue;
    if (model_.joints[j].type == JointType::Prismatic) {
      unwrapped_[j] = dJointGetSliderPosition(id);
      continue;
    }
    const double a = dJointGetHingeAngle(id);
    unwrapped_[j] += wrapped_angle_step(a, previous_[j]);
    previous_[j] = a;
  }
}

double JointTracker::rate(int j) const {
  const dJointID id = rover_.joint_ids[idx(j)];
  if (!id) return 0.0;
  return model_.joints[idx(j)].type == JointType::Prismatic ? dJointGetSliderPositionRate(id)
                                                            : dJointGetHingeAngleRate(id);
}

StateReadout::StateReadout(const RoverModel& model, const Rover& rover, const PhysicsSettings& physics)
    : model_(model),
      rover_(rover),
      dt_(physics.dt),
      sloped_(physics.slope != 0.0),
      level_(slope_rotation(physics)),
      joints_(model, rover) {}

void StateReadout::read(const WheelContacts& contacts, long step_count, RoverState& s) {
  joints_.update();
  const std::vector<double>& q = joints_.positions();
  s.time = step_count * dt_;
  s.body = rover_.link_pose(0);
  const Eigen::Vector3d rpy = roll_pitch_yaw(s.body.rotation);
  s.roll = rpy.x();
  s.pitch = rpy.y();
  s.yaw = rpy.z();
  if (sloped_) {  // on a slope: roll and pitch against the tilted gravity; yaw stays the heading on the ground
    const Eigen::Vector3d level_rpy = roll_pitch_yaw(level_ * s.body.rotation);
    s.roll = level_rpy.x();
    s.pitch = level_rpy.y();
  }
  const dBodyID rb = rover_.bodies[idx(rover_.root_body)].id;
  dVector3 v;
  dBodyGetPointVel(rb, s.body.translation.x(), s.body.translation.y(), s.body.translation.z(), v);
  s.linear_velocity = to_eigen(v);
  s.angular_velocity = to_eigen(dBodyGetAngularVel(rb));
  read_wheels(contacts, step_count, s);
  for (std::size_t side = 0; side < 2; ++side) {
    const int rj = model_.rocker_joints[side], bj = model_.bogie_joints[side];
    s.rocker[side] = rj >= 0 ? q[idx(rj)] : 0.0;
    s.bogie[side] = bj >= 0 ? q[idx(bj)] : 0.0;
  }
  s.arm_q.resize(static_cast<Eigen::Index>(model_.arm_joints.size()));
  for (std::size_t i = 0; i < model_.arm_joints.size(); ++i)
    s.arm_q[static_cast<Eigen::Index>(i)] = q[idx(model_.arm_joints[i])];
  s.tool = model_.tool_link >= 0 ? rover_.link_pose(model_.tool_link).translation : s.body.translation;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (const auto& b : rover_.bodies) {
    com += b.mass * to_eigen(dBodyGetPosition(b.id));
    mass += b.mass;
  }
  s.com = com / mass;
  s.contacts = contacts.contacts;
}

void StateReadout::read_wheels(const WheelContacts& contacts, long step_count, RoverState& s) {
  const std::vector<double>& q = joints_.positions();
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const auto wj = idx(model_.wheel_joints[i]);
    s.wheel_rate[i] = dJointGetHingeAngleRate(rover_.wheel_joint[i]);
    s.wheel_angle[i] = q[wj];
    s.steer[i] = model_.steer_joints[i] >= 0 ? q[idx(model_.steer_joints[i])] : 0.0;
    s.wheel_centre[i] = rover_.link_pose(model_.joints[wj].child_link).translation;
    // a wheel counts as in contact if it touched within the last 0.1 s (contacts flicker on rough ground)
    if (contacts.touch[i]) {
      wheel_last_touch_[i] = s.time;
      s.wheel_ground[i] = contacts.point[i];
    }
    s.wheel_contact[i] = step_count > 0 && s.time - wheel_last_touch_[i] <= 0.1;
    if (!s.wheel_contact[i])
      s.wheel_ground[i] = s.wheel_centre[i] - model_.geometry.wheel_radius[i] * Eigen::Vector3d::UnitZ();
  }
}

void link_motion(const Rover& rover, int link, Eigen::Matrix3d& rotation, Eigen::Vector3d& velocity,
                 Eigen::Vector3d& omega) {
  const Frame pose = rover.link_pose(link);
  const dBodyID b = rover.bodies[idx(rover.link_body[idx(link)])].id;
  dVector3 v;
  dBodyGetPointVel(b, pose.translation.x(), pose.translation.y(), pose.translation.z(), v);
  rotation = pose.rotation;
  velocity = to_eigen(v);
  omega = to_eigen(dBodyGetAngularVel(b));
}

bool bodies_finite(const Rover& rover) {
  for (const auto& b : rover.bodies) {
    const dReal* p = dBodyGetPosition(b.id);
    const dReal* v = dBodyGetLinearVel(b.id);
    const dReal* w = dBodyGetAngularVel(b.id);
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(p[i]) || !std::isfinite(v[i]) || !std::isfinite(w[i])) return false;
  }
  return true;
}

void max_body_speeds(const Rover& rover, double& linear, double& angular) {
  linear = angular = 0.0;
  for (const auto& b : rover.bodies) {
    linear = std::max(linear, to_eigen(dBodyGetLinearVel(b.id)).norm());
    if (!b.wheel) angular = std::max(angular, to_eigen(dBodyGetAngularVel(b.id)).norm());
  }
}

}  // namespace mobmanip::sim::physics
