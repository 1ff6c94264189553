// The run of a wheel bench world (wheel_bench_run.hpp): the bench's slip points in turn, a telemetry row and
// a progress line per point, the summary (summary_json(), runner.cpp) with the curve.

#include "wheel_bench_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/output_file.hpp"
#include "mobmanip/sim/wheel_bench.hpp"

namespace mobmanip::sim {
namespace detail {
namespace {

// the library's own options a bench world cannot take (rover_sim names its options in check_world_options())
void check_bench_options(const RunOptions& opt, const WorldDescription& world) {
  const std::string what = world.path + " is a wheel bench world: it has no rover";
  if (!opt.rover.empty()) throw InputError("option --rover: " + what);
  if (!opt.sensors_out_dir.empty()) throw InputError("option --sensors-out: " + what + " to carry sensors");
  if (opt.frame_sink) throw InputError(what + " to draw (no frames, video, replays or viewer)");
  if (opt.controller) throw InputError(what + " for a controller to drive");
}

bool finite(const WheelBenchPoint& p) {
  for (const WheelBenchColumn& c : wheel_bench_columns())
    if (!std::isfinite(p.*c.value)) return false;
  return true;
}

// "wheel_bench: slip 0.20 (3/16): drawbar pull 2.95 N, torque 1.830 N m, sinkage 20.51 mm"
void print_point(const WheelBenchPoint& p, std::size_t index, std::size_t count) {
  std::fprintf(stderr, "wheel_bench: slip %.3f (%zu/%zu): drawbar pull %.3f N, torque %.4f N m, sinkage %.3f mm\n",
               p.slip, index + 1, count, p.drawbar_pull, p.torque, 1e3 * p.sinkage);
  std::fflush(stderr);
}

// The run's two files, opened before it under temporary names; a row is flushed as it is measured.
struct BenchOutputs {
  OutputFile telemetry, summary;
  explicit BenchOutputs(const RunOptions& opt)
      : telemetry(opt.telemetry_path, "--telemetry"), summary(opt.summary_path, "--summary") {
    telemetry.write(wheel_bench_csv_header() + "\n");
  }
  void keep_partial() {
    try {
      telemetry.commit();
    } catch (const OutputError&) {  // the failure being reported may be this very file's
    }
  }
  void commit(const RunSummary& sum) {
    telemetry.commit();
    if (summary.is_open()) {
      summary.write(summary_json(sum));
      summary.commit();
    }
  }
};

// The slip points in turn until the last, the duration, an interrupt or a point that is not finite.
Outcome run_points(const RunOptions& opt, const std::vector<double>& slips, WheelBench& bench, BenchOutputs& out,
                   RunSummary& sum) {
  const double cap = opt.duration >= 0.0 ? opt.duration : std::numeric_limits<double>::infinity();
  const double dt = sum.dt;
  for (std::size_t i = 0; i < slips.size(); ++i) {
    if (static_cast<double>(bench.steps() + bench.steps_per_point()) * dt > cap + 0.5 * dt) return Outcome::Timeout;
    const std::optional<WheelBenchPoint> p = bench.run_point(slips[i], opt.interrupt);
    if (!p) {
      sum.interrupted = true;
      return Outcome::Timeout;
    }
    if (!finite(*p)) return Outcome::Diverged;
    sum.wheel_bench->points.push_back(*p);
    if (out.telemetry.is_open()) {
      out.telemetry.write(wheel_bench_csv_row(*p));
      out.telemetry.flush();
      ++sum.telemetry_rows;
    }
    if (opt.progress) print_point(*p, i, slips.size());
  }
  return Outcome::Completed;
}

}  // namespace

RunSummary run_wheel_bench_world(const RunOptions& opt, const WorldDescription& world) {
  using Clock = std::chrono::steady_clock;
  check_bench_options(opt, world);
  const WheelBenchSpec spec = wheel_bench_spec(world);
  const std::vector<double> slips = wheel_bench_slips(world.wheel_bench);
  WheelBench bench(spec, slips.size());
  BenchOutputs out(opt);

  RunSummary sum;
  sum.world = world.name;
  sum.seed = world.seed;
  sum.dt = spec.dt;
  sum.wheel_bench = WheelBenchCurve{spec.soil.type, world.wheel_bench, slips.size(), {}};
  const auto wall_start = Clock::now();
  try {
    sum.outcome = run_points(opt, slips, bench, out, sum);
  } catch (...) {
    out.keep_partial();  // a run that fails midway keeps what it wrote
    throw;
  }
  sum.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  sum.steps = bench.steps();
  sum.sim_time_s = bench.time();
  sum.real_time_factor = sum.wall_time_s > 0.0 ? sum.sim_time_s / sum.wall_time_s : 0.0;
  sum.mean_step_us = sum.steps > 0 ? 1e6 * sum.wall_time_s / static_cast<double>(sum.steps) : 0.0;
  sum.distance_m = bench.carriage_travel();
  const Eigen::Vector3d wheel = bench.wheel_position();
  sum.final_x = wheel.x();
  sum.final_y = wheel.y();
  sum.final_z = wheel.z();
  out.commit(sum);
  return sum;
}

}  // namespace detail

void check_world_options(const std::string& world_path, const std::vector<std::string>& rover_options) {
  if (rover_options.empty()) return;
  const WorldDescription world = load_world(world_path);
  if (!world.wheel_bench.enabled) return;
  throw InputError("option " + rover_options.front() + ": " + world_path +
                   " is a wheel bench world: it has no rover (to draw, drive, sense or replace)");
}

}  // namespace mobmanip::sim
