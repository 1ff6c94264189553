// One run: world + rover + controller through the control loop, with the outcome monitor, the run's
// metrics, telemetry rows and frames at their rates, and the summary JSON at the end.

#include <time.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "camera_image_file.hpp"
#include "lidar_scan_file.hpp"
#include "mobmanip/angles.hpp"
#include "mobmanip/sim/control_loop.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/link_tree.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/output_file.hpp"
#include "mobmanip/sim/package_path.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/telemetry.hpp"
#include "run_monitor.hpp"
#include "text.hpp"
#include "wheel_bench_run.hpp"

namespace mobmanip::sim {
namespace {

using detail::json_number;
using detail::json_string;

// steps between two events at `rate_hz` (at least 1)
long every(double rate_hz, double dt) {
  return std::max(1L, static_cast<long>(std::llround(1.0 / (rate_hz * dt))));
}

// CPU time of this thread: on a shared machine the wall clock also counts other processes' time
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// the timing, final pose and goals of a finished run
void fill_end(const Simulation& sim, const ControlLoop& loop, const Controller& controller, double wall_s, double cpu_s,
              RunSummary& sum) {
  const RoverState& s = sim.state();
  sum.steps = sim.steps();
  sum.sim_time_s = s.time;
  sum.wall_time_s = wall_s;
  sum.real_time_factor = wall_s > 0.0 ? s.time / wall_s : 0.0;
  sum.cpu_time_s = cpu_s;
  sum.cpu_real_time_factor = cpu_s > 0.0 ? s.time / cpu_s : 0.0;
  if (sum.steps > 0) {
    const double n = static_cast<double>(sum.steps);
    const StepTiming& t = sim.timing();
    sum.mean_step_us = 1e6 * loop.physics_wall_s() / n;
    sum.mean_collide_us = 1e6 * t.collide_s / n;
    sum.mean_solve_us = 1e6 * t.solve_s / n;
    sum.mean_contacts = static_cast<double>(t.contacts) / n;
  }
  sum.final_x = s.body.translation.x();
  sum.final_y = s.body.translation.y();
  sum.final_z = s.body.translation.z();
  sum.final_roll = s.roll * kRadToDeg;
  sum.final_pitch = s.pitch * kRadToDeg;
  sum.final_yaw = s.yaw * kRadToDeg;
  sum.goals = controller.goals();
}

// "loads": the wheels' peaks, then each joint the rover has
void write_loads(std::ostream& o, const LoadPeaks& p) {
  o << "  \"loads\": {\"max_motor_torque_nm\": " << json_number(p.motor_torque_nm)
    << ", \"max_normal_force_n\": " << json_number(p.normal_force_n) << ", \"max_slip\": " << json_number(p.slip)
    << ", \"joints\": {";
  bool first = true;
  for (int k = 0; k < kLoadJointCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!p.present[i]) continue;
    o << (first ? "" : ", ") << json_string(load_joint_name(k)) << ": {\"max_force_n\": " << json_number(p.force_n[i])
      << ", \"max_moment_nm\": " << json_number(p.moment_nm[i])
      << ", \"max_torque_nm\": " << json_number(p.torque_nm[i]) << "}";
    first = false;
  }
  o << "}},\n";
}

}  // namespace

namespace {

// the keys every run has, from "seed" to "distance_m"
void write_run_keys(std::ostream& o, const RunSummary& s) {
  o << "  \"seed\": " << s.seed << ",\n";
  o << "  \"dt\": " << json_number(s.dt) << ",\n";
  o << "  \"steps\": " << s.steps << ",\n";
  o << "  \"sim_time_s\": " << json_number(s.sim_time_s) << ",\n";
  o << "  \"wall_time_s\": " << json_number(s.wall_time_s) << ",\n";
  o << "  \"real_time_factor\": " << json_number(s.real_time_factor) << ",\n";
  o << "  \"outcome\": " << json_string(outcome_name(s.outcome)) << ",\n";
  o << "  \"interrupted\": " << (s.interrupted ? "true" : "false") << ",\n";
  o << "  \"distance_m\": " << json_number(s.distance_m) << ",\n";
}

// a rover's attitudes, margins, soil and loads
void write_rover_metrics(std::ostream& o, const RunSummary& s) {
  o << "  \"max_roll_deg\": " << json_number(s.max_roll_deg) << ",\n";
  o << "  \"max_pitch_deg\": " << json_number(s.max_pitch_deg) << ",\n";
  o << "  \"min_stability_margin\": " << json_number(s.min_stability_margin) << ",\n";
  o << "  \"max_differential_error_deg\": " << json_number(s.max_differential_error_deg) << ",\n";
  if (s.has_soil)
    o << "  \"soil\": {\"max_sinkage_m\": " << json_number(s.soil_max_sinkage_m)
      << ", \"max_slip\": " << json_number(s.soil_max_slip) << ", \"mean_slip\": " << json_number(s.soil_mean_slip)
      << ", \"max_normal_force_n\": " << json_number(s.soil_max_normal_force_n) << "},\n";
  write_loads(o, s.loads);
}

// "wheel_bench": the rig and the points measured, with the telemetry's columns
void write_wheel_bench(std::ostream& o, const WheelBenchCurve& b) {
  o << "  \"wheel_bench\": {\"soil\": " << json_string(b.soil) << ", \"radius_m\": " << json_number(b.rig.wheel.radius)
    << ", \"width_m\": " << json_number(b.rig.wheel.width) << ", \"wheel_mass_kg\": " << json_number(b.rig.wheel_mass)
    << ", \"load_n\": " << json_number(b.rig.load) << ", \"speed_m_s\": " << json_number(b.rig.speed)
    << ", \"settle_s\": " << json_number(b.rig.settle) << ", \"measure_s\": " << json_number(b.rig.measure)
    << ", \"points_planned\": " << b.points_planned << ", \"points\": [";
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    o << (i ? ",\n" : "\n") << "    {";
    bool first = true;
    for (const WheelBenchColumn& c : wheel_bench_columns()) {
      o << (first ? "" : ", ") << json_string(c.name) << ": " << json_number(b.points[i].*c.value);
      first = false;
    }
    o << "}";
  }
  o << (b.points.empty() ? "]}\n" : "\n  ]}\n");
}

}  // namespace

std::string summary_json(const RunSummary& s) {
  std::ostringstream o;
  o << "{\n";
  o << "  \"world\": " << json_string(s.world) << ",\n";
  if (!s.wheel_bench)
    o << "  \"rover\": {\"urdf\": " << json_string(s.rover) << ", \"arm_joints\": " << s.arm_joints
      << ", \"arm_closed_form\": " << (s.arm_closed_form ? "true" : "false") << "},\n";
  write_run_keys(o, s);
  if (!s.wheel_bench) write_rover_metrics(o, s);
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
  if (s.wheel_bench)
    write_wheel_bench(o, *s.wheel_bench);
  else
    o << "  \"mean_contacts\": " << json_number(s.mean_contacts, "%.3f") << "\n";
  o << "}\n";
  return o.str();
}

WorldDescription load_run_world(const RunOptions& opt) {
  WorldDescription world = load_world(opt.world_path);
  if (!opt.rover.empty()) world.rover.urdf = find_rover_urdf(opt.rover, "option --rover");
  for (const auto& kv : opt.overrides) apply_world_override(world, kv.first, kv.second);
  if (opt.duration >= 0.0) world.duration = opt.duration;
  if (opt.seed >= 0) world.seed = static_cast<std::uint64_t>(opt.seed);
  if (opt.dt > 0.0) world.physics.dt = opt.dt;
  return world;
}

void select_world_camera(const std::string& world_path, FrameOutputOptions& r) {
  if (r.camera == "chase" || r.camera == "side" || r.camera == "top") return;
  const WorldDescription w = load_world(world_path);
  std::string names = "chase, side, top";
  for (const auto& c : w.cameras) {
    if (c.name == r.camera) {
      r.fixed = true;
      r.fixed_eye = c.eye;
      r.fixed_target = c.target;
      r.fov_deg = c.fov_deg;
      return;
    }
    names += ", " + c.name;
  }
  throw InputError("option --camera: '" + r.camera + "' is not one of " + names + " (the built-in cameras and the " +
                   "<camera> elements of " + world_path + ")");
}

namespace {

// the wheels in contact, their contact points and forces, and the centre of mass (for the viewer's overlays)
void fill_support(const RoverState& s, ScenePoses& poses) {
  poses.contact_points.clear();
  poses.contact_forces.clear();
  for (std::size_t i = 0; i < s.wheel_contact.size(); ++i) {
    if (!s.wheel_contact[i]) continue;
    poses.contact_points.push_back(s.wheel_ground[i]);
    poses.contact_forces.push_back(s.wheel_contact_force[i]);
  }
  poses.centre_of_mass = s.com;
}

// A run's files, all opened before it starts under temporary names: a bad path fails before the run, a
// killed run leaves no torn file.
struct RunOutputs {
  OutputFile telemetry, summary;
  detail::LidarScanFiles scans;
  detail::CameraImageFiles images;

  RunOutputs(const RunOptions& opt, const Simulation& sim)
      : telemetry(opt.telemetry_path, "--telemetry"), summary(opt.summary_path, "--summary") {
    telemetry.write(telemetry_header(sim.model().arm_dof(), telemetry_groups(sim.state())) + "\n");
    if (opt.sensors_out_dir.empty()) return;
    scans = detail::LidarScanFiles(opt.sensors_out_dir, sim.world().sensors.lidars);
    images = detail::CameraImageFiles(opt.sensors_out_dir, sim.world().sensors.cameras);
  }
  // the telemetry rows and the scans so far, after a failure
  void keep_partial() {
    try {
      telemetry.commit();
      scans.commit();
    } catch (const OutputError&) {  // the failure being reported may be this very file's
    }
  }
  void commit(const RunSummary& sum) {
    telemetry.commit();
    scans.commit();
    if (summary.is_open()) {
      summary.write(summary_json(sum));
      summary.commit();
    }
  }
};

}  // namespace

RunSummary run_simulation(const RunOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const WorldDescription world = load_run_world(opt);
  if (world.wheel_bench.enabled) return detail::run_wheel_bench_world(opt, world);
  RoverModel model = load_rover_model(world.rover.urdf);
  Simulation sim(world, model, opt.camera_renderer);
  MissionController mission(opt.teleop_device);
  Controller& controller = opt.controller ? *opt.controller : static_cast<Controller&>(mission);
  controller.start(sim.model(), sim.world());

  RunOutputs out(opt, sim);
  OutputFile& telemetry = out.telemetry;

  RunSummary sum;
  sum.world = world.name;
  sum.rover = world.rover.urdf;
  sum.arm_joints = sim.model().arm_dof();
  sum.arm_closed_form = sim.model().arm_closed_form.has_value();
  sum.seed = world.seed;
  sum.dt = world.physics.dt;
  const double dt = world.physics.dt;
  const long total_steps = static_cast<long>(std::llround(world.duration / dt));
  const long telemetry_every = every(world.telemetry_rate, dt);
  const long frame_every = opt.fps > 0.0 ? every(opt.fps, dt) : 0;
  const double total_mass = LinkTree(sim.model()).total_mass();
  const Eigen::Vector3d gravity = effective_gravity(world.physics);  // tilted on a slope

  ControlLoop loop(sim, controller);
  detail::OutcomeMonitor monitor(world.outcome, sim.state());
  detail::RunMetrics metrics(sim);
  detail::RealTimePacer pacer;
  detail::ProgressLine progress(opt.progress, world.name, world.duration);
  ScenePoses poses;
  if (opt.frame_sink) opt.frame_sink->begin(sim.scene());
  const double cpu_start = thread_cpu_s();
  const auto wall_start = Clock::now();

  // telemetry, the stability margin and frames at their rates, for the state after `step` steps
  double margin = std::numeric_limits<double>::quiet_NaN();
  auto record = [&](long step) {
    const RoverState& s = sim.state();
    if (step % loop.control_every() == 0 || step % telemetry_every == 0) {
      margin = detail::stability_margin(s, total_mass, gravity);
      metrics.add_margin(margin);
    }
    if (telemetry.is_open() && step % telemetry_every == 0) {
      char row[2048];
      telemetry.write(row, format_telemetry_row(TelemetrySample{s, controller.tool_target(), margin}, row, sizeof row));
      ++sum.telemetry_rows;
    }
    out.scans.write_new(sim.sensors());
    out.images.write_new(sim.sensors());
    if (opt.frame_sink && frame_every > 0 && step % frame_every == 0) {
      sim.scene_poses(poses);
      controller.overlays(poses.overlay_lines);
      poses.roll = s.roll;
      poses.pitch = s.pitch;
      poses.stability_margin = margin;
      fill_support(s, poses);
      opt.frame_sink->frame(poses);
    }
  };

  std::optional<Outcome> outcome;
  try {
    record(0);
    for (long step = 0; step < total_steps && !outcome; ++step) {
      if (opt.interrupt && opt.interrupt->load(std::memory_order_relaxed)) {
        sum.interrupted = true;
        outcome = Outcome::Timeout;
        break;
      }
      if (loop.step()) pacer.pace(controller.real_time(), sim.state().time);
      outcome = monitor.diverged(sim);
      if (outcome) break;
      metrics.after_step(sim);
      record(step + 1);
      outcome = monitor.after_step(sim.state(), controller);
      progress.update(sim.state());
    }
    if (!outcome) outcome = world.mission.empty() ? Outcome::Completed : Outcome::Timeout;
  } catch (...) {
    out.keep_partial();  // a run that fails midway keeps what it wrote
    if (opt.frame_sink) opt.frame_sink->end();
    throw;
  }
  progress.finish();

  sum.outcome = *outcome;
  fill_end(sim, loop, controller, std::chrono::duration<double>(Clock::now() - wall_start).count(),
           thread_cpu_s() - cpu_start, sum);
  metrics.fill(sum);
  if (opt.frame_sink) sum.frames_written = opt.frame_sink->end();
  out.commit(sum);
  return sum;
}

}  // namespace mobmanip::sim
