// The <turn_in_place> task: a point turn to an absolute heading.

#include "turn_in_place_task.hpp"

#include <algorithm>
#include <cmath>

#include "mobmanip/angles.hpp"
#include "mobmanip/icr.hpp"
#include "motion.hpp"

namespace mobmanip::sim::tasks {

TurnInPlaceTask::TurnInPlaceTask(double heading, double tolerance, double rate)
    : heading_(heading), tolerance_(tolerance), rate_(rate) {}

TaskResult TurnInPlaceTask::step(TaskContext& ctx) {
  const RoverState& s = ctx.state;
  RoverCommand& c = ctx.command;
  const double err = wrap_angle(heading_ - s.yaw);
  if (std::fabs(err) <= tolerance_ && std::fabs(s.angular_velocity.z()) < 0.05) {
    stop_wheels(c);
    return TaskResult::done();
  }
  const double omega = std::clamp(2.0 * err, -rate_, rate_);
  const double omega_min = 0.05;
  apply_wheels(point_turn(ctx.wheels, std::fabs(omega) < omega_min ? std::copysign(omega_min, err) : omega), c);
  if (std::fabs(err) <= tolerance_) stop_wheels(c);  // within the tolerance: let the body come to rest
  if (steer_error(s, c) > 0.05) stop_wheels(c);      // let the steering turn first
  return TaskResult::running();
}

}  // namespace mobmanip::sim::tasks
