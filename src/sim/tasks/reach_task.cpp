// The <reach> task: the tool onto a world point from above, the base repositioned when it is out of reach.

#include "reach_task.hpp"

#include <algorithm>
#include <cmath>

#include "mobmanip/constants.hpp"

namespace mobmanip::sim::tasks {
namespace {

// A reach solution for the target p (arm frame), `down` being the world's down in the arm frame: the tool
// axis tilted from straight down towards p's horizontal direction by the first of a few angles for which both
// p and the approach point kApproachHeight back along the axis have an IK solution (the approach seeded from
// the target's, so that the two are on one branch).
bool solve_reach(const RoverModel& model, const Eigen::Vector3d& p, const Eigen::Vector3d& down, const Vec5& seed,
                 Vec5& q_target, Vec5& q_approach, Eigen::Vector3d& axis) {
  Eigen::Vector3d radial = p - p.dot(down) * down;
  radial = radial.norm() > 1e-6 ? radial.normalized() : down.unitOrthogonal();
  for (double tilt_deg : {0.0, 15.0, 30.0, 45.0, 60.0}) {
    const double tilt = tilt_deg * kPi / 180.0;
    axis = std::cos(tilt) * down + std::sin(tilt) * radial;
    if (arm_ik(model, p, seed, q_target, true, &axis) &&
        arm_ik(model, p - ReachTask::kApproachHeight * axis, q_target, q_approach, false, &axis))
      return true;
  }
  return false;
}

// the horizontal distance from the arm base at which the target can be reached, assuming the body stands
// level at its current height facing the target, no nearer than keeps the front wheels 0.15 m short of the
// point (room for the object under it): the middle of the first run of distances that work, since the base
// arrives only within a few cm and degrees
double standoff_distance(const RoverModel& model, const RoverState& s, const Eigen::Vector3d& target) {
  const double height = target.z() - (s.body.translation.z() + model.arm_base.translation.z());
  const double span = model.arm.joint(1).a + model.arm.joint(2).a;
  const double nearest =
      std::max(0.3 * span, model.geometry.a + model.geometry.wheel_radius[0] + 0.15 - model.arm_base.translation.x());
  double first = -1.0, last = -1.0;
  for (double d = nearest; d <= 0.95 * span; d += 0.02) {
    Vec5 q, q_above;
    Eigen::Vector3d axis;
    const bool ok =
        solve_reach(model, Eigen::Vector3d(d, 0.0, height), -Eigen::Vector3d::UnitZ(), Vec5::Zero(), q, q_above, axis);
    if (ok && first < 0.0) first = d;
    if (ok) last = d;
    if (!ok && first >= 0.0) break;
  }
  return first < 0.0 ? std::max(nearest, 0.6 * span) : 0.5 * (first + last);
}

}  // namespace

ReachTask::ReachTask(const Eigen::Vector3d& point, double tolerance, double speed, double base_speed)
    : point_(point), tolerance_(tolerance), speed_(speed), base_speed_(base_speed) {}

void ReachTask::advance(double dt) {
  phase_time_ += dt;
  if (drive_) drive_->advance(dt);
  if (turn_) turn_->advance(dt);
}

TaskResult ReachTask::step(TaskContext& ctx) {
  if (drive_) {  // to the stand-off point, then face the target (the arm held)
    if (drive_->run(ctx).status != TaskStatus::Running) {
      drive_.reset();
      turn_.emplace(facing_, 0.02, 0.4);
    }
    return TaskResult::running();
  }
  if (turn_) {
    if (turn_->run(ctx).status != TaskStatus::Running) {
      turn_.reset();
      phase_ = Phase::Plan;
      phase_time_ = 0.0;
    }
    return TaskResult::running();
  }
  stop_wheels(ctx.command);
  return phase_ == Phase::Plan ? plan(ctx) : arm_step(ctx);
}

// a solution from here, else a stand-off point to drive to, else a last resort
TaskResult ReachTask::plan(TaskContext& ctx) {
  const RoverState& s = ctx.state;
  tool_target_ = point_;
  if (s.linear_velocity.norm() > 0.02 && phase_time_ < 2.0) return TaskResult::running();  // let the base settle
  const Frame arm_world = arm_base_world(ctx.model, s);
  Vec5 q_target, q_approach;
  Eigen::Vector3d axis;
  const Eigen::Vector3d down = -arm_world.rotation.transpose().col(2);
  if (solve_reach(ctx.model, to_arm(ctx.model, s, point_), down, ctx.arm_q, q_target, q_approach, axis)) {
    axis_world_ = arm_world.rotation * axis;
    move_.begin(ctx.model, ctx.arm_q, q_approach);
    line_.begin(point_ - kApproachHeight * axis_world_, point_, true, speed_);
    line_begun_ = true;
    phase_ = Phase::Approach;
    phase_time_ = 0.0;
  } else if (repositions_ < 2) {
    // stand-off: the arm base at a reachable horizontal distance from the target, facing it
    ++repositions_;
    const Eigen::Vector2d here = s.body.translation.head<2>(), target = point_.head<2>();
    Eigen::Vector2d dir = target - here;
    if (dir.norm() < 1e-6) dir = Eigen::Vector2d(std::cos(s.yaw), std::sin(s.yaw));
    dir.normalize();
    drive_.emplace(target - dir * (ctx.model.arm_base.translation.x() + standoff_distance(ctx.model, s, point_)),
                   base_speed_, 0.015, false);
    facing_ = std::atan2(dir.y(), dir.x());
  } else {
    // last resort: any tool orientation, a joint move straight to the target
    Vec5 q;
    if (!arm_ik(ctx.model, to_arm(ctx.model, s, point_), ctx.arm_q, q, true))
      return TaskResult::failed("no IK solution, the base repositioned twice", error(s));
    move_.begin(ctx.model, ctx.arm_q, q);
    line_.begin(point_, point_, true, speed_);
    line_begun_ = true;
    direct_ = true;
    phase_ = Phase::Direct;
    phase_time_ = 0.0;
  }
  return TaskResult::running();
}

// the arm's moves once a solution is known
TaskResult ReachTask::arm_step(TaskContext& ctx) {
  const Eigen::Vector3d axis_in_arm = arm_base_world(ctx.model, ctx.state).rotation.transpose() * axis_world_;
  const Eigen::Vector3d* axis = direct_ ? nullptr : &axis_in_arm;
  if (phase_ == Phase::Approach || phase_ == Phase::Direct) {
    if (phase_ == Phase::Approach) tool_target_ = line_.from;
    if (move_.step(phase_time_, ctx.arm_q, ctx.command) && phase_time_ > move_.duration + 0.3) {
      phase_ = phase_ == Phase::Approach ? Phase::Line : Phase::Hold;
      phase_time_ = 0.0;
    }
    return TaskResult::running();
  }
  if (phase_ == Phase::Line) {  // along the tool axis onto the target
    if (line_.step(ctx, phase_time_, axis, tool_target_)) {
      phase_ = Phase::Hold;
      phase_time_ = 0.0;
    }
    return TaskResult::running();
  }
  line_.hold(ctx, axis, tool_target_);
  const double err = error(ctx.state);
  if ((err <= 0.5 * tolerance_ && phase_time_ > 0.5) || phase_time_ > 3.0)
    return err <= tolerance_ ? TaskResult::done(err) : TaskResult::failed("the tool ended off the point", err);
  return TaskResult::running();
}

void ReachTask::overlays(const RoverModel& model, const RoverState& state, Polylines& lines) const {
  if (drive_) drive_->append_arc(state, lines);
  if (!drive_ && !turn_ && line_begun_)
    lines.push_back({line_.point_world(model, state, 0.0), line_.point_world(model, state, 1.0)});
}

}  // namespace mobmanip::sim::tasks
