#pragma once
/// \file
/// \brief A single-wheel test bench on soft soil (docs/terramechanics.md): a wheel on a carriage that
/// travels at a set speed while the wheel turns at the rate that gives a set slip, under a set vertical
/// load, as in a soil-bin experiment. It measures, through the ODE joints, the drawbar pull (the force
/// the carriage's drive must hold back), the driving torque (the wheel motor's) and the sinkage, for each
/// slip in turn. The soil forces come from the same stage as the rover's wheels (the world's <soil>).
///
/// A world file describes one with `<wheel_bench>` (docs/world-format.md): `rover_sim --world
/// wheel_bench.world` runs it (run.hpp), and wheel_bench_spec() gives the spec it runs.

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mobmanip/sim/world.hpp"
#include "mobmanip/terramechanics.hpp"

namespace mobmanip::sim {

/// The bench's set-up: the rig (world.hpp), the gravity, the step and the soil.
struct WheelBenchSpec : WheelBenchRig {
  double gravity = 9.81;  ///< m/s^2, straight down
  double dt = 0.001;      ///< s
  SoilSpec soil;          ///< its region is set by the bench (a strip along +x from the start)
};

/// What the bench measured at one slip (averages over the measuring window).
struct WheelBenchPoint {
  double slip = 0.0;          ///< the set slip, 1 - v / (r omega)
  double drawbar_pull = 0.0;  ///< N, the carriage drive's holding force (forward pull of the wheel)
  double torque = 0.0;        ///< N m, the wheel motor's torque
  double sinkage = 0.0;       ///< m
  double normal = 0.0;        ///< N, the soil's normal force (equals the load when settled)
};

/// \brief The bench rig in ODE, driven one slip point at a time on one strip of virgin soil. Deterministic:
/// the same spec and points give bit-identical results.
class WheelBench {
 public:
  /// \brief Builds the rig for `points` slip points (the soil strip is long enough for that many).
  /// \throws InputError for a non-positive load, speed, time or wheel size, a load not above the wheel's
  /// own weight, a soil that soil_error() refuses, or a strip with more than kMaxSoilNodes rut-grid nodes
  /// (the message names the value).
  WheelBench(const WheelBenchSpec& spec, std::size_t points);
  ~WheelBench();
  WheelBench(const WheelBench&) = delete;
  WheelBench& operator=(const WheelBench&) = delete;

  /// \brief Drives the wheel at `slip` (in [0, 0.95]) for the settling time, then averages over the
  /// measuring time. \return The point; empty when `stop` was set before its last step (checked before
  /// every step), the rig then standing where it stopped.
  std::optional<WheelBenchPoint> run_point(double slip, const std::atomic<bool>* stop = nullptr);

  long steps() const;                      ///< physics steps taken so far
  long steps_per_point() const;            ///< physics steps of one slip point (settling and measuring)
  double time() const;                     ///< s, simulated time so far (steps x dt)
  double carriage_travel() const;          ///< m, how far the carriage has moved along +x
  Eigen::Vector3d wheel_position() const;  ///< m, world: the wheel's centre

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// \brief Runs the bench at each of `slips` (each in [0, 0.95]), in order, on one soil strip; deterministic.
/// \throws InputError for a slip out of range, or a spec that WheelBench refuses.
std::vector<WheelBenchPoint> run_wheel_bench(const WheelBenchSpec& spec, const std::vector<double>& slips);

/// One column of the bench's curve (the telemetry CSV's, the summary's points'): name, printf format, value.
struct WheelBenchColumn {
  const char* name;
  const char* format;
  double WheelBenchPoint::*value;
};
/// The columns, in order: slip, drawbar_pull_n, torque_nm, sinkage_m, normal_n.
const std::vector<WheelBenchColumn>& wheel_bench_columns();

/// \brief The curve as CSV from wheel_bench_columns(): the header (no newline), and one row per point
/// (newline included) with each column's format.
std::string wheel_bench_csv_header();
std::string wheel_bench_csv_row(const WheelBenchPoint& point);

/// The slips of a `<wheel_bench>`: slip_min + k slip_step for k = 0, 1, ... while within slip_max (and
/// slip_max itself when the steps land on it within 1e-9).
std::vector<double> wheel_bench_slips(const WheelBenchElement& bench);

/// \brief The bench a world describes: its `<wheel_bench>` rig, the `<physics>` step and gravity, its `<soil>`.
/// \param file Names the world in messages (default: world.path).
/// \throws InputError "FILE:LINE: <wheel_bench>: ..." when the world has no `<wheel_bench>`, no `<soil>` or
/// more than one, a gravity that is not straight down (or a `--set slope_deg`), slip_max below slip_min, a
/// load not above the wheel's own weight, or a soil strip too long for the rut grid's limit.
WheelBenchSpec wheel_bench_spec(const WorldDescription& world, const std::string& file = "");

}  // namespace mobmanip::sim
