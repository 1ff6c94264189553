// The mission controller: drive, turn, arm line, arm joints, reach and wait, on libmobmanip only.

#include <algorithm>
#include <cmath>

#include "mobmanip/angles.hpp"
#include "mobmanip/cartesian_line.hpp"
#include "mobmanip/icr.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/rocker_bogie.hpp"
#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/teleop.hpp"

namespace mobmanip::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// minimum-jerk time law s(tau) in [0, 1] and its derivative ds/dtau
double min_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}
double min_jerk_rate(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
}

using Vec5 = Eigen::Matrix<double, 5, 1>;
constexpr double kApproachHeight = 0.08;   // m, reach: the tool comes onto the target along its axis from this far
constexpr double kMaxArmLineLength = 2.0;  // m, longer than any line the arm can follow (twice its reach)

}  // namespace

struct MissionController::Impl {
  RoverModel model;
  WorldDescription world;
  RockerBogieModel wheels{RockerBogieGeometry{}};
  double control_dt = 0.01;

  // the running task
  std::size_t task = 0;
  enum class Phase { Start, Align, Move, Settle, Done };
  Phase phase = Phase::Start;
  double phase_time = 0.0, task_time = 0.0, task_timeout = 0.0;
  double speed = 0.0;          // current drive speed (ramped)
  bool turning_first = false;  // drive_to: turning in place towards the goal first
  int repositions = 0;
  // a sub-task queued by reach: drive / turn before trying again
  bool sub_drive = false, sub_turn = false;
  Eigen::Vector2d sub_goal = Eigen::Vector2d::Zero();
  double sub_heading = 0.0;
  // arm motion
  Vec5 q_start = Vec5::Zero(), q_goal = Vec5::Zero(), q_cmd = Vec5::Zero();
  bool arm_initialised = false;
  double move_time = 1.0, approach_time = 1.0;
  Eigen::Vector3d line_from = Eigen::Vector3d::Zero(), line_to = Eigen::Vector3d::Zero();  // arm frame or world
  bool line_in_world = false;
  bool tool_down = false;                                        // reach: IK with the tool axis pointing down
  bool direct = false;                                           // reach: without the approach from above
  Eigen::Vector3d axis_in_arm = -Eigen::Vector3d::UnitZ();       // reach: the tool axis in the arm frame (this step)
  Eigen::Vector3d reach_axis_world = -Eigen::Vector3d::UnitZ();  // reach: the tool axis chosen, world frame
  double line_max_dev = 0.0;
  Eigen::Vector3d tool_target = Eigen::Vector3d::Constant(kNaN);
  std::vector<GoalReport> reports;
  RoverState last_state;  // for overlays()
  bool have_state = false;

  // ---- helpers ----
  Frame arm_base_world(const RoverState& s) const { return s.body * model.arm_base; }
  Eigen::Vector3d to_arm(const RoverState& s, const Eigen::Vector3d& world_point) const {
    const Frame b = arm_base_world(s);
    return b.rotation.transpose() * (world_point - b.translation);
  }
  Eigen::Vector3d to_world(const RoverState& s, const Eigen::Vector3d& arm_point) const {
    const Frame b = arm_base_world(s);
    return b.rotation * arm_point + b.translation;
  }
  // position IK in the arm frame; seeded, optionally with restarts; with tool_down (reach), the tool axis
  // also points along axis_in_arm (5D: position and axis)
  bool arm_ik(const Eigen::Vector3d& target_arm, const Vec5& seed, Vec5& q, bool restarts) const {
    IkOptions o;
    o.task = tool_down ? IkTask::PositionAxis : IkTask::Position;
    o.tolerance = 1e-5;
    o.max_iterations = 50;
    o.max_attempts = restarts ? 40 : 1;
    o.max_step = 0.3;
    const Frame target = tool_down ? position_axis_target(target_arm, axis_in_arm) : position_target(target_arm);
    const auto r = solve_ik(model.arm, target, seed, o);
    q = r.q;
    return r.ok();
  }

  void stop_wheels(RoverCommand& c) const { c.wheel_rate.fill(0.0); }
  void apply_wheels(const WheelCommand& w, RoverCommand& c) const {
    for (int i = 0; i < kWheelCount; ++i) {
      c.wheel_rate[static_cast<std::size_t>(i)] = w.rate[static_cast<std::size_t>(i)];
      c.steer[static_cast<std::size_t>(i)] = w.steering[static_cast<std::size_t>(i)];
    }
  }
  static double steer_error(const RoverState& s, const RoverCommand& c) {
    double e = 0.0;
    for (int i = 0; i < kWheelCount; ++i)
      e = std::max(e, std::fabs(s.steer[static_cast<std::size_t>(i)] - c.steer[static_cast<std::size_t>(i)]));
    return e;
  }
  void hold_arm(RoverCommand& c) const {
    c.arm_q = q_cmd;
    c.arm_qd.setZero();
  }

  void next_task(bool reached, double error) {
    const MissionTask& t = world.mission[task];
    reports.push_back(GoalReport{t.name, reached, error});
    tool_down = direct = false;
    ++task;
    phase = Phase::Start;
    phase_time = task_time = 0.0;
    repositions = 0;
    sub_drive = sub_turn = false;
    tool_target = Eigen::Vector3d::Constant(kNaN);
  }

  double timeout_of(const MissionTask& t, const RoverState& s) const {
    if (t.timeout > 0.0) return t.timeout;
    switch (t.type) {
      case MissionTask::Type::DriveTo: {
        const double v = t.speed > 0.0 ? t.speed : std::max(0.05, world.rover.speed);
        return 3.0 * (t.point.head<2>() - s.body.translation.head<2>()).norm() / v + 20.0;
      }
      case MissionTask::Type::TurnInPlace: return 2.0 * kPi / t.rate + 10.0;
      case MissionTask::Type::Reach: return 120.0;
      // tasks of a given length never time out before it has passed
      case MissionTask::Type::Wait:
      case MissionTask::Type::Teleop: return t.duration + 1.0;
      case MissionTask::Type::ArmJoints: return t.duration + 30.0;
      case MissionTask::Type::ArmLine: return kMaxArmLineLength / t.speed + 60.0;
    }
    return 60.0;
  }

  // ---- drive towards a point; returns true when within tolerance ----
  bool drive_step(const RoverState& s, const Eigen::Vector2d& goal, double cruise, double tol, RoverCommand& c) {
    const Eigen::Vector3d pose(s.body.translation.x(), s.body.translation.y(), s.yaw);
    const double dist = (goal - pose.head<2>()).norm();
    if (dist <= tol) {
      speed = 0.0;
      stop_wheels(c);
      return true;
    }
    const IcrSolution icr = solve_icr(pose, goal);
    const double bearing = wrap_angle(std::atan2(goal.y() - pose.y(), goal.x() - pose.x()) - pose.z());
    if (phase == Phase::Start) {
      turning_first = std::fabs(bearing) > 0.5 * kPi;
      phase = Phase::Align;
      phase_time = 0.0;
    }
    if (turning_first) {
      if (std::fabs(bearing) < 0.2) {
        turning_first = false;
        phase = Phase::Align;
        phase_time = 0.0;
      } else {
        const double omega = std::clamp(1.5 * bearing, -0.5, 0.5);
        apply_wheels(point_turn(wheels, omega), c);
        if (steer_error(s, c) > 0.05) stop_wheels(c);
        return false;
      }
    }
    // speed: ramp up, slow down to arrive, never below a crawl
    const double a = 0.5;
    const double v_stop = std::sqrt(2.0 * a * std::max(0.0, dist - 0.5 * tol));
    const double v_target = std::min({cruise, v_stop + 0.02, std::max(0.04, dist)});
    if (phase == Phase::Align) {
      const WheelCommand w = icr_steering(wheels, icr, std::max(v_target, 1e-3));
      apply_wheels(w, c);
      stop_wheels(c);
      speed = 0.0;
      if (steer_error(s, c) < 0.03 || phase_time > 2.0) phase = Phase::Move;
      return false;
    }
    speed = std::min(v_target, speed + a * control_dt);
    const WheelCommand w = icr.ok() ? icr_steering(wheels, icr, speed) : icr_steering(wheels, 0.0, speed);
    apply_wheels(w, c);
    return false;
  }

  bool turn_step(const RoverState& s, double heading, double tol, double rate, RoverCommand& c) {
    const double err = wrap_angle(heading - s.yaw);
    if (std::fabs(err) <= tol && std::fabs(s.angular_velocity.z()) < 0.05) {
      stop_wheels(c);
      return true;
    }
    const double omega = std::clamp(2.0 * err, -rate, rate);
    const double omega_min = 0.05;
    apply_wheels(point_turn(wheels, std::fabs(omega) < omega_min ? std::copysign(omega_min, err) : omega), c);
    if (std::fabs(err) <= tol) stop_wheels(c);
    if (steer_error(s, c) > 0.05) stop_wheels(c);
    return false;
  }

  // joint-space minimum-jerk move from q_start to q_goal over move_time; true when finished
  bool joint_move_step(RoverCommand& c) {
    const double tau = phase_time / move_time;
    q_cmd = q_start + min_jerk(tau) * (q_goal - q_start);
    c.arm_q = q_cmd;
    c.arm_qd = (min_jerk_rate(tau) / move_time) * (q_goal - q_start);
    return tau >= 1.0;
  }
  void begin_joint_move(const Vec5& from, const Vec5& to) {
    q_start = from;
    q_goal = to;
    double t = 0.5;
    for (int i = 0; i < 5; ++i) {
      const double vmax = model.arm.joint(i).max_velocity;
      const double v = std::isfinite(vmax) && vmax > 0.0 ? 0.5 * vmax : 0.75;
      t = std::max(t, 1.875 * std::fabs(to[i] - from[i]) / v);  // min-jerk peak rate = 1.875 dq / T
    }
    move_time = t;
  }

  void update(const RoverState& s, RoverCommand& c) {
    if (!arm_initialised) {
      q_cmd = s.arm_q;
      arm_initialised = true;
    }
    hold_arm(c);
    if (task >= world.mission.size()) {
      stop_wheels(c);
      return;
    }
    const MissionTask& t = world.mission[task];
    if (task_time == 0.0) task_timeout = timeout_of(t, s);
    if (task_time > task_timeout) {
      double err = kNaN;
      if (t.type == MissionTask::Type::DriveTo) err = (t.point.head<2>() - s.body.translation.head<2>()).norm();
      if (t.type == MissionTask::Type::Reach) err = (t.point - s.tool).norm();
      stop_wheels(c);
      next_task(false, err);
      return;
    }
    switch (t.type) {
      case MissionTask::Type::Wait:
        stop_wheels(c);
        if (task_time >= t.duration) next_task(true, kNaN);
        break;
      case MissionTask::Type::DriveTo: {
        const double cruise = t.speed > 0.0 ? t.speed : world.rover.speed;
        if (phase == Phase::Settle) {
          stop_wheels(c);
          if (phase_time > 0.5) next_task(true, (t.point.head<2>() - s.body.translation.head<2>()).norm());
          break;
        }
        if (drive_step(s, t.point.head<2>(), cruise, t.tolerance, c)) {
          phase = Phase::Settle;
          phase_time = 0.0;
        }
        break;
      }
      case MissionTask::Type::TurnInPlace:
        if (turn_step(s, t.heading, t.tolerance, t.rate, c)) next_task(true, kNaN);
        break;
      case MissionTask::Type::ArmJoints:
        stop_wheels(c);
        if (phase == Phase::Start) {
          begin_joint_move(q_cmd, t.q);
          phase = Phase::Move;
          phase_time = 0.0;
        }
        if (joint_move_step(c) && phase_time > move_time + 0.3) next_task(true, kNaN);
        break;
      case MissionTask::Type::ArmLine: arm_line_step(s, t, c); break;
      case MissionTask::Type::Reach: reach_step(s, t, c); break;
      case MissionTask::Type::Teleop: teleop_step(s, t, c); break;
    }
  }

  // ---- teleop: the operator's twist through the inverse wheel model, tool jog through the IK ----
  std::unique_ptr<TeleopDevice> device;
  TeleopInput input;
  Eigen::Vector3d jog_target = Eigen::Vector3d::Zero();  // arm frame

  void teleop_step(const RoverState& s, const MissionTask& t, RoverCommand& c) {
    if (phase == Phase::Start) {
      device = TeleopDevice::open(t.device);
      if (!device && t.device != "none")  // never a silent "completed" without an operator
        throw InputError(world.path + ":" + std::to_string(t.line) + ": <teleop> '" + t.name +
                         "' needs an input device (device=\"" + t.device +
                         "\"): " + teleop_unavailable_reason(t.device) +
                         "; run rover_sim in a terminal, plug in a joystick, or give device=\"none\" to skip the task");
      if (!device) {  // device="none": the task is skipped, its goal not reached
        stop_wheels(c);
        next_task(false, kNaN);
        return;
      }
      input = TeleopInput{};
      jog_target = to_arm(s, s.tool);
      phase = Phase::Move;
    }
    device->poll(input);
    if (input.quit || task_time >= t.duration) {
      stop_wheels(c);
      device.reset();
      next_task(true, kNaN);
      return;
    }
    const WheelCommand w =
        wheel_commands_from_twist(wheels, Eigen::Vector3d(input.forward * t.speed, 0.0, input.turn * t.rate));
    apply_wheels(w, c);
    if (steer_error(s, c) > 0.05) stop_wheels(c);  // let the steering turn first
    const Eigen::Vector3d next = jog_target + input.tool_step + 0.1 * control_dt * input.tool_rate;
    input.tool_step.setZero();
    Vec5 q;
    if (next != jog_target && arm_ik(next, q_cmd, q, false)) {  // out of reach: the tool stays
      jog_target = next;
      q_cmd = q;
    }
    hold_arm(c);
    tool_target = to_world(s, jog_target);
  }

  Eigen::Vector3d task_point_in_arm(const RoverState& s, const MissionTask& t, const Eigen::Vector3d& p) const {
    if (t.frame == TaskFrame::World) return to_arm(s, p);
    if (t.frame == TaskFrame::Body) return model.arm_base.rotation.transpose() * (p - model.arm_base.translation);
    return p;
  }

  // the point of the current line at parameter u in [0, 1], in the arm frame (lines in the world frame
  // are re-expressed through the measured body pose at every step)
  Eigen::Vector3d line_point(const RoverState& s, double u) const {
    const Eigen::Vector3d p = line_from + u * (line_to - line_from);
    return line_in_world ? to_arm(s, p) : p;
  }
  Eigen::Vector3d line_point_world(const RoverState& s, double u) const {
    const Eigen::Vector3d p = line_from + u * (line_to - line_from);
    return line_in_world ? p : to_world(s, p);
  }
  void begin_line(const Eigen::Vector3d& from, const Eigen::Vector3d& to, bool in_world, double line_speed) {
    line_from = from;
    line_to = to;
    line_in_world = in_world;
    line_max_dev = 0.0;
    move_time = std::max(0.5, 1.875 * (to - from).norm() / line_speed);  // min-jerk peak speed = 1.875 L / T
  }
  // one step along the line: position IK seeded with the last solution, its rate as feed-forward
  bool line_step(const RoverState& s, RoverCommand& c) {
    const double tau = phase_time / move_time, tau_next = (phase_time + control_dt) / move_time;
    Vec5 q, q_next;
    arm_ik(line_point(s, min_jerk(tau)), q_cmd, q, false);
    arm_ik(line_point(s, min_jerk(tau_next)), q, q_next, false);
    q_cmd = q;
    c.arm_q = q;
    c.arm_qd = (q_next - q) / control_dt;
    tool_target = line_point_world(s, min_jerk(tau));
    track_line_deviation(s);
    return tau >= 1.0;
  }
  // hold the end of the line, re-solving through the measured body pose
  void line_hold(const RoverState& s, RoverCommand& c) {
    Vec5 q;
    if (arm_ik(line_point(s, 1.0), q_cmd, q, false)) q_cmd = q;
    hold_arm(c);
    tool_target = line_point_world(s, 1.0);
    track_line_deviation(s);
  }
  // distance of the measured tool from the segment (m)
  void track_line_deviation(const RoverState& s) {
    const Eigen::Vector3d a = to_arm(s, s.tool) - line_point(s, 0.0), d = line_point(s, 1.0) - line_point(s, 0.0);
    const double len2 = d.squaredNorm();
    const double along = len2 > 0.0 ? std::clamp(a.dot(d) / len2, 0.0, 1.0) : 0.0;
    line_max_dev = std::max(line_max_dev, (a - along * d).norm());
  }

  // Lines fixed to the rover (arm or body frame) are planned once with plan_cartesian_line (IK
  // continuation, time scaling under the joint speed limits and the task's tool speed) and played back;
  // world-frame lines, which move in the arm frame when the body does, are solved step by step through
  // the measured body pose (line_step). A line that cannot be planned falls back to line_step.
  CartesianLine<5> plan;
  bool planned = false;
  void plan_line(const MissionTask& t) {
    planned = false;
    if (line_in_world) return;
    CartesianLineOptions o;
    o.dt = control_dt;
    o.max_tool_speed = t.speed;
    Vec5 vmax;
    for (int i = 0; i < 5; ++i) {
      const double v = model.arm.joint(i).max_velocity;
      vmax[i] = std::isfinite(v) && v > 0.0 ? v : 1.0;
    }
    plan = plan_cartesian_line(model.arm, q_cmd, line_to, vmax, o);
    planned = plan.ok() && !plan.samples.empty();
  }
  bool plan_step(const RoverState& s, RoverCommand& c) {
    const auto i = std::min(plan.samples.size() - 1, static_cast<std::size_t>(std::lround(phase_time / control_dt)));
    const CartesianLineSample<5>& p = plan.samples[i];
    q_cmd = p.q;
    c.arm_q = p.q;
    c.arm_qd = p.qd;
    tool_target = to_world(s, p.commanded);
    track_line_deviation(s);
    return i + 1 >= plan.samples.size();
  }

  void arm_line_step(const RoverState& s, const MissionTask& t, RoverCommand& c) {
    stop_wheels(c);
    if (phase == Phase::Start) {
      const bool world_frame = t.frame == TaskFrame::World;
      auto in_frame = [&](const Eigen::Vector3d& p) { return world_frame ? p : task_point_in_arm(s, t, p); };
      const Eigen::Vector3d from = t.has_from ? in_frame(t.from) : (world_frame ? s.tool : to_arm(s, s.tool));
      begin_line(from, in_frame(t.point), world_frame, t.speed);
      phase = Phase::Move;
      if (!t.has_from) plan_line(t);
      if (t.has_from) {  // first a joint move to the start of the line
        Vec5 q;
        if (!arm_ik(line_point(s, 0.0), q_cmd, q, true)) {
          next_task(false, kNaN);
          return;
        }
        const double line_time = move_time;
        begin_joint_move(q_cmd, q);
        approach_time = move_time;
        move_time = line_time;
        phase = Phase::Align;
      }
      phase_time = 0.0;
    }
    if (phase == Phase::Align) {
      const double line_time = move_time;
      move_time = approach_time;
      const bool done = joint_move_step(c) && phase_time > approach_time + 0.5;
      move_time = line_time;
      tool_target = line_point_world(s, 0.0);
      if (done) {
        phase = Phase::Move;
        phase_time = 0.0;
        plan_line(t);
      }
      return;
    }
    if (phase == Phase::Move) {
      if (planned ? plan_step(s, c) : line_step(s, c)) {
        phase = Phase::Settle;
        phase_time = 0.0;
      }
      return;
    }
    line_hold(s, c);
    if (phase_time > 0.5) {
      const double end_err = (to_arm(s, s.tool) - line_point(s, 1.0)).norm();
      next_task(end_err <= t.tolerance && line_max_dev <= t.tolerance, line_max_dev);
    }
  }

  // A reach solution for the target p (arm frame), `down` being the world's down in the arm frame: the
  // tool axis tilted from straight down towards p's horizontal direction by the first of a few angles
  // for which both p and the approach point kApproachHeight back along the axis have an IK solution
  // (the approach seeded from the target's, so that the two are on one branch).
  bool solve_reach(const Eigen::Vector3d& p, const Eigen::Vector3d& down, const Vec5& seed, Vec5& q_target,
                   Vec5& q_approach, Eigen::Vector3d& axis) {
    Eigen::Vector3d radial = p - p.dot(down) * down;
    radial = radial.norm() > 1e-6 ? radial.normalized() : down.unitOrthogonal();
    tool_down = true;
    for (double tilt_deg : {0.0, 15.0, 30.0, 45.0, 60.0}) {
      const double tilt = tilt_deg * kPi / 180.0;
      axis = std::cos(tilt) * down + std::sin(tilt) * radial;
      axis_in_arm = axis;
      if (arm_ik(p, seed, q_target, true) && arm_ik(p - kApproachHeight * axis, q_target, q_approach, false))
        return true;
    }
    return false;
  }

  // the horizontal distance from the arm base at which the target can be reached, assuming the body stands
  // level at its current height facing the target, no nearer than keeps the front wheels 0.15 m short of
  // the point (room for the object under it): the middle of the first run of distances that work, since
  // the base arrives only within a few cm and degrees
  double standoff_distance(const RoverState& s, const Eigen::Vector3d& target) {
    const double height = target.z() - (s.body.translation.z() + model.arm_base.translation.z());
    const double span = model.arm.joint(1).a + model.arm.joint(2).a;
    const double nearest =
        std::max(0.3 * span, model.geometry.a + model.geometry.wheel_radius[0] + 0.15 - model.arm_base.translation.x());
    double first = -1.0, last = -1.0;
    for (double d = nearest; d <= 0.95 * span; d += 0.02) {
      Vec5 q, q_above;
      Eigen::Vector3d axis;
      const bool ok =
          solve_reach(Eigen::Vector3d(d, 0.0, height), -Eigen::Vector3d::UnitZ(), Vec5::Zero(), q, q_above, axis);
      if (ok && first < 0.0) first = d;
      if (ok) last = d;
      if (!ok && first >= 0.0) break;
    }
    return first < 0.0 ? std::max(nearest, 0.6 * span) : 0.5 * (first + last);
  }

  void reach_step(const RoverState& s, const MissionTask& t, RoverCommand& c) {
    if (sub_drive) {
      hold_arm(c);
      if (drive_step(s, sub_goal, world.rover.speed, 0.015, c)) {
        sub_drive = false;
        sub_turn = true;
        phase = Phase::Start;
      }
      return;
    }
    if (sub_turn) {
      hold_arm(c);
      if (turn_step(s, sub_heading, 0.02, 0.4, c)) {
        sub_turn = false;
        phase = Phase::Start;
        phase_time = 0.0;
      }
      return;
    }
    stop_wheels(c);
    const Frame arm_world = arm_base_world(s);
    if (phase == Phase::Start) {
      tool_target = t.point;
      if (s.linear_velocity.norm() > 0.02 && phase_time < 2.0) return;  // let the base settle
      Vec5 q_target, q_approach;
      Eigen::Vector3d axis;
      const Eigen::Vector3d down = -arm_world.rotation.transpose().col(2);
      if (solve_reach(to_arm(s, t.point), down, q_cmd, q_target, q_approach, axis)) {
        reach_axis_world = arm_world.rotation * axis;
        begin_joint_move(q_cmd, q_approach);
        phase = Phase::Align;
        phase_time = 0.0;
      } else if (repositions < 2) {
        // stand-off: the arm base at a reachable horizontal distance from the target, facing it
        ++repositions;
        const Eigen::Vector2d here = s.body.translation.head<2>(), target = t.point.head<2>();
        Eigen::Vector2d dir = target - here;
        if (dir.norm() < 1e-6) dir = Eigen::Vector2d(std::cos(s.yaw), std::sin(s.yaw));
        dir.normalize();
        sub_goal = target - dir * (model.arm_base.translation.x() + standoff_distance(s, t.point));
        sub_heading = std::atan2(dir.y(), dir.x());
        sub_drive = true;
        phase = Phase::Start;
      } else {
        // last resort: any tool orientation, a joint move straight to the target
        tool_down = false;
        Vec5 q;
        if (arm_ik(to_arm(s, t.point), q_cmd, q, true)) {
          begin_joint_move(q_cmd, q);
          begin_line(t.point, t.point, true, t.speed);
          phase = Phase::Align;
          phase_time = 0.0;
          direct = true;
        } else {
          next_task(false, (t.point - s.tool).norm());
        }
      }
      return;
    }
    tool_down = !direct;
    axis_in_arm = arm_world.rotation.transpose() * reach_axis_world;
    const Eigen::Vector3d approach = t.point - kApproachHeight * reach_axis_world;
    if (phase == Phase::Align && direct) {
      if (joint_move_step(c) && phase_time > move_time + 0.3) {
        phase = Phase::Settle;
        phase_time = 0.0;
      }
      return;
    }
    if (phase == Phase::Align) {  // joint move to the approach point
      tool_target = approach;
      if (joint_move_step(c) && phase_time > move_time + 0.3) {
        begin_line(approach, t.point, true, t.speed);
        phase = Phase::Move;
        phase_time = 0.0;
      }
      return;
    }
    if (phase == Phase::Move) {  // along the tool axis onto the target
      if (line_step(s, c)) {
        phase = Phase::Settle;
        phase_time = 0.0;
      }
      return;
    }
    line_hold(s, c);
    const double err = (t.point - s.tool).norm();
    if ((err <= 0.5 * t.tolerance && phase_time > 0.5) || phase_time > 3.0) next_task(err <= t.tolerance, err);
  }
};

MissionController::MissionController() : impl_(std::make_unique<Impl>()) {}
MissionController::~MissionController() = default;

void MissionController::start(const RoverModel& model, const WorldDescription& world) {
  impl_->model = model;
  impl_->world = world;
  impl_->wheels = RockerBogieModel(model.geometry);
  impl_->control_dt = 1.0 / world.rover.control_rate;
  impl_->reports.reserve(world.mission.size());
}

void MissionController::update(const RoverState& state, RoverCommand& command) {
  impl_->last_state = state;
  impl_->have_state = true;
  impl_->update(state, command);
  impl_->phase_time += impl_->control_dt;
  impl_->task_time += impl_->control_dt;
}

bool MissionController::finished() const {
  return impl_->task >= impl_->world.mission.size();
}

bool MissionController::real_time() const {
  return !finished() && impl_->world.mission[impl_->task].type == MissionTask::Type::Teleop && impl_->device != nullptr;
}

bool MissionController::driving() const {
  if (finished()) return false;
  const auto type = impl_->world.mission[impl_->task].type;
  return (type == MissionTask::Type::DriveTo && impl_->phase == Impl::Phase::Move) || impl_->sub_drive;
}

Eigen::Vector3d MissionController::tool_target() const {
  return impl_->tool_target;
}
std::vector<GoalReport> MissionController::goals() const {
  return impl_->reports;
}

void MissionController::overlays(std::vector<std::vector<Eigen::Vector3d>>& lines) const {
  const Impl& m = *impl_;
  lines.clear();
  if (finished() || !m.have_state) return;
  const RoverState& s = m.last_state;
  const MissionTask& t = m.world.mission[m.task];
  const bool drive = (t.type == MissionTask::Type::DriveTo && !m.turning_first) || m.sub_drive;
  if (drive) {
    const Eigen::Vector2d goal = m.sub_drive ? m.sub_goal : Eigen::Vector2d(t.point.head<2>());
    const Eigen::Vector3d pose(s.body.translation.x(), s.body.translation.y(), s.yaw);
    const IcrSolution icr = solve_icr(pose, goal);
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
      arc.emplace_back(goal.x(), goal.y(), z);
    }
    lines.push_back(std::move(arc));
  }
  if ((t.type == MissionTask::Type::ArmLine || t.type == MissionTask::Type::Reach) && !m.sub_drive && !m.sub_turn &&
      m.phase != Impl::Phase::Start)
    lines.push_back({m.line_point_world(s, 0.0), m.line_point_world(s, 1.0)});
}

}  // namespace mobmanip::sim
