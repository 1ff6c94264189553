#pragma once
// The <turn_in_place> task: a point turn to an absolute heading; also the facing turn of <reach>.

#include "task.hpp"

namespace mobmanip::sim::tasks {

/// \brief Turns the body in place to a world yaw (docs/world-format.md, turn_in_place): point_turn at a rate
/// proportional to the heading error (2 /s), the shorter way round, capped at `rate`, never slower than
/// 0.05 rad/s; the wheels wait until the steering has reached its angles. Done when the heading is within
/// `tolerance` and the body turns slower than 0.05 rad/s.
class TurnInPlaceTask : public Task {
 public:
  /// \param heading rad, world yaw; \param tolerance rad; \param rate rad/s.
  TurnInPlaceTask(double heading, double tolerance, double rate);

  TaskResult step(TaskContext& ctx) override;

 private:
  double heading_, tolerance_, rate_;
};

}  // namespace mobmanip::sim::tasks
