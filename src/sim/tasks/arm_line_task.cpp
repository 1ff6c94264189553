// The <arm_line> task: the tool along a straight line.

#include "arm_line_task.hpp"

#include <algorithm>
#include <cmath>

namespace mobmanip::sim::tasks {

ArmLineTask::ArmLineTask(const MissionTask& t)
    : to_(t.point), from_(t.from), has_from_(t.has_from), frame_(t.frame), speed_(t.speed), tolerance_(t.tolerance) {}

// a point of the task's frame in the arm frame
Eigen::Vector3d ArmLineTask::in_arm(const TaskContext& ctx, const Eigen::Vector3d& p) const {
  if (frame_ == TaskFrame::World) return to_arm(ctx.model, ctx.state, p);
  if (frame_ == TaskFrame::Body) return ctx.model.arm_base.rotation.transpose() * (p - ctx.model.arm_base.translation);
  return p;
}

void ArmLineTask::start(TaskContext& ctx) {
  const RoverState& s = ctx.state;
  const bool world = frame_ == TaskFrame::World;
  auto in_frame = [&](const Eigen::Vector3d& p) { return world ? p : in_arm(ctx, p); };
  const Eigen::Vector3d from = has_from_ ? in_frame(from_) : (world ? s.tool : to_arm(ctx.model, s, s.tool));
  line_.begin(from, in_frame(to_), world, speed_);
  begun_ = true;
  phase_ = Phase::Move;
  phase_time_ = 0.0;
  if (!has_from_) {
    plan(ctx);
    return;
  }
  Vec5 q;  // first a joint move to the start of the line
  if (!arm_ik(ctx.model, line_.point(ctx.model, s, 0.0), ctx.arm_q, q, true)) {
    no_start_solution_ = true;
    return;
  }
  to_start_.begin(ctx.model, ctx.arm_q, q);
  phase_ = Phase::ToStart;
}

// the line planned from the commanded joints (a line fixed to the rover only)
void ArmLineTask::plan(const TaskContext& ctx) {
  planned_ = false;
  if (line_.in_world) return;
  CartesianLineOptions o;
  o.dt = ctx.control_dt;
  o.max_tool_speed = speed_;
  Vec5 vmax;
  for (int i = 0; i < 5; ++i) {
    const double v = ctx.model.arm.joint(i).max_velocity;
    vmax[i] = std::isfinite(v) && v > 0.0 ? v : 1.0;
  }
  plan_ = plan_cartesian_line(ctx.model.arm, ctx.arm_q, line_.to, vmax, o);
  planned_ = plan_.ok() && !plan_.samples.empty();
}

// one step of the planned line: its sample at this time, its joint rates as feed-forward
bool ArmLineTask::play_step(TaskContext& ctx) {
  const auto i =
      std::min(plan_.samples.size() - 1, static_cast<std::size_t>(std::lround(phase_time_ / ctx.control_dt)));
  const CartesianLineSample<5>& p = plan_.samples[i];
  ctx.arm_q = p.q;
  ctx.command.arm_q = p.q;
  ctx.command.arm_qd = p.qd;
  tool_target_ = to_world(ctx.model, ctx.state, p.commanded);
  line_.track_deviation(ctx.model, ctx.state);
  return i + 1 >= plan_.samples.size();
}

TaskResult ArmLineTask::step(TaskContext& ctx) {
  const RoverState& s = ctx.state;
  stop_wheels(ctx.command);
  if (no_start_solution_) return TaskResult::failed("no IK solution for the start of the line");
  if (phase_ == Phase::ToStart) {
    const bool done = to_start_.step(phase_time_, ctx.arm_q, ctx.command) && phase_time_ > to_start_.duration + 0.5;
    tool_target_ = line_.point_world(ctx.model, s, 0.0);
    if (done) {
      phase_ = Phase::Move;
      phase_time_ = 0.0;
      plan(ctx);
    }
    return TaskResult::running();
  }
  if (phase_ == Phase::Move) {
    if (planned_ ? play_step(ctx) : line_.step(ctx, phase_time_, nullptr, tool_target_)) {
      phase_ = Phase::Hold;
      phase_time_ = 0.0;
    }
    return TaskResult::running();
  }
  line_.hold(ctx, nullptr, tool_target_);
  if (phase_time_ <= 0.5) return TaskResult::running();
  const double end_error = (to_arm(ctx.model, s, s.tool) - line_.point(ctx.model, s, 1.0)).norm();
  if (end_error > tolerance_) return TaskResult::failed("the tool ended off the end of the line", line_.max_deviation);
  if (line_.max_deviation > tolerance_) return TaskResult::failed("the tool left the line", line_.max_deviation);
  return TaskResult::done(line_.max_deviation);
}

void ArmLineTask::overlays(const RoverModel& model, const RoverState& state, Polylines& lines) const {
  if (begun_) lines.push_back({line_.point_world(model, state, 0.0), line_.point_world(model, state, 1.0)});
}

}  // namespace mobmanip::sim::tasks
