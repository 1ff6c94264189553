#pragma once
// What the mission tasks share (internal): wheel commands, the arm's frames and IK, the minimum-jerk time
// law, a joint-space move and a straight tool line.

#include <Eigen/Core>

#include "mobmanip/rocker_bogie.hpp"
#include "task.hpp"

namespace mobmanip::sim::tasks {

// ---- wheels ----

/// Wheel rates to zero; the steering keeps its targets.
void stop_wheels(RoverCommand& command);
/// The steering angles and wheel rates of `wheels` into `command`.
void apply_wheels(const WheelCommand& wheels, RoverCommand& command);
/// rad, the largest difference between the measured and the commanded steering angles.
double steer_error(const RoverState& state, const RoverCommand& command);
/// rad, the direction of `goal` (world x, y) seen from the body, in (-pi, pi], 0 straight ahead.
double bearing_to(const RoverState& state, const Eigen::Vector2d& goal);

// ---- arm ----

/// The arm's joints held at `q` (rad), no feed-forward rate.
void hold_arm(const Vec5& q, RoverCommand& command);
/// The arm's DH frame 0 in the world, through the measured body pose.
Frame arm_base_world(const RoverModel& model, const RoverState& state);
/// A world point (m) in the arm's DH frame 0, and back.
Eigen::Vector3d to_arm(const RoverModel& model, const RoverState& state, const Eigen::Vector3d& world_point);
Eigen::Vector3d to_world(const RoverModel& model, const RoverState& state, const Eigen::Vector3d& arm_point);

/// \brief Position IK of the tool point `target` (arm frame, m), seeded with `seed`; with `tool_axis` (a unit
/// vector in the arm frame) the tool axis also points along it. `q` gets the last iterate even when the
/// solver fails. `restarts`: up to 40 random restarts, else one attempt. An arm of the paper's family
/// (RoverModel::arm_closed_form) is solved by solve_ik_seeded: the iteration starts from the closed-form
/// solution nearest `seed`, and falls back to solve_ik from `seed`.
/// \return True when the solver converged.
bool arm_ik(const RoverModel& model, const Eigen::Vector3d& target, const Vec5& seed, Vec5& q, bool restarts,
            const Eigen::Vector3d* tool_axis = nullptr);

/// Minimum-jerk time law s(tau) in [0, 1] (tau clamped to [0, 1]) and its derivative ds/dtau.
double min_jerk(double tau);
double min_jerk_rate(double tau);

/// \brief A minimum-jerk joint-space move, as slow as half the joints' speed limits need (0.75 rad/s for a
/// joint without one), 0.5 s at least.
struct JointMove {
  Vec5 from = Vec5::Zero(), to = Vec5::Zero();  ///< rad
  double duration = 0.5;                        ///< s

  void begin(const RoverModel& model, const Vec5& from_q, const Vec5& to_q);
  /// The command at time `t` (s) since the move began, into `arm_q` and `command`; true once t >= duration.
  bool step(double t, Vec5& arm_q, RoverCommand& command) const;
};

/// \brief A straight tool line from -> to, in the arm's DH frame 0 or in the world (a world line moves in the
/// arm frame with the body and is re-expressed through the measured body pose at every step), followed with a
/// minimum-jerk time law; it keeps the largest distance of the measured tool from the segment.
struct ToolLine {
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();  ///< m
  bool in_world = false;
  double duration = 0.5;       ///< s, for a peak tool speed of the speed begin() was given
  double max_deviation = 0.0;  ///< m, of the measured tool from the segment so far

  void begin(const Eigen::Vector3d& from_point, const Eigen::Vector3d& to_point, bool world, double speed);
  /// The point at parameter u in [0, 1], in the arm frame and in the world.
  Eigen::Vector3d point(const RoverModel& model, const RoverState& state, double u) const;
  Eigen::Vector3d point_world(const RoverModel& model, const RoverState& state, double u) const;
  /// Updates max_deviation with the measured tool.
  void track_deviation(const RoverModel& model, const RoverState& state);
  /// \brief One control step at time `t` (s) along the line: position IK (with `tool_axis`, see arm_ik)
  /// seeded with ctx.arm_q, the next step's solution giving the feed-forward rate; `target` gets the
  /// commanded tool point (world). True once t >= duration.
  bool step(TaskContext& ctx, double t, const Eigen::Vector3d* tool_axis, Eigen::Vector3d& target);
  /// Holds the end of the line, re-solving through the measured body pose.
  void hold(TaskContext& ctx, const Eigen::Vector3d* tool_axis, Eigen::Vector3d& target);
};

}  // namespace mobmanip::sim::tasks
