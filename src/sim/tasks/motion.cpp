// What the mission tasks share: wheel commands, the arm's frames and IK, minimum-jerk moves and lines.

#include "motion.hpp"

#include <algorithm>
#include <cmath>

#include "mobmanip/angles.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/seeded_ik.hpp"

namespace mobmanip::sim::tasks {

void stop_wheels(RoverCommand& c) {
  c.wheel_rate.fill(0.0);
}

void apply_wheels(const WheelCommand& w, RoverCommand& c) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(kWheelCount); ++i) {
    c.wheel_rate[i] = w.rate[i];
    c.steer[i] = w.steering[i];
  }
}

double steer_error(const RoverState& s, const RoverCommand& c) {
  double e = 0.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kWheelCount); ++i)
    e = std::max(e, std::fabs(s.steer[i] - c.steer[i]));
  return e;
}

double bearing_to(const RoverState& s, const Eigen::Vector2d& goal) {
  const Eigen::Vector3d& p = s.body.translation;
  return wrap_angle(std::atan2(goal.y() - p.y(), goal.x() - p.x()) - s.yaw);
}

void hold_arm(const Vec5& q, RoverCommand& c) {
  c.arm_q = q;
  c.arm_qd = ArmVector::Zero(q.size());
}

Frame arm_base_world(const RoverModel& model, const RoverState& s) {
  return s.body * model.arm_base;
}

Eigen::Vector3d to_arm(const RoverModel& model, const RoverState& s, const Eigen::Vector3d& world_point) {
  const Frame b = arm_base_world(model, s);
  return b.rotation.transpose() * (world_point - b.translation);
}

Eigen::Vector3d to_world(const RoverModel& model, const RoverState& s, const Eigen::Vector3d& arm_point) {
  const Frame b = arm_base_world(model, s);
  return b.rotation * arm_point + b.translation;
}

bool arm_ik(const RoverModel& model, const Eigen::Vector3d& target, const Vec5& seed, Vec5& q, bool restarts,
            const Eigen::Vector3d* tool_axis) {
  IkOptions o;
  o.task = tool_axis ? IkTask::PositionAxis : IkTask::Position;
  o.tolerance = 1e-5;
  o.max_iterations = 50;
  o.max_attempts = restarts ? 40 : 1;
  o.max_step = 0.3;
  const Frame goal = tool_axis ? position_axis_target(target, *tool_axis) : position_target(target);
  // an arm of the paper's family starts from its closed form's solution nearest the seed (seeded_ik.hpp);
  // any other five-joint arm from the seed itself
  const auto r = model.arm_closed_form ? solve_ik_seeded(PaperArm(*model.arm_closed_form), goal, seed, o)
                                       : solve_ik(model.arm, goal, seed, o);
  q = r.q;
  return r.ok();
}

double min_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

double min_jerk_rate(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
}

void JointMove::begin(const RoverModel& model, const Vec5& from_q, const Vec5& to_q) {
  from = from_q;
  to = to_q;
  double t = 0.5;
  for (int i = 0; i < 5; ++i) {
    const double vmax = model.arm.joint(i).max_velocity;
    const double v = std::isfinite(vmax) && vmax > 0.0 ? 0.5 * vmax : 0.75;
    t = std::max(t, 1.875 * std::fabs(to_q[i] - from_q[i]) / v);  // min-jerk peak rate = 1.875 dq / T
  }
  duration = t;
}

bool JointMove::step(double t, Vec5& arm_q, RoverCommand& c) const {
  const double tau = t / duration;
  arm_q = from + min_jerk(tau) * (to - from);
  c.arm_q = arm_q;
  c.arm_qd = (min_jerk_rate(tau) / duration) * (to - from);
  return tau >= 1.0;
}

void ToolLine::begin(const Eigen::Vector3d& from_point, const Eigen::Vector3d& to_point, bool world, double speed) {
  from = from_point;
  to = to_point;
  in_world = world;
  max_deviation = 0.0;
  duration = std::max(0.5, 1.875 * (to_point - from_point).norm() / speed);  // min-jerk peak speed = 1.875 L / T
}

Eigen::Vector3d ToolLine::point(const RoverModel& model, const RoverState& s, double u) const {
  const Eigen::Vector3d p = from + u * (to - from);
  return in_world ? to_arm(model, s, p) : p;
}

Eigen::Vector3d ToolLine::point_world(const RoverModel& model, const RoverState& s, double u) const {
  const Eigen::Vector3d p = from + u * (to - from);
  return in_world ? p : to_world(model, s, p);
}

void ToolLine::track_deviation(const RoverModel& model, const RoverState& s) {
  const Eigen::Vector3d a = to_arm(model, s, s.tool) - point(model, s, 0.0),
                        d = point(model, s, 1.0) - point(model, s, 0.0);
  const double len2 = d.squaredNorm();
  const double along = len2 > 0.0 ? std::clamp(a.dot(d) / len2, 0.0, 1.0) : 0.0;
  max_deviation = std::max(max_deviation, (a - along * d).norm());
}

bool ToolLine::step(TaskContext& ctx, double t, const Eigen::Vector3d* tool_axis, Eigen::Vector3d& target) {
  const double tau = t / duration, tau_next = (t + ctx.control_dt) / duration;
  Vec5 q, q_next;
  arm_ik(ctx.model, point(ctx.model, ctx.state, min_jerk(tau)), ctx.arm_q, q, false, tool_axis);
  arm_ik(ctx.model, point(ctx.model, ctx.state, min_jerk(tau_next)), q, q_next, false, tool_axis);
  ctx.arm_q = q;
  ctx.command.arm_q = q;
  ctx.command.arm_qd = (q_next - q) / ctx.control_dt;
  target = point_world(ctx.model, ctx.state, min_jerk(tau));
  track_deviation(ctx.model, ctx.state);
  return tau >= 1.0;
}

void ToolLine::hold(TaskContext& ctx, const Eigen::Vector3d* tool_axis, Eigen::Vector3d& target) {
  Vec5 q;
  if (arm_ik(ctx.model, point(ctx.model, ctx.state, 1.0), ctx.arm_q, q, false, tool_axis)) ctx.arm_q = q;
  hold_arm(ctx.arm_q, ctx.command);
  target = point_world(ctx.model, ctx.state, 1.0);
  track_deviation(ctx.model, ctx.state);
}

}  // namespace mobmanip::sim::tasks
