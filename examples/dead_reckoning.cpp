// Dead-reckoning drift from the simulated sensors: each world's mission runs with an IMU, wheel encoders
// and steering angle sensors declared; the library's DeadReckoning integrates the encoders through the
// forward wheel model (eq. 10), once with the wheels' own yaw rate and once with the heading of an
// AttitudeFilter on the gyro, and both are compared with the simulator's ground truth at the end.
// docs/validation.md ("Dead reckoning") holds the table this prints.
//
// usage: dead_reckoning [WORLD ...]   (default: flat rocks terrain)

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "mobmanip/angles.hpp"
#include "mobmanip/odometry.hpp"
#include "mobmanip/sim/control_loop.hpp"
#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace {

using namespace mobmanip;
using namespace mobmanip::sim;

// a MEMS IMU at 200 Hz, 4096-tick encoders and 0.1 deg steering sensors at 100 Hz
void add_sensors(SensorsSpec& s) {
  s.imu.enabled = s.encoders.enabled = s.steering.enabled = true;
  s.imu.rate_hz = 200.0;
  s.imu.accel_noise_density = 0.002;    // m/s^2/sqrt(Hz), ~200 ug/sqrt(Hz)
  s.imu.accel_bias_random_walk = 1e-4;  // m/s^3/sqrt(Hz)
  s.imu.gyro_noise_density = 1e-4;      // rad/s/sqrt(Hz), ~0.006 deg/s/sqrt(Hz)
  s.imu.gyro_bias_random_walk = 1e-5;   // rad/s^2/sqrt(Hz)
  s.encoders.rate_hz = 100.0;
  s.encoders.ticks_per_rev = 4096.0;
  s.steering.rate_hz = 100.0;
  s.steering.resolution = 0.1 * kDegToRad;
  s.steering.noise = 0.05 * kDegToRad;
}

struct Drift {
  double position_m = 0.0, heading_rad = 0.0;
};

struct Result {
  std::string world, outcome;
  double distance_m = 0.0;  // the true path length of the reference point in the plane
  Drift wheels, gyro;
  double slip_share = 0.0;  // share of the encoder samples flagged slipping
};

Drift drift_of(const PlanarPose& estimate, const RoverState& truth) {
  return {std::hypot(estimate.x - truth.body.translation.x(), estimate.y - truth.body.translation.y()),
          std::fabs(wrap_angle(estimate.heading - truth.yaw))};
}

// one sensor group's new sample since `last` (samples count), with its interval
bool fresh(const SampleTime& sample, long& last, double& last_time, double& interval) {
  if (sample.samples == last) return false;
  last = sample.samples;
  interval = sample.time - last_time;
  last_time = sample.time;
  return interval > 0.0;
}

Result run_world(const std::string& name) {
  RunOptions options;
  options.world_path = find_world(name, "dead_reckoning");
  WorldDescription world = load_run_world(options);
  add_sensors(world.sensors);
  Simulation sim(world, load_rover_model(world.rover.urdf));
  MissionController mission;
  mission.start(sim.model(), sim.world());
  ControlLoop loop(sim, mission);

  const RoverState& s = sim.state();
  const PlanarPose start{s.body.translation.x(), s.body.translation.y(), s.yaw};
  const RockerBogieModel wheel_model(sim.model().geometry);
  DeadReckoning wheels(wheel_model), gyro(wheel_model);
  wheels.reset(start);
  gyro.reset(start);
  AttitudeFilter filter;
  filter.reset(s.roll, s.pitch, s.yaw);
  long imu_seen = sim.sensors().imu_sample.samples, enc_seen = sim.sensors().encoder_sample.samples;
  double imu_time = 0.0, enc_time = 0.0, yaw_at_enc = s.yaw, interval = 0.0;
  Result r;
  r.world = name;
  Eigen::Vector2d last_point = s.body.translation.head<2>();
  long samples = 0, slipping = 0;
  const long steps = std::lround(world.duration / world.physics.dt);
  while (loop.steps() < steps && !mission.finished() && sim.finite()) {
    loop.step();
    const SensorReadings& in = sim.sensors();
    if (fresh(in.imu_sample, imu_seen, imu_time, interval)) filter.update(in.gyro, in.accel, interval);
    if (!fresh(in.encoder_sample, enc_seen, enc_time, interval)) continue;
    wheels.update(in.steer, in.wheel_rate, interval);
    gyro.update_with_turn(in.steer, in.wheel_rate, filter.yaw() - yaw_at_enc, interval);
    yaw_at_enc = filter.yaw();
    ++samples;
    slipping += wheels.slipping() ? 1 : 0;
    r.distance_m += (s.body.translation.head<2>() - last_point).norm();
    last_point = s.body.translation.head<2>();
  }
  r.outcome = mission.finished() ? "completed" : "timeout";
  r.wheels = drift_of(wheels.pose(), s);
  r.gyro = drift_of(gyro.pose(), s);
  r.slip_share = samples ? static_cast<double>(slipping) / static_cast<double>(samples) : 0.0;
  return r;
}

void print_row(const Result& r) {
  const double d = r.distance_m;
  std::printf("| %s | %s | %.2f | %.3f (%.2f %%) | %.3f (%.4f) | %.3f (%.2f %%) | %.3f (%.4f) | %.1f %% |\n",
              r.world.c_str(), r.outcome.c_str(), d, r.wheels.position_m, 100.0 * r.wheels.position_m / d,
              r.wheels.heading_rad * kRadToDeg, r.wheels.heading_rad * kRadToDeg / d, r.gyro.position_m,
              100.0 * r.gyro.position_m / d, r.gyro.heading_rad * kRadToDeg, r.gyro.heading_rad * kRadToDeg / d,
              100.0 * r.slip_share);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--help") == 0) {
    std::printf("usage: dead_reckoning [WORLD ...]   (default: flat rocks terrain)\n");
    return 0;
  }
  std::vector<std::string> worlds{"flat", "rocks", "terrain"};
  if (argc > 1) worlds.assign(argv + 1, argv + argc);
  std::printf(
      "| world | outcome | distance m | wheels: position error m (%% of distance) | heading error deg (deg/m) | "
      "wheels + gyro: position error m (%%) | heading error deg (deg/m) | samples flagged slipping |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  try {
    for (const auto& w : worlds) print_row(run_world(w));
  } catch (const InputError& e) {
    std::fprintf(stderr, "dead_reckoning: %s\n", e.what());
    return 2;
  }
  return 0;
}
