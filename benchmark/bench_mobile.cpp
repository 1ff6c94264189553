// Benchmarks of the mobile-base models: wheel inverse and forward kinematics (rocker_bogie.hpp) and ICR
// steering (icr.hpp), and one sample of the pose filter (pose_filter.hpp). Each cycles through a precomputed set of
// random inputs (fixed seed). Linked into mobmanip_bench with the other benchmark files; the main comes from
// benchmark_main.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <vector>

#include "mobmanip/detail/random.hpp"
#include "mobmanip/icr.hpp"
#include "mobmanip/pose_filter.hpp"
#include "mobmanip/rocker_bogie.hpp"

namespace {

constexpr std::size_t kInputs = 1024;  // a power of two: the index wraps with a mask

const mobmanip::RockerBogieModel& paper_rover() {
  static const mobmanip::RockerBogieModel model{mobmanip::RockerBogieGeometry{}};
  return model;
}

// Realisable twists: vx in [-1, 1] m/s, vy = 0, omega such that the ICR is at least 1.5 m away.
std::vector<Eigen::Vector3d> random_twists() {
  mobmanip::detail::SplitMix64 rng(0xbe7c);
  std::vector<Eigen::Vector3d> out(kInputs);
  for (auto& t : out) {
    const double v = rng.uniform(-1.0, 1.0);
    t = Eigen::Vector3d(v, 0.0, v * rng.uniform(-1.0 / 1.5, 1.0 / 1.5));
  }
  return out;
}

void BM_WheelInverse(benchmark::State& state) {
  const mobmanip::RockerBogieModel& model = paper_rover();
  const std::vector<Eigen::Vector3d> twists = random_twists();
  std::size_t k = 0;
  for (auto _ : state) {
    mobmanip::WheelCommand cmd = mobmanip::wheel_commands_from_twist(model, twists[k++ & (kInputs - 1)]);
    benchmark::DoNotOptimize(cmd);
  }
}
BENCHMARK(BM_WheelInverse);

void BM_WheelForward(benchmark::State& state) {
  const mobmanip::RockerBogieModel& model = paper_rover();
  const std::vector<Eigen::Vector3d> twists = random_twists();
  std::vector<mobmanip::WheelCommand> commands(kInputs);
  mobmanip::detail::SplitMix64 rng(0xf0d);
  for (std::size_t i = 0; i < kInputs; ++i) {
    commands[i] = mobmanip::wheel_commands_from_twist(model, twists[i]);
    for (double& r : commands[i].rate) r += rng.uniform(-0.05, 0.05);  // measured rates carry some slip
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const mobmanip::WheelCommand& c = commands[k++ & (kInputs - 1)];
    mobmanip::WheelOdometry odo = mobmanip::twist_from_wheels(model, c.steering, c.rate);
    benchmark::DoNotOptimize(odo);
  }
}
BENCHMARK(BM_WheelForward);

// From a random pose and goal to the steering of all wheels: solve_icr then icr_steering.
void BM_IcrSteering(benchmark::State& state) {
  const mobmanip::RockerBogieModel& model = paper_rover();
  mobmanip::detail::SplitMix64 rng(0x1c2);
  std::vector<Eigen::Vector3d> poses(kInputs);
  std::vector<Eigen::Vector2d> goals(kInputs);
  for (std::size_t i = 0; i < kInputs; ++i) {
    poses[i] = Eigen::Vector3d(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(-3.1, 3.1));
    goals[i] = Eigen::Vector2d(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kInputs - 1);
    const mobmanip::IcrSolution icr = mobmanip::solve_icr(poses[i], goals[i]);
    mobmanip::WheelCommand cmd = mobmanip::icr_steering(model, icr, 0.5);
    benchmark::DoNotOptimize(cmd);
  }
}
BENCHMARK(BM_IcrSteering);

// One IMU sample of the error-state pose filter (prediction and gravity-direction update), and every second
// iteration one odometry sample (the yaw-rate update): the experiment's 200 Hz IMU / 100 Hz encoders. Random
// rates, specific forces within the gate and twists with slip.
void BM_PoseFilterUpdate(benchmark::State& state) {
  mobmanip::detail::SplitMix64 rng(0xe5cf);
  std::vector<Eigen::Vector3d> gyro(kInputs), accel(kInputs);
  std::vector<mobmanip::WheelOdometry> odometry(kInputs);
  for (std::size_t i = 0; i < kInputs; ++i) {
    gyro[i] = Eigen::Vector3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.5, 0.5));
    accel[i] = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 9.81 + rng.uniform(-0.5, 0.5));
    odometry[i].twist = Eigen::Vector3d(rng.uniform(-0.5, 0.5), 0.0, rng.uniform(-0.3, 0.3));
    odometry[i].slip_rms = rng.uniform(0.0, 0.03);
  }
  mobmanip::PoseFilter filter;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kInputs - 1);
    if (i & 1) filter.update_wheels(odometry[i]);
    benchmark::DoNotOptimize(filter.update_imu(gyro[i], accel[i], 0.005));
  }
  benchmark::DoNotOptimize(filter.position());
}
BENCHMARK(BM_PoseFilterUpdate);

}  // namespace
