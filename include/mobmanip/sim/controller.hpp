#pragma once
/// \file
/// \brief The controller interface of the simulator, and the mission controller that runs a world's
/// <mission> with libmobmanip only (ICR + Ackermann steering, wheel inverse kinematics, arm IK).
///
/// A controller sees the rover's state and writes actuator commands at the control rate (world
/// `<rover control_rate>`, 100 Hz by default); the simulation holds the last command in between.
/// Plug in your own by deriving from Controller and passing it to run_simulation() (RunOptions::controller);
/// examples/custom_controller.cpp shows one.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/teleop.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::sim {

/// The result of one mission goal, for the summary.
struct GoalReport {
  std::string name;
  bool reached = false;
  double error_m = std::numeric_limits<double>::quiet_NaN();  ///< m; NaN when the goal has no distance
};

/// \brief What the simulator asks of a controller.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Called once before the first update, with the model as simulated (after --set overrides).
  virtual void start(const RoverModel& model, const WorldDescription& world) {
    (void)model;
    (void)world;
  }
  /// Called at the control rate: read `state`, write `command` (it holds the previous command).
  virtual void update(const RoverState& state, RoverCommand& command) = 0;
  /// True once the controller has nothing left to do; the run then ends as `completed`.
  virtual bool finished() const { return false; }
  /// True while the controller wants the base to move (the stuck detector watches only then).
  virtual bool driving() const { return false; }
  /// True while the run should keep pace with the wall clock (an operator in the loop).
  virtual bool real_time() const { return false; }
  /// The commanded tool point in the world (m), NaN when there is none; for telemetry.
  virtual Eigen::Vector3d tool_target() const {
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  /// The goals so far, in mission order (the summary's `goals`).
  virtual std::vector<GoalReport> goals() const { return {}; }
  /// Polylines (world frame, m) for the renderer to draw over the scene, e.g. the planned path; called at
  /// the frame rate only, when frames are written.
  virtual void overlays(std::vector<std::vector<Eigen::Vector3d>>& lines) const { lines.clear(); }
};

/// \brief Runs the tasks of a world's <mission> in order (docs/world-format.md, "mission").
///
/// - drive_to: each control step solves the ICR circle from the current pose to the goal (solve_icr),
///   steers with icr_steering (Ackermann) at a speed ramped up and down (acceleration 0.5 m/s^2), and
///   first turns in place when the goal is more than 90 deg off the heading. The wheels wait until the
///   steering has reached its angles. Reached when the reference point is within `tolerance`.
/// - turn_in_place: point_turn at a rate proportional to the heading error, capped at `rate`.
/// - arm_line: the tool point follows the segment from -> to (arm DH frame 0, body frame or world) with a
///   minimum-jerk time law; each step solves the position IK seeded with the last solution, and the joint
///   servos get the solution and its rate as feed-forward.
/// - arm_joints: a minimum-jerk joint-space move.
/// - reach: if the position IK of the world point (through the measured body pose) converges, a joint move
///   to that solution, then closed-loop re-solving until the tool is within `tolerance`; otherwise the base
///   drives to a stand-off point in front of the target, turns to face it, and tries again (twice at most).
/// - wait: wheels stopped, arm held.
/// - teleop: an operator drives (body twist through the inverse wheel model) and jogs the tool (position IK)
///   from a joystick or the keyboard (teleop.hpp), in real time; ends after `duration` or on quit; without
///   an input device it ends at once, not reached.
class MissionController : public Controller {
 public:
  MissionController();
  /// `teleop_device`: what <teleop> tasks read instead of opening a joystick or the terminal (it must
  /// outlive the controller); null = TeleopDevice::open.
  explicit MissionController(TeleopDevice* teleop_device);
  ~MissionController() override;
  void start(const RoverModel& model, const WorldDescription& world) override;
  void update(const RoverState& state, RoverCommand& command) override;
  bool finished() const override;
  bool driving() const override;
  bool real_time() const override;
  Eigen::Vector3d tool_target() const override;
  std::vector<GoalReport> goals() const override;
  /// The ICR arc being driven (from the current pose to the goal), or the arm's line.
  void overlays(std::vector<std::vector<Eigen::Vector3d>>& lines) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mobmanip::sim
