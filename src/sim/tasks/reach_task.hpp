#pragma once
// The <reach> task: the tool onto a world point from above, the base repositioned when it is out of reach.

#include <Eigen/Core>
#include <optional>

#include "drive_to_task.hpp"
#include "motion.hpp"
#include "task.hpp"
#include "turn_in_place_task.hpp"

namespace mobmanip::sim::tasks {

/// \brief Puts the tool point on a world point (docs/world-format.md, reach).
///
/// Once the base has settled (slower than 0.02 m/s, or 2 s), the position IK of the point through the measured
/// body pose with the tool axis pointing down, or tilted 15 .. 60 deg towards the point; when the point and an
/// approach point kApproachHeight back along the axis both have a solution: a joint move to the approach
/// point, a ToolLine along the axis onto the point, then a closed-loop hold until the tool is within half
/// the tolerance for 0.5 s (or 3 s have passed: done within the tolerance, else failed). Otherwise a
/// DriveToTask to a stand-off point in front of the target and a TurnInPlaceTask to face it, and a new try
/// (twice at most); then a joint move straight to the point with any tool orientation, or failed.
class ReachTask : public Task {
 public:
  /// m, the tool comes onto the target along its axis from this far.
  static constexpr double kApproachHeight = 0.08;

  /// \param point world (m); \param tolerance m; \param speed m/s along the line; \param base_speed m/s,
  /// the stand-off drive's cruise speed.
  ReachTask(const Eigen::Vector3d& point, double tolerance, double speed, double base_speed);

  TaskResult step(TaskContext& ctx) override;
  void advance(double dt) override;
  /// m, distance of the measured tool from the point.
  double error(const RoverState& state) const override { return (point_ - state.tool).norm(); }
  /// True while the stand-off drive runs (its turns and steering included).
  bool drives() const override { return drive_.has_value(); }
  Eigen::Vector3d tool_target() const override { return tool_target_; }
  /// The stand-off drive's arc while it runs, then the tool's line.
  void overlays(const RoverModel& model, const RoverState& state, Polylines& lines) const override;

  /// How many times the base has been repositioned so far.
  int repositions() const { return repositions_; }

 private:
  enum class Phase { Plan, Approach, Line, Direct, Hold };
  TaskResult plan(TaskContext& ctx);
  TaskResult arm_step(TaskContext& ctx);

  Eigen::Vector3d point_;
  double tolerance_, speed_, base_speed_;

  Phase phase_ = Phase::Plan;
  double phase_time_ = 0.0;  // s
  int repositions_ = 0;
  std::optional<DriveToTask> drive_;     // to the stand-off point
  std::optional<TurnInPlaceTask> turn_;  // to face the point
  double facing_ = 0.0;                  // rad, the heading that faces the point from the stand-off point
  Eigen::Vector3d axis_world_ = -Eigen::Vector3d::UnitZ();  // the tool axis chosen (world)
  JointMove move_;                                          // to the approach point, or straight to the point
  ToolLine line_;                                           // the approach point -> the point (world)
  bool line_begun_ = false;
  bool direct_ = false;  // the last resort: no tool axis constraint
  Eigen::Vector3d tool_target_ = Eigen::Vector3d::Constant(kNaN);
};

}  // namespace mobmanip::sim::tasks
