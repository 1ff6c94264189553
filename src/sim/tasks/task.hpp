#pragma once
// The mission task interface (internal): what the sequencer (MissionController) asks of each task of a
// world's <mission>, and what it hands them at every control step. One class per task kind, made from the
// world's description by make_task() (task_factory.hpp).
//
// Time: a task's clocks are its own. The sequencer calls advance(dt) after every control step while the
// task is current, the step in which it became current included, so that a task's time counts from the
// moment its predecessor ended (the first task's from the first control step).

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "mobmanip/rocker_bogie.hpp"
#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace mobmanip::sim::tasks {

using Vec5 = Eigen::Matrix<double, 5, 1>;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What a task sees and writes in one control step.
struct TaskContext {
  const RoverModel& model;
  const RockerBogieModel& wheels;  ///< the inverse wheel model of model.geometry
  double control_dt;               ///< s, the control period
  const RoverState& state;
  RoverCommand& command;  ///< holds the previous command, the arm set to hold `arm_q`
  Vec5& arm_q;            ///< rad, the arm's commanded joints, kept from one task to the next
};

/// How a task stands after a control step.
enum class TaskStatus { Running, Done, Failed };

/// "running", "done" or "failed".
inline const char* to_string(TaskStatus status) {
  switch (status) {
    case TaskStatus::Running: return "running";
    case TaskStatus::Done: return "done";
    case TaskStatus::Failed: return "failed";
  }
  return "?";
}

/// The outcome of one control step of a task.
struct TaskResult {
  TaskStatus status = TaskStatus::Running;
  double error_m = kNaN;    ///< m, the goal's error once the task has ended; NaN when it has no distance
  const char* reason = "";  ///< why it failed, in words ("" unless failed)

  static TaskResult running() { return {}; }
  static TaskResult done(double error_m = kNaN) { return {TaskStatus::Done, error_m, ""}; }
  static TaskResult failed(const char* reason, double error_m = kNaN) { return {TaskStatus::Failed, error_m, reason}; }
};

/// Polylines in the world frame (m), for the renderer to draw over the scene.
using Polylines = std::vector<std::vector<Eigen::Vector3d>>;

/// \brief One task of a mission. A task object runs once: made, started, stepped until it ends.
class Task {
 public:
  virtual ~Task() = default;

  /// Called once, at the task's first control step, before its first step().
  virtual void start(TaskContext& ctx) { (void)ctx; }
  /// One control step: writes ctx.command (the wheels always, the arm when it moves, through ctx.arm_q).
  virtual TaskResult step(TaskContext& ctx) = 0;
  /// Time passes (s): called after every control step while the task is current.
  virtual void advance(double dt) { (void)dt; }

  /// The goal's error now (m), NaN when the goal has no distance; reported when the task times out.
  virtual double error(const RoverState& state) const {
    (void)state;
    return kNaN;
  }
  /// True while the task wants the base to move (the stuck detector watches only then).
  virtual bool drives() const { return false; }
  /// True while an operator is in the loop (the run keeps pace with the wall clock).
  virtual bool real_time() const { return false; }
  /// The commanded tool point in the world (m), NaN when there is none.
  virtual Eigen::Vector3d tool_target() const { return Eigen::Vector3d::Constant(kNaN); }
  /// Appends what the task plans to `lines` (e.g. the arc being driven, the tool's line); `state` is the
  /// last one the task was stepped with.
  virtual void overlays(const RoverModel& model, const RoverState& state, Polylines& lines) const {
    (void)model;
    (void)state;
    (void)lines;
  }

  /// start() at the first call, then step().
  TaskResult run(TaskContext& ctx) {
    if (!started_) {
      started_ = true;
      start(ctx);
    }
    return step(ctx);
  }

 private:
  bool started_ = false;
};

}  // namespace mobmanip::sim::tasks
