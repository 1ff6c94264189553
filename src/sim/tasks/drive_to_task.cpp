// The <drive_to> task: ICR arcs to a goal with Ackermann steering.

#include "drive_to_task.hpp"

#include <algorithm>
#include <cmath>

#include "mobmanip/constants.hpp"
#include "mobmanip/icr.hpp"
#include "motion.hpp"

namespace mobmanip::sim::tasks {
namespace {

constexpr double kAcceleration = 0.5;  // m/s^2

}  // namespace

DriveToTask::DriveToTask(const Eigen::Vector2d& goal, double cruise, double tolerance, bool settle)
    : goal_(goal), cruise_(cruise), tolerance_(tolerance), settle_(settle) {}

void DriveToTask::start(TaskContext& ctx) {
  turning_first_ = std::fabs(bearing_to(ctx.state, goal_)) > 0.5 * kPi;
  phase_ = Phase::Align;
  phase_time_ = 0.0;
}

TaskResult DriveToTask::step(TaskContext& ctx) {
  if (phase_ == Phase::Settle) {
    stop_wheels(ctx.command);
    return phase_time_ > 0.5 ? TaskResult::done(error(ctx.state)) : TaskResult::running();
  }
  if (!drive_step(ctx)) return TaskResult::running();
  if (!settle_) return TaskResult::done(error(ctx.state));
  phase_ = Phase::Settle;
  phase_time_ = 0.0;
  return TaskResult::running();
}

// one step towards the goal; true when within the tolerance
bool DriveToTask::drive_step(TaskContext& ctx) {
  const RoverState& s = ctx.state;
  RoverCommand& c = ctx.command;
  const Eigen::Vector3d pose(s.body.translation.x(), s.body.translation.y(), s.yaw);
  const double dist = (goal_ - pose.head<2>()).norm();
  if (dist <= tolerance_) {
    speed_ = 0.0;
    stop_wheels(c);
    return true;
  }
  const IcrSolution icr = solve_icr(pose, goal_);
  if (turning_first_) {
    const double bearing = bearing_to(s, goal_);
    if (std::fabs(bearing) < 0.2) {
      turning_first_ = false;
      phase_ = Phase::Align;
      phase_time_ = 0.0;
    } else {
      const double omega = std::clamp(1.5 * bearing, -0.5, 0.5);
      apply_wheels(point_turn(ctx.wheels, omega), c);
      if (steer_error(s, c) > 0.05) stop_wheels(c);
      return false;
    }
  }
  // speed: ramp up, slow down to arrive, never below a crawl
  const double v_stop = std::sqrt(2.0 * kAcceleration * std::max(0.0, dist - 0.5 * tolerance_));
  const double v_target = std::min({cruise_, v_stop + 0.02, std::max(0.04, dist)});
  if (phase_ == Phase::Align) {
    apply_wheels(icr_steering(ctx.wheels, icr, std::max(v_target, 1e-3)), c);
    stop_wheels(c);
    speed_ = 0.0;
    if (steer_error(s, c) < 0.03 || phase_time_ > 2.0) phase_ = Phase::Move;
    return false;
  }
  speed_ = std::min(v_target, speed_ + kAcceleration * ctx.control_dt);
  const WheelCommand w = icr.ok() ? icr_steering(ctx.wheels, icr, speed_) : icr_steering(ctx.wheels, 0.0, speed_);
  apply_wheels(w, c);
  return false;
}

double DriveToTask::error(const RoverState& s) const {
  return (goal_ - s.body.translation.head<2>()).norm();
}

void DriveToTask::overlays(const RoverModel& model, const RoverState& state, Polylines& lines) const {
  (void)model;
  if (!turning_first_) append_arc(state, lines);
}

void DriveToTask::append_arc(const RoverState& s, Polylines& lines) const {
  const Eigen::Vector3d pose(s.body.translation.x(), s.body.translation.y(), s.yaw);
  const IcrSolution icr = solve_icr(pose, goal_);
  const double z = s.body.translation.z() - 0.3;  // about the ground under the body
  std::vector<Eigen::Vector3d> arc;
  if (icr.status == IcrStatus::Arc || icr.status == IcrStatus::GoalBehind) {
    const double a0 = std::atan2(pose.y() - icr.centre.y(), pose.x() - icr.centre.x());
    const double r = std::fabs(icr.radius);
    for (int i = 0; i <= 48; ++i) {
      const double a = a0 + icr.turn_angle * i / 48.0;
      arc.emplace_back(icr.centre.x() + r * std::cos(a), icr.centre.y() + r * std::sin(a), z);
    }
  } else {
    arc.emplace_back(pose.x(), pose.y(), z);
    arc.emplace_back(goal_.x(), goal_.y(), z);
  }
  lines.push_back(std::move(arc));
}

}  // namespace mobmanip::sim::tasks
