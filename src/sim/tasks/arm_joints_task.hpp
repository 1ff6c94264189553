#pragma once
// The <arm_joints> task: a minimum-jerk joint-space move.

#include "motion.hpp"
#include "task.hpp"

namespace mobmanip::sim::tasks {

/// \brief Moves the arm from its commanded joints to `goal` (rad) along a minimum-jerk profile as slow as
/// half the joints' speed limits need (JointMove), the wheels stopped; done 0.3 s after the move's end.
class ArmJointsTask : public Task {
 public:
  explicit ArmJointsTask(const Vec5& goal) : goal_(goal) {}

  void start(TaskContext& ctx) override {
    move_.begin(ctx.model, ctx.arm_q, goal_);
    time_ = 0.0;
  }
  TaskResult step(TaskContext& ctx) override {
    stop_wheels(ctx.command);
    const bool moved = move_.step(time_, ctx.arm_q, ctx.command);
    return moved && time_ > move_.duration + 0.3 ? TaskResult::done() : TaskResult::running();
  }
  void advance(double dt) override { time_ += dt; }
  /// s, the move's duration (known once started).
  double move_duration() const { return move_.duration; }

 private:
  Vec5 goal_;
  JointMove move_;
  double time_ = 0.0;  // s since the move began
};

}  // namespace mobmanip::sim::tasks
