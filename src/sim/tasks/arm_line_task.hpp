#pragma once
// The <arm_line> task: the tool along a straight line (the paper's Fig. 12).

#include <Eigen/Core>

#include "mobmanip/cartesian_line.hpp"
#include "mobmanip/sim/world.hpp"
#include "motion.hpp"
#include "task.hpp"

namespace mobmanip::sim::tasks {

/// \brief The tool point follows the segment from -> to (docs/world-format.md, arm_line), the wheels
/// stopped. A line fixed to the rover (arm or body frame) is planned once with plan_cartesian_line (IK
/// continuation, time-scaled under the joint speed limits and the tool speed) and played back; a world line,
/// which moves in the arm frame when the body does, is solved step by step through the measured body pose
/// (ToolLine); so is a line that cannot be planned. With a start point, a joint move to its IK solution
/// first (it fails when there is none). After the line, 0.5 s holding its end; done when the end is within
/// the tolerance and so was the largest deviation from the segment (the reported error), else failed.
class ArmLineTask : public Task {
 public:
  /// `task`: to, from (when has_from), frame, speed, tolerance.
  explicit ArmLineTask(const MissionTask& task);

  void start(TaskContext& ctx) override;
  TaskResult step(TaskContext& ctx) override;
  void advance(double dt) override { phase_time_ += dt; }
  Eigen::Vector3d tool_target() const override { return tool_target_; }
  /// The segment, once started.
  void overlays(const RoverModel& model, const RoverState& state, Polylines& lines) const override;

  /// The line being followed (in the arm frame or the world, see ToolLine::in_world).
  const ToolLine& line() const { return line_; }
  /// True when the line was planned (a line fixed to the rover) rather than solved step by step.
  bool planned() const { return planned_; }

 private:
  enum class Phase { ToStart, Move, Hold };
  Eigen::Vector3d in_arm(const TaskContext& ctx, const Eigen::Vector3d& p) const;
  void plan(const TaskContext& ctx);
  bool play_step(TaskContext& ctx);

  Eigen::Vector3d to_, from_;
  bool has_from_;
  TaskFrame frame_;
  double speed_, tolerance_;

  Phase phase_ = Phase::Move;
  double phase_time_ = 0.0;                         // s
  bool begun_ = false, no_start_solution_ = false;  // the line is set up; its start had no IK solution
  JointMove to_start_;
  ToolLine line_;
  CartesianLine<5> plan_;
  bool planned_ = false;
  Eigen::Vector3d tool_target_ = Eigen::Vector3d::Constant(kNaN);
};

}  // namespace mobmanip::sim::tasks
