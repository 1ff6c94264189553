#pragma once
// The loads (internal): the reaction every structural joint transmits, the drive motors' torques, the
// wheels' contact forces and slip, read after each step from ODE's joint feedback (dJointSetFeedback).

#include <ode/ode.h>

#include <array>

#include "contacts.hpp"
#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "rover_builder.hpp"
#include "soil.hpp"

namespace mobmanip::sim::physics {

/// \brief Sets feedback on the rover's load joints (LoadJoint) and wheel axles at construction, and after
/// each step turns ODE's feedback (force f1 on the joint's first body, torque t1 about that body's centre
/// of mass) into the state's loads:
///   torque about the anchor a: t_a = t1 + (c1 - a) x f1, c1 the first body's centre of mass,
/// both rotated into the child link frame. The rover builder attaches every joint child first, so f1 is
/// the force on the child. The iterative solver leaves each step's reactions noisy (a standing rover's
/// wheel loads jitter by about 10 % from step to step), so the state gets them through a first-order
/// low-pass of time constant kLoadFilterTime, as a strain gauge of about 8 Hz bandwidth would read them.
/// Not copyable or movable: ODE points into its feedback storage.
class LoadStage {
 public:
  /// s, the time constant of the loads' low-pass
  static constexpr double kLoadFilterTime = 0.02;
  /// `dt`: s, the physics step.
  LoadStage(const RoverModel& model, const Rover& rover, double dt);
  LoadStage(const LoadStage&) = delete;
  LoadStage& operator=(const LoadStage&) = delete;

  /// Fills the state's loads, the wheels' contact forces (rigid contacts of `contacts` plus the soil's
  /// `soil` forces) and their slip on rigid ground; no allocation. Call after the solver step.
  void read(const ContactStage& contacts, const std::array<WheelSoil, kWheelCount>* soil, RoverState& s);

 private:
  struct Channel {
    dJointID joint = nullptr;  // null: the rover lacks it
    bool slider = false;
    int child_link = -1;                              // -1: the differential's bar (its body frame)
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // child frame
    dJointFeedback feedback{};
  };
  void attach(Channel& c, dJointID joint, bool slider, int child_link, const Eigen::Vector3d& axis);
  void read_channel(const Channel& c, JointLoad& out) const;
  void read_wheels(const ContactStage& contacts, const std::array<WheelSoil, kWheelCount>* soil, RoverState& s) const;

  const Rover& rover_;
  std::array<Channel, kLoadJointCount> joints_{};
  std::array<Channel, kWheelCount> wheels_{};
  std::array<double, kWheelCount> radius_{};  // m
  double alpha_;                              // the low-pass's weight of a new step
  bool filtered_ = false;                     // the state holds filtered loads
  RoverState raw_;                            // this step's unfiltered loads
};

}  // namespace mobmanip::sim::physics
