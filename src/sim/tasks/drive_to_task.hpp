#pragma once
// The <drive_to> task: ICR arcs to a goal with Ackermann steering; also the stand-off drive of <reach>.

#include <Eigen/Core>

#include "task.hpp"

namespace mobmanip::sim::tasks {

/// \brief Drives the body origin to a point of the ground (docs/world-format.md, drive_to).
///
/// Each control step solves the ICR circle from the current pose to the goal (solve_icr) and steers with
/// icr_steering at a speed ramped up and down (0.5 m/s^2, never below a crawl); when the goal is more than
/// 90 deg off the heading it first turns in place (point_turn) until it is within 0.2 rad. The wheels wait
/// until the steering has reached its angles (0.03 rad, or 2 s). Done within `tolerance` of the goal, after
/// 0.5 s standing still when `settle` is set.
class DriveToTask : public Task {
 public:
  /// \param goal world x, y (m); \param cruise m/s; \param tolerance m.
  DriveToTask(const Eigen::Vector2d& goal, double cruise, double tolerance, bool settle);

  void start(TaskContext& ctx) override;
  TaskResult step(TaskContext& ctx) override;
  void advance(double dt) override { phase_time_ += dt; }
  /// m, horizontal distance of the body origin from the goal.
  double error(const RoverState& state) const override;
  /// True while the wheels roll towards the goal (not while turning first or steering).
  bool drives() const override { return phase_ == Phase::Move; }
  /// The ICR arc from the current pose to the goal, except while turning in place first.
  void overlays(const RoverModel& model, const RoverState& state, Polylines& lines) const override;
  /// The ICR arc from the pose of `state` to the goal, about the ground under the body.
  void append_arc(const RoverState& state, Polylines& lines) const;

 private:
  enum class Phase { Align, Move, Settle };
  bool drive_step(TaskContext& ctx);

  Eigen::Vector2d goal_;
  double cruise_, tolerance_;
  bool settle_;
  Phase phase_ = Phase::Align;
  double phase_time_ = 0.0;     // s
  double speed_ = 0.0;          // m/s, the ramped speed
  bool turning_first_ = false;  // turning in place towards the goal first
};

}  // namespace mobmanip::sim::tasks
