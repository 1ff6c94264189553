#pragma once
/// \file
/// \brief The control loop every run uses, rover_sim's and the tests' alike: the controller at the
/// world's control rate, then one physics step.

#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace mobmanip::sim {

/// \brief Steps a simulation under a controller. The controller runs on step 0 and every
/// `round(1 / (control_rate dt))` steps after it; the simulation holds its last command in between.
class ControlLoop {
 public:
  /// The first command holds the arm where the simulation starts it.
  ControlLoop(Simulation& sim, Controller& controller);

  /// \brief Calls the controller when it is due, then advances the physics by one step.
  /// \return True when the controller ran before this step.
  bool step();

  long steps() const { return steps_; }
  long control_every() const { return control_every_; }
  /// s, wall time spent in Simulation::step() so far
  double physics_wall_s() const { return physics_wall_s_; }

 private:
  Simulation& sim_;
  Controller& controller_;
  RoverCommand command_;
  long control_every_ = 1, steps_ = 0;
  double physics_wall_s_ = 0.0;
};

}  // namespace mobmanip::sim
