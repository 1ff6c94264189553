// Outcome checks, run metrics, pacing and progress of one run.

#include "run_monitor.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <thread>

#include "mobmanip/angles.hpp"
#include "mobmanip/stability.hpp"

namespace mobmanip::sim {

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::Completed: return "completed";
    case Outcome::Timeout: return "timeout";
    case Outcome::TippedOver: return "tipped_over";
    case Outcome::Stuck: return "stuck";
    case Outcome::Diverged: return "diverged";
  }
  return "unknown";
}

std::ostream& operator<<(std::ostream& out, Outcome outcome) {
  return out << outcome_name(outcome);
}

namespace detail {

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

// ---- outcomes ---------------------------------------------------------------------------------------------

OutcomeMonitor::OutcomeMonitor(const OutcomeSettings& settings, const RoverState& start)
    : settings_(settings), stuck_anchor_(start.body.translation.head<2>()) {}

std::optional<Outcome> OutcomeMonitor::diverged(const Simulation& sim) const {
  double lin = 0.0, ang = 0.0;
  sim.max_speeds(lin, ang);
  if (!sim.finite() || lin > settings_.max_linear_speed || ang > settings_.max_angular_speed) return Outcome::Diverged;
  return std::nullopt;
}

std::optional<Outcome> OutcomeMonitor::after_step(const RoverState& s, const Controller& controller) {
  if (std::fabs(s.roll) > settings_.tip_angle || std::fabs(s.pitch) > settings_.tip_angle ||
      s.body.rotation(2, 2) < 0.0)
    return Outcome::TippedOver;
  // stuck: the controller drives, yet the body stays within stuck_distance for stuck_time
  if (controller.driving()) {
    if ((s.body.translation.head<2>() - stuck_anchor_).norm() > settings_.stuck_distance) {
      stuck_anchor_ = s.body.translation.head<2>();
      stuck_since_ = s.time;
    } else if (s.time - stuck_since_ > settings_.stuck_time) {
      return Outcome::Stuck;
    }
  } else {
    stuck_anchor_ = s.body.translation.head<2>();
    stuck_since_ = s.time;
  }
  if (controller.finished()) return Outcome::Completed;
  return std::nullopt;
}

// ---- metrics ----------------------------------------------------------------------------------------------

RunMetrics::RunMetrics(const Simulation& sim)
    : min_margin_(std::numeric_limits<double>::infinity()), last_pos_(sim.state().body.translation) {
  const RoverModel& m = sim.model();
  wheel_radius_ = m.geometry.wheel_radius;
  for (int side = 0; side < 2; ++side) {
    const int j = m.rocker_joints[static_cast<std::size_t>(side)];
    rocker_link_[side] = j >= 0 ? m.joints[static_cast<std::size_t>(j)].child_link : -1;
  }
}

void RunMetrics::after_step(const Simulation& sim) {
  const RoverState& s = sim.state();
  distance_ += (s.body.translation - last_pos_).head<2>().norm();
  last_pos_ = s.body.translation;
  max_roll_ = std::max(max_roll_, std::fabs(s.roll) * kRadToDeg);
  max_pitch_ = std::max(max_pitch_, std::fabs(s.pitch) * kRadToDeg);
  if (rocker_link_[0] >= 0 && rocker_link_[1] >= 0) {  // the differential: body pitch = mean rocker pitch
    const double pl = roll_pitch_yaw(sim.link_pose(rocker_link_[0]).rotation).y();
    const double pr = roll_pitch_yaw(sim.link_pose(rocker_link_[1]).rotation).y();
    max_differential_error_ = std::max(max_differential_error_, std::fabs(s.pitch - 0.5 * (pl + pr)) * kRadToDeg);
  }
  if (!sim.world().soils.empty()) add_soil(s);
  if (s.time >= kLoadSettleTime) add_loads(s);
}

void RunMetrics::add_loads(const RoverState& s) {
  LoadPeaks& p = loads_;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    p.motor_torque_nm = std::max(p.motor_torque_nm, std::fabs(s.wheel_motor_torque[i]));
    p.normal_force_n = std::max(p.normal_force_n, s.wheel_normal_force[i]);
    if (s.wheel_normal_force[i] > 0.0 && std::fabs(s.wheel_rate[i]) * wheel_radius_[i] >= kDrivenRimSpeed)
      p.slip = std::max(p.slip, std::fabs(s.wheel_slip[i]));
  }
  for (std::size_t k = 0; k < s.joint_loads.size(); ++k) {
    const JointLoad& l = s.joint_loads[k];
    if (!l.present) continue;
    p.present[k] = true;
    p.force_n[k] = std::max(p.force_n[k], l.force.norm());
    p.moment_nm[k] = std::max(p.moment_nm[k], l.moment());
    p.torque_nm[k] = std::max(p.torque_nm[k], std::fabs(l.axial_torque()));
  }
}

void RunMetrics::add_soil(const RoverState& s) {
  has_soil_ = true;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    if (!s.wheel_on_soil[i] || !(s.wheel_sinkage[i] > 0.0)) continue;
    max_sinkage_ = std::max(max_sinkage_, s.wheel_sinkage[i]);
    max_slip_ = std::max(max_slip_, std::fabs(s.wheel_slip[i]));
    max_soil_force_ = std::max(max_soil_force_, s.wheel_soil_force[i]);
    if (std::fabs(s.wheel_rate[i]) > 0.01) {
      slip_sum_ += s.wheel_slip[i];
      ++slip_samples_;
    }
  }
}

void RunMetrics::add_margin(double margin) {
  if (std::isfinite(margin)) min_margin_ = std::min(min_margin_, margin);
}

void RunMetrics::fill(RunSummary& sum) const {
  sum.distance_m = distance_;
  sum.max_roll_deg = max_roll_;
  sum.max_pitch_deg = max_pitch_;
  sum.max_differential_error_deg = max_differential_error_;
  sum.has_soil = has_soil_;
  sum.loads = loads_;
  sum.soil_max_sinkage_m = max_sinkage_;
  sum.soil_max_slip = max_slip_;
  sum.soil_max_normal_force_n = max_soil_force_;
  sum.soil_mean_slip = slip_samples_ > 0 ? slip_sum_ / static_cast<double>(slip_samples_) : 0.0;
  sum.min_stability_margin = std::isfinite(min_margin_) ? min_margin_ : std::numeric_limits<double>::quiet_NaN();
}

// ---- pacing and progress ----------------------------------------------------------------------------------

void RealTimePacer::pace(bool real_time, double sim_time) {
  using Clock = std::chrono::steady_clock;
  if (!real_time) {
    pacing_ = false;
    return;
  }
  if (!pacing_) {
    pacing_ = true;
    wall_start_ = Clock::now();
    sim_start_ = sim_time;
  }
  const auto due =
      wall_start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(sim_time - sim_start_));
  if (due > Clock::now()) std::this_thread::sleep_until(due);
}

ProgressLine::ProgressLine(bool enabled, std::string world, double duration)
    : enabled_(enabled && isatty(fileno(stderr))),
      world_(std::move(world)),
      duration_(duration),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressLine::update(const RoverState& s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ <= std::chrono::milliseconds(250)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r%s  t=%7.2f/%.0f s  x=%6.2f y=%6.2f  rtf=%5.1f ", world_.c_str(), s.time, duration_,
               s.body.translation.x(), s.body.translation.y(), wall > 0 ? s.time / wall : 0.0);
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace detail
}  // namespace mobmanip::sim
