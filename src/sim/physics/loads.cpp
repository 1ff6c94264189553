// The loads: joint reactions, motor torques, wheel contact forces and slip from ODE's joint feedback.

#include "loads.hpp"

#include <algorithm>
#include <cmath>

#include "ode_convert.hpp"

namespace mobmanip::sim::physics {
namespace {

// the differential's bar hinge: the one hinge on the bar (its rods are double-ball joints)
dJointID bar_hinge(dBodyID bar) {
  if (!bar) return nullptr;
  for (int k = 0; k < dBodyGetNumJoints(bar); ++k) {
    dJointID j = dBodyGetJoint(bar, k);
    if (dJointGetType(j) == dJointTypeHinge) return j;
  }
  return nullptr;
}

constexpr double kSlipSpeed = 0.02;  // m/s: below this for both speeds the slip is 0 (a braked wheel's jitter)

// (r w - v) / max(|r w|, |v|)
double slip_ratio(double rim, double v) {
  const double m = std::max(std::fabs(rim), std::fabs(v));
  return m < kSlipSpeed ? 0.0 : (rim - v) / m;
}

}  // namespace

LoadStage::LoadStage(const RoverModel& model, const Rover& rover, double dt)
    : rover_(rover), alpha_(dt / (kLoadFilterTime + dt)) {
  const auto model_joint = [&](Channel& c, int j) {
    if (j < 0 || !rover.joint_ids[static_cast<std::size_t>(j)]) return;
    const Joint& mj = model.joints[static_cast<std::size_t>(j)];
    attach(c, rover.joint_ids[static_cast<std::size_t>(j)], mj.type == JointType::Prismatic, mj.child_link, mj.axis);
  };
  const auto slot = [&](LoadJoint k, int offset = 0) -> Channel& {
    return joints_[static_cast<std::size_t>(static_cast<int>(k) + offset)];
  };
  for (int s = 0; s < 2; ++s) {
    model_joint(slot(LoadJoint::RockerLeft, s), model.rocker_joints[static_cast<std::size_t>(s)]);
    model_joint(slot(LoadJoint::BogieLeft, s), model.bogie_joints[static_cast<std::size_t>(s)]);
  }
  if (dJointID h = bar_hinge(rover.diff_bar))
    attach(slot(LoadJoint::Differential), h, false, -1, Eigen::Vector3d::UnitX());
  constexpr std::size_t kSteerWheel[4] = {0, 2, 3, 5};  // wheels 1, 3, 4, 6
  for (int k = 0; k < 4; ++k) model_joint(slot(LoadJoint::Steer1, k), model.steer_joints[kSteerWheel[k]]);
  for (std::size_t k = 0; k < model.arm_joints.size() && k < static_cast<std::size_t>(kMaxArmJoints); ++k)
    model_joint(slot(LoadJoint::Arm1, static_cast<int>(k)), model.arm_joints[k]);
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    model_joint(wheels_[i], model.wheel_joints[i]);
    radius_[i] = model.geometry.wheel_radius[i];
  }
}

void LoadStage::attach(Channel& c, dJointID joint, bool slider, int child_link, const Eigen::Vector3d& axis) {
  c.joint = joint;
  c.slider = slider;
  c.child_link = child_link;
  c.axis = axis.normalized();
  dJointSetFeedback(joint, &c.feedback);
}

void LoadStage::read_channel(const Channel& c, JointLoad& out) const {
  out.present = c.joint != nullptr;
  if (!out.present) return;
  const dBodyID child = dJointGetBody(c.joint, 0);
  const Eigen::Vector3d com = to_eigen(dBodyGetPosition(child));
  const Eigen::Matrix3d to_child = c.child_link >= 0 ? rover_.link_pose(c.child_link).rotation.transpose()
                                                     : to_eigen_rotation(dBodyGetRotation(child)).transpose();
  Eigen::Vector3d anchor;
  if (c.slider) {
    anchor = c.child_link >= 0 ? rover_.link_pose(c.child_link).translation : com;
  } else {
    dVector3 a;
    dJointGetHingeAnchor(c.joint, a);
    anchor = to_eigen(a);
  }
  const Eigen::Vector3d f = to_eigen(c.feedback.f1);
  out.force = to_child * f;
  out.torque = to_child * (to_eigen(c.feedback.t1) + (com - anchor).cross(f));
  out.axis = c.axis;
}

void LoadStage::read_wheels(const ContactStage& contacts, const std::array<WheelSoil, kWheelCount>* soil,
                            RoverState& s) const {
  std::array<Eigen::Vector3d, kWheelCount> normal_dir{};  // the first contact's normal of each wheel
  std::array<bool, kWheelCount> touched{};
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    s.wheel_contact_force[i].setZero();
    s.wheel_normal_force[i] = 0.0;
  }
  for (int k = 0; k < contacts.wheel_feedback_count(); ++k) {
    const WheelContactFeedback& c = contacts.wheel_feedback()[k];
    const auto i = static_cast<std::size_t>(c.wheel);
    const Eigen::Vector3d f = c.force();
    s.wheel_contact_force[i] += f;
    s.wheel_normal_force[i] += f.dot(c.normal);
    if (!touched[i]) normal_dir[i] = c.normal;
    touched[i] = true;
  }
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    JointLoad axle;
    read_channel(wheels_[i], axle);
    s.wheel_motor_torque[i] = axle.present ? axle.axial_torque() : 0.0;
    if (soil && (*soil)[i].on_soil) {
      s.wheel_contact_force[i] += (*soil)[i].force;
      s.wheel_normal_force[i] += (*soil)[i].normal;
      continue;  // the soil stage's slip stands
    }
    if (!touched[i] || !wheels_[i].joint) {
      s.wheel_slip[i] = 0.0;
      continue;
    }
    // rolling without slip moves the centre at r w (a x n): a the axle, n the contact normal
    dVector3 a;
    dJointGetHingeAxis(wheels_[i].joint, a);
    const Eigen::Vector3d forward = to_eigen(a).cross(normal_dir[i]);
    const dBodyID wheel = dJointGetBody(wheels_[i].joint, 0);
    const double v = forward.norm() > 1e-6 ? to_eigen(dBodyGetLinearVel(wheel)).dot(forward.normalized()) : 0.0;
    s.wheel_slip[i] = slip_ratio(radius_[i] * dJointGetHingeAngleRate(wheels_[i].joint), v);
  }
}

void LoadStage::read(const ContactStage& contacts, const std::array<WheelSoil, kWheelCount>* soil, RoverState& s) {
  // raw_ holds this step's reactions; the state gets them low-passed (the first read as they are)
  for (std::size_t k = 0; k < joints_.size(); ++k) read_channel(joints_[k], raw_.joint_loads[k]);
  read_wheels(contacts, soil, raw_);
  const double a = filtered_ ? alpha_ : 1.0;
  filtered_ = true;
  const auto blend = [a](auto& state, const auto& raw) { state += a * (raw - state); };
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    JointLoad& l = s.joint_loads[k];
    const JointLoad& r = raw_.joint_loads[k];
    l.present = r.present;
    l.axis = r.axis;
    blend(l.force, r.force);
    blend(l.torque, r.torque);
  }
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    blend(s.wheel_motor_torque[i], raw_.wheel_motor_torque[i]);
    blend(s.wheel_normal_force[i], raw_.wheel_normal_force[i]);
    blend(s.wheel_contact_force[i], raw_.wheel_contact_force[i]);
    if (!soil || !(*soil)[i].on_soil) s.wheel_slip[i] = raw_.wheel_slip[i];
  }
}

}  // namespace mobmanip::sim::physics
