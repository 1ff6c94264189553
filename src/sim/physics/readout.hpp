#pragma once
// The state readout (internal): joint positions tracked continuously across +-pi, and the RoverState the
// controller sees, from the rover's bodies and joints and the step's contacts.

#include <ode/ode.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "contacts.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "rover_builder.hpp"

namespace mobmanip::sim::physics {

/// `angle - previous` wrapped into [-pi, pi) (rad, mobmanip::wrap_angle): the step of a hinge angle that ODE reports in
/// (-pi, pi].
double wrapped_angle_step(double angle, double previous);

/// \brief The position of every moving joint, continuous: hinges accumulate their wrapped steps (a wheel's
/// angle grows past pi), sliders read their position. Starts at the spawn positions (joint_initial).
class JointTracker {
 public:
  JointTracker(const RoverModel& model, const Rover& rover);
  /// Reads every joint after a step; no allocation.
  void update();
  /// rad or m, per model joint (0 for joints merged into a body).
  const std::vector<double>& positions() const { return unwrapped_; }
  /// rad/s or m/s, of model joint j (0 for a joint merged into a body).
  double rate(int j) const;

 private:
  const RoverModel& model_;
  const Rover& rover_;
  std::vector<double> unwrapped_, previous_;  // previous: ODE's last hinge angle
};

/// \brief Fills the RoverState from the rover each step. On a slope (physics.slope) roll and pitch are
/// measured against the tilted gravity; a wheel counts as in contact if it touched within the last 0.1 s.
class StateReadout {
 public:
  StateReadout(const RoverModel& model, const Rover& rover, const PhysicsSettings& physics);
  /// Tracks the joints, then fills `s` for the state after `step_count` steps; no allocation.
  void read(const WheelContacts& contacts, long step_count, RoverState& s);
  const JointTracker& joints() const { return joints_; }

 private:
  void read_wheels(const WheelContacts& contacts, long step_count, RoverState& s);

  const RoverModel& model_;
  const Rover& rover_;
  double dt_;
  bool sloped_;
  Eigen::Matrix3d level_;  // simulated frame -> level frame of the slope
  JointTracker joints_;
  std::array<double, kWheelCount> wheel_last_touch_{};  // s, sim time of each wheel's last contact
};

/// \brief The motion of model link `link`: its world rotation, the world velocity of its origin (m/s) and
/// its body's world angular velocity (rad/s).
void link_motion(const Rover& rover, int link, Eigen::Matrix3d& rotation, Eigen::Vector3d& velocity,
                 Eigen::Vector3d& omega);
/// True while every body's pose and velocity is finite.
bool bodies_finite(const Rover& rover);
/// Largest |linear velocity| (m/s) over the rover's bodies, and |angular velocity| (rad/s) over those
/// that are not wheels (wheels spin by design).
void max_body_speeds(const Rover& rover, double& linear, double& angular);

}  // namespace mobmanip::sim::physics
