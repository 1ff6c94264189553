#pragma once
// The parts of one run besides the loop (internal): the outcome checks, the run's metrics, real-time
// pacing for an operator, the progress line, the stability margin of a state.

#include <Eigen/Core>
#include <array>
#include <chrono>
#include <optional>
#include <string>

#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace mobmanip::sim::detail {

/// Force-angle margin (rad) of the support polygon of the wheels in contact (all six when fewer than 3
/// touch); NaN when there is no polygon.
double stability_margin(const RoverState& s, double mass, const Eigen::Vector3d& gravity);

/// The outcome checks of run.hpp, in their order: diverged (before the step is recorded), then
/// tipped_over, stuck, completed (after).
class OutcomeMonitor {
 public:
  OutcomeMonitor(const OutcomeSettings& settings, const RoverState& start);
  /// Diverged when a value is not finite or a body is faster than the limits, else none.
  std::optional<Outcome> diverged(const Simulation& sim) const;
  /// TippedOver, Stuck, Completed or none for the state after a step.
  std::optional<Outcome> after_step(const RoverState& s, const Controller& controller);

 private:
  OutcomeSettings settings_;
  Eigen::Vector2d stuck_anchor_;
  double stuck_since_ = 0.0;
};

/// Distance, extreme attitudes, the differential's error and the smallest stability margin of a run.
class RunMetrics {
 public:
  explicit RunMetrics(const Simulation& sim);
  /// After every step.
  void after_step(const Simulation& sim);
  /// At the control and telemetry rates (a margin costs a hull).
  void add_margin(double margin);
  /// Writes the metrics into the summary.
  void fill(RunSummary& summary) const;

 private:
  double distance_ = 0.0, max_roll_ = 0.0, max_pitch_ = 0.0, max_differential_error_ = 0.0;
  bool has_soil_ = false;
  double max_sinkage_ = 0.0, max_slip_ = 0.0, max_soil_force_ = 0.0, slip_sum_ = 0.0;
  long slip_samples_ = 0;
  void add_soil(const RoverState& s);
  void add_loads(const RoverState& s);
  LoadPeaks loads_;
  std::array<double, kWheelCount> wheel_radius_{};  // m
  static constexpr double kDrivenRimSpeed = 0.05;   // m/s: a wheel's slip counts in the peak from this rim speed on
  double min_margin_;
  Eigen::Vector3d last_pos_;
  int rocker_link_[2] = {-1, -1};
};

/// Keeps simulated time from running ahead of the wall clock while an operator is in the loop.
class RealTimePacer {
 public:
  /// Called after a control step: sleeps until the wall clock has caught up when `real_time`.
  void pace(bool real_time, double sim_time);

 private:
  bool pacing_ = false;
  std::chrono::steady_clock::time_point wall_start_;
  double sim_start_ = 0.0;
};

/// The progress line on a terminal, at most 4 times a second.
class ProgressLine {
 public:
  ProgressLine(bool enabled, std::string world, double duration);
  void update(const RoverState& s);
  /// Ends the line.
  void finish();

 private:
  bool enabled_;
  std::string world_;
  double duration_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace mobmanip::sim::detail
