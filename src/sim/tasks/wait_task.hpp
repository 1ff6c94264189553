#pragma once
// The <wait> task: wheels stopped, arm held, for a given time.

#include "motion.hpp"
#include "task.hpp"

namespace mobmanip::sim::tasks {

/// \brief Stops the wheels and holds the arm until `duration` (s) has passed (docs/world-format.md, wait).
class WaitTask : public Task {
 public:
  explicit WaitTask(double duration) : duration_(duration) {}

  TaskResult step(TaskContext& ctx) override {
    stop_wheels(ctx.command);
    return time_ >= duration_ ? TaskResult::done() : TaskResult::running();
  }
  void advance(double dt) override { time_ += dt; }

 private:
  double duration_;
  double time_ = 0.0;  // s
};

}  // namespace mobmanip::sim::tasks
