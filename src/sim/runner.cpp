// One run: world + rover + controller, the step loop, outcome detection, telemetry CSV and summary JSON.

#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <thread>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/output_file.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/telemetry.hpp"
#include "mobmanip/stability.hpp"
#include "text.hpp"

namespace mobmanip::sim {
namespace {

using detail::json_number;
using detail::json_string;

// force-angle margin (rad) of the support polygon of the wheels in contact (all six when fewer than 3)
double stability_margin(const RoverState& s, double mass, const Eigen::Vector3d& gravity) {
  std::array<Eigen::Vector3d, kWheelCount> pts;
  int n = 0;
  for (int pass = 0; pass < 2 && n < 3; ++pass) {
    n = 0;
    for (int i = 0; i < kWheelCount; ++i) {
      const auto si = static_cast<std::size_t>(i);
      if (pass == 0 && !s.wheel_contact[si]) continue;
      pts[static_cast<std::size_t>(n++)] = s.wheel_ground[si];
    }
  }
  MassPoint com;
  com.mass = mass;
  com.position = s.com;
  const StabilityResult r = force_angle_stability(pts.data(), n, com, gravity);
  return r.status == StabilityStatus::Ok ? r.min_force_angle : std::numeric_limits<double>::quiet_NaN();
}

void write_row(OutputFile& f, const RoverState& s, const Eigen::Vector3d& tool_cmd, double margin) {
  char buf[1024];
  const std::size_t n = format_telemetry_row(TelemetrySample{s, tool_cmd, margin}, buf, sizeof buf);
  f.write(buf, n);
}

}  // namespace

std::string summary_json(const RunSummary& s) {
  std::ostringstream o;
  o << "{\n";
  o << "  \"world\": " << json_string(s.world) << ",\n";
  o << "  \"seed\": " << s.seed << ",\n";
  o << "  \"dt\": " << json_number(s.dt) << ",\n";
  o << "  \"steps\": " << s.steps << ",\n";
  o << "  \"sim_time_s\": " << json_number(s.sim_time_s) << ",\n";
  o << "  \"wall_time_s\": " << json_number(s.wall_time_s) << ",\n";
  o << "  \"real_time_factor\": " << json_number(s.real_time_factor) << ",\n";
  o << "  \"outcome\": " << json_string(s.outcome) << ",\n";
  o << "  \"interrupted\": " << (s.interrupted ? "true" : "false") << ",\n";
  o << "  \"distance_m\": " << json_number(s.distance_m) << ",\n";
  o << "  \"max_roll_deg\": " << json_number(s.max_roll_deg) << ",\n";
  o << "  \"max_pitch_deg\": " << json_number(s.max_pitch_deg) << ",\n";
  o << "  \"min_stability_margin\": " << json_number(s.min_stability_margin) << ",\n";
  o << "  \"max_differential_error_deg\": " << json_number(s.max_differential_error_deg) << ",\n";
  o << "  \"final_pose\": {\"x\": " << json_number(s.final_x) << ", \"y\": " << json_number(s.final_y)
    << ", \"z\": " << json_number(s.final_z) << ", \"roll\": " << json_number(s.final_roll)
    << ", \"pitch\": " << json_number(s.final_pitch) << ", \"yaw\": " << json_number(s.final_yaw) << "},\n";
  o << "  \"goals\": [";
  for (std::size_t i = 0; i < s.goals.size(); ++i) {
    const GoalReport& g = s.goals[i];
    o << (i ? ",\n" : "\n") << "    {\"name\": " << json_string(g.name)
      << ", \"reached\": " << (g.reached ? "true" : "false") << ", \"error_m\": " << json_number(g.error_m) << "}";
  }
  o << (s.goals.empty() ? "],\n" : "\n  ],\n");
  o << "  \"frames_written\": " << s.frames_written << ",\n";
  o << "  \"telemetry_rows\": " << s.telemetry_rows << ",\n";
  o << "  \"mean_step_us\": " << json_number(s.mean_step_us, "%.3f") << ",\n";
  o << "  \"mean_contacts\": " << json_number(s.mean_contacts, "%.3f") << "\n";
  o << "}\n";
  return o.str();
}

RunSummary run_simulation(const RunOptions& opt) {
  using Clock = std::chrono::steady_clock;
  WorldDescription world = load_world(opt.world_path);
  for (const auto& kv : opt.overrides) apply_world_override(world, kv.first, kv.second);
  if (opt.duration >= 0.0) world.duration = opt.duration;
  if (opt.seed >= 0) world.seed = static_cast<std::uint64_t>(opt.seed);
  if (opt.dt > 0.0) world.physics.dt = opt.dt;

  RoverModel model = load_rover_model(world.rover.urdf);
  Simulation sim(world, model);
  MissionController mission;
  Controller& controller = opt.controller ? *opt.controller : static_cast<Controller&>(mission);
  controller.start(sim.model(), sim.world());

  // both opened now, under temporary names: a bad path fails before the run, a killed run leaves no torn file
  OutputFile telemetry(opt.telemetry_path, "--telemetry");
  OutputFile summary_file(opt.summary_path, "--summary");
  telemetry.write(telemetry_header() + "\n");

  RunSummary sum;
  sum.world = world.name;
  sum.seed = world.seed;
  sum.dt = world.physics.dt;
  const double dt = world.physics.dt;
  const long total_steps = static_cast<long>(std::llround(world.duration / dt));
  const long control_every = std::max(1L, static_cast<long>(std::llround(1.0 / (world.rover.control_rate * dt))));
  const long telemetry_every = std::max(1L, static_cast<long>(std::llround(1.0 / (world.telemetry_rate * dt))));
  const long frame_every = opt.fps > 0.0 ? std::max(1L, static_cast<long>(std::llround(1.0 / (opt.fps * dt)))) : 0;
  double total_mass = 0.0;
  for (const auto& l : sim.model().links) total_mass += l.inertial.mass;
  const Eigen::Vector3d gravity = effective_gravity(world.physics);  // tilted on a slope

  RoverCommand command;
  command.arm_q = sim.state().arm_q;
  ScenePoses poses;
  if (opt.frame_sink) opt.frame_sink->begin(sim.scene());

  // CPU time of this thread too: on a shared machine the wall clock also counts other processes' time
  auto thread_cpu = []() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  const double cpu_start = thread_cpu();
  const bool tty = opt.progress && isatty(fileno(stderr));
  const auto wall_start = Clock::now();
  auto last_progress = wall_start;
  double step_wall = 0.0;
  Eigen::Vector3d last_pos = sim.state().body.translation;
  Eigen::Vector2d stuck_anchor = last_pos.head<2>();
  double stuck_since = 0.0;
  sum.min_stability_margin = std::numeric_limits<double>::infinity();
  std::string outcome;
  bool pacing = false;
  Clock::time_point pace_wall;
  double pace_sim = 0.0;
  const int rocker_l = sim.model().rocker_joints[0] >= 0
                           ? sim.model().joints[static_cast<std::size_t>(sim.model().rocker_joints[0])].child_link
                           : -1;
  const int rocker_r = sim.model().rocker_joints[1] >= 0
                           ? sim.model().joints[static_cast<std::size_t>(sim.model().rocker_joints[1])].child_link
                           : -1;

  double margin = std::numeric_limits<double>::quiet_NaN();
  auto record = [&](long step) {
    const RoverState& s = sim.state();
    if (step % control_every == 0 || step % telemetry_every == 0) {  // at the control and telemetry rates
      margin = stability_margin(s, total_mass, gravity);
      if (std::isfinite(margin)) sum.min_stability_margin = std::min(sum.min_stability_margin, margin);
    }
    if (telemetry.is_open() && step % telemetry_every == 0) {
      write_row(telemetry, s, controller.tool_target(), margin);
      ++sum.telemetry_rows;
    }
    if (opt.frame_sink && frame_every > 0 && step % frame_every == 0) {
      sim.scene_poses(poses);
      controller.overlays(poses.overlay_lines);
      opt.frame_sink->frame(poses);
    }
  };

  try {
    record(0);
    long step = 0;
    for (; step < total_steps; ++step) {
      if (opt.interrupt && opt.interrupt->load(std::memory_order_relaxed)) {
        sum.interrupted = true;
        outcome = "timeout";
        break;
      }
      if (step % control_every == 0) {
        controller.update(sim.state(), command);
        sim.set_command(command);
        // an operator in the loop: keep simulated time from running ahead of the wall clock
        if (controller.real_time()) {
          if (!pacing) {
            pacing = true;
            pace_wall = Clock::now();
            pace_sim = sim.state().time;
          }
          const auto due = pace_wall + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(sim.state().time - pace_sim));
          if (due > Clock::now()) std::this_thread::sleep_until(due);
        } else {
          pacing = false;
        }
      }
      const auto t0 = Clock::now();
      sim.step();
      step_wall += std::chrono::duration<double>(Clock::now() - t0).count();
      const RoverState& s = sim.state();

      // outcome checks
      double lin = 0.0, ang = 0.0;
      sim.max_speeds(lin, ang);
      if (!sim.finite() || lin > world.outcome.max_linear_speed || ang > world.outcome.max_angular_speed) {
        outcome = "diverged";
        ++step;
        break;
      }
      sum.distance_m += (s.body.translation - last_pos).head<2>().norm();
      last_pos = s.body.translation;
      sum.max_roll_deg = std::max(sum.max_roll_deg, std::fabs(s.roll) * kRadToDeg);
      sum.max_pitch_deg = std::max(sum.max_pitch_deg, std::fabs(s.pitch) * kRadToDeg);
      if (rocker_l >= 0 && rocker_r >= 0) {
        const double pl = roll_pitch_yaw(sim.link_pose(rocker_l).rotation).y();
        const double pr = roll_pitch_yaw(sim.link_pose(rocker_r).rotation).y();
        sum.max_differential_error_deg =
            std::max(sum.max_differential_error_deg, std::fabs(s.pitch - 0.5 * (pl + pr)) * kRadToDeg);
      }
      record(step + 1);
      if (std::fabs(s.roll) > world.outcome.tip_angle || std::fabs(s.pitch) > world.outcome.tip_angle ||
          s.body.rotation(2, 2) < 0.0) {
        outcome = "tipped_over";
        ++step;
        break;
      }
      if (controller.driving()) {
        if ((s.body.translation.head<2>() - stuck_anchor).norm() > world.outcome.stuck_distance) {
          stuck_anchor = s.body.translation.head<2>();
          stuck_since = s.time;
        } else if (s.time - stuck_since > world.outcome.stuck_time) {
          outcome = "stuck";
          ++step;
          break;
        }
      } else {
        stuck_anchor = s.body.translation.head<2>();
        stuck_since = s.time;
      }
      if (controller.finished()) {
        outcome = "completed";
        ++step;
        break;
      }
      if (tty) {
        const auto now = Clock::now();
        if (now - last_progress > std::chrono::milliseconds(250)) {
          last_progress = now;
          const double wall = std::chrono::duration<double>(now - wall_start).count();
          std::fprintf(stderr, "\r%s  t=%7.2f/%.0f s  x=%6.2f y=%6.2f  rtf=%5.1f ", world.name.c_str(), s.time,
                       world.duration, s.body.translation.x(), s.body.translation.y(), wall > 0 ? s.time / wall : 0.0);
          std::fflush(stderr);
        }
      }
    }
    if (outcome.empty()) outcome = world.mission.empty() ? "completed" : "timeout";
    sum.steps = sim.steps();
  } catch (...) {
    // a run that fails midway keeps what it wrote: the telemetry rows so far, the frames so far
    try {
      telemetry.commit();
    } catch (const OutputError&) {  // the failure being reported may be this very file's
    }
    if (opt.frame_sink) opt.frame_sink->end();
    throw;
  }
  if (tty) std::fprintf(stderr, "\n");

  const RoverState& s = sim.state();
  sum.outcome = outcome;
  sum.sim_time_s = s.time;
  sum.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  sum.real_time_factor = sum.wall_time_s > 0.0 ? sum.sim_time_s / sum.wall_time_s : 0.0;
  sum.cpu_time_s = thread_cpu() - cpu_start;
  sum.cpu_real_time_factor = sum.cpu_time_s > 0.0 ? sum.sim_time_s / sum.cpu_time_s : 0.0;
  sum.mean_step_us = sum.steps > 0 ? 1e6 * step_wall / static_cast<double>(sum.steps) : 0.0;
  if (sum.steps > 0) {
    const StepTiming& t = sim.timing();
    const double n = static_cast<double>(sum.steps);
    sum.mean_collide_us = 1e6 * t.collide_s / n;
    sum.mean_solve_us = 1e6 * t.solve_s / n;
    sum.mean_contacts = static_cast<double>(t.contacts) / n;
  }
  if (!std::isfinite(sum.min_stability_margin)) sum.min_stability_margin = std::numeric_limits<double>::quiet_NaN();
  sum.final_x = s.body.translation.x();
  sum.final_y = s.body.translation.y();
  sum.final_z = s.body.translation.z();
  sum.final_roll = s.roll * kRadToDeg;
  sum.final_pitch = s.pitch * kRadToDeg;
  sum.final_yaw = s.yaw * kRadToDeg;
  sum.goals = controller.goals();
  if (opt.frame_sink) sum.frames_written = opt.frame_sink->end();
  telemetry.commit();
  if (summary_file.is_open()) {
    summary_file.write(summary_json(sum));
    summary_file.commit();
  }
  return sum;
}

}  // namespace mobmanip::sim
