// The simulator's step time (docs/performance-sim.md): a physics step of each shipped world under its
// mission, the step loop as a Python or C++ caller drives it (step + reading the state), and the cost of a
// 1000-rock field against a 10-rock one in the same area. Real-time factor = 1 ms / (time per step).

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "mobmanip/sim/control_loop.hpp"
#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/package_path.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/sensors.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/world.hpp"
#if MOBMANIP_BENCH_HAVE_RENDER
#include <sys/resource.h>

#include "mobmanip/render/sensor_camera_renderer.hpp"
#endif

namespace {

using namespace mobmanip::sim;

WorldDescription bench_world(const std::string& name, const std::string& rocks = "") {
  RunOptions o;
  o.world_path = find_world(name, "benchmark");
  if (!rocks.empty()) o.overrides = {{"rocks.count", rocks}};
  return load_run_world(o);
}

// the steps of a world under its mission, from t = 0 (the world is rebuilt when a run ends); `cameras`
// draws the world's <camera> sensors
void step_world(benchmark::State& state, const WorldDescription& world, SensorImageRenderer* cameras = nullptr) {
  const RoverModel model = load_rover_model(world.rover.urdf);
  auto sim = std::make_unique<Simulation>(world, model, cameras);
  auto mission = std::make_unique<MissionController>();
  mission->start(sim->model(), sim->world());
  auto loop = std::make_unique<ControlLoop>(*sim, *mission);
  const long run_steps = static_cast<long>(world.duration / world.physics.dt);
  double state_s = 0.0;  // the readout and the sensors (StepTiming::state_s), over every run
  for (auto _ : state) {
    if (loop->steps() >= run_steps || mission->finished()) {
      state.PauseTiming();
      state_s += sim->timing().state_s;
      loop.reset();
      sim = std::make_unique<Simulation>(world, model, cameras);
      mission = std::make_unique<MissionController>();
      mission->start(sim->model(), sim->world());
      loop = std::make_unique<ControlLoop>(*sim, *mission);
      state.ResumeTiming();
    }
    loop->step();
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(world.physics.dt * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // us per step reading the state back and sampling the sensors (wall clock): what a sensor adds
  state.counters["state_us"] = 1e6 * (state_s + sim->timing().state_s) / static_cast<double>(state.iterations());
}

void BM_SimStep(benchmark::State& state, const char* world) {
  step_world(state, bench_world(world));
}
BENCHMARK_CAPTURE(BM_SimStep, flat, "flat.world")->Unit(benchmark::kMicrosecond)->MinTime(2.0);

// flat.world with every sensor at the physics rate (the worst case), noise on: against BM_SimStep/flat
// the cost of the sensors (docs/performance-sim.md)
void BM_SimStepSensors(benchmark::State& state) {
  WorldDescription world = bench_world("flat.world");
  SensorsSpec& s = world.sensors;
  const double rate = 1.0 / world.physics.dt;
  s.imu.enabled = s.encoders.enabled = s.steering.enabled = s.suspension.enabled = s.arm_encoders.enabled = true;
  s.imu.rate_hz = s.encoders.rate_hz = s.steering.rate_hz = s.suspension.rate_hz = s.arm_encoders.rate_hz = rate;
  s.imu.accel_noise_density = 0.002;
  s.imu.accel_bias_random_walk = 1e-4;
  s.imu.gyro_noise_density = 2e-4;
  s.imu.gyro_bias_random_walk = 1e-5;
  s.steering.noise = s.suspension.noise = s.arm_encoders.noise = 1e-4;
  step_world(state, world);
}
BENCHMARK(BM_SimStepSensors)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

// one sample of every sensor model with noise (the IMU, six encoders, 6 steering + 4 suspension + 5 arm
// angles): what BM_SimStepSensors adds to a step, without the step's own spread
void BM_SensorSample(benchmark::State& state) {
  ImuSpec imu_spec;
  imu_spec.accel_noise_density = imu_spec.gyro_noise_density = 1e-3;
  imu_spec.accel_bias_random_walk = imu_spec.gyro_bias_random_walk = 1e-4;
  ImuModel imu(imu_spec, Eigen::Vector3d(0.0, 0.0, -9.81), 1);
  WheelEncoderModel encoders(EncoderSpec{});
  AngleSensorSpec angle_spec;
  angle_spec.noise = angle_spec.resolution = 1e-3;
  AngleSensorModel angles(angle_spec, 2);
  SensorReadings out;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.3, 0.2, 1.0).normalized()).toRotationMatrix();
  std::array<double, mobmanip::kWheelCount> wheel{};
  double t = 0.0, sum = 0.0;
  for (auto _ : state) {
    t += 0.001;
    imu.sample(t, r, Eigen::Vector3d(0.3 * t, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.2), out);
    for (auto& w : wheel) w += 0.002;
    encoders.sample(t, wheel, out);
    for (int k = 0; k < 15; ++k) sum += angles.measure(0.01 * k);
  }
  benchmark::DoNotOptimize(sum);
  benchmark::DoNotOptimize(out);
}
BENCHMARK(BM_SensorSample)->Unit(benchmark::kNanosecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_SimStep, rocks, "rocks.world")->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_SimStep, terrain, "terrain.world")->Unit(benchmark::kMicrosecond)->MinTime(2.0);

// 10 and 1000 rocks in the same field: with the grid broad phase the step should cost at most 2x
void BM_SimStepRocks(benchmark::State& state) {
  step_world(state, bench_world("rocks.world", std::to_string(state.range(0))));
}
BENCHMARK(BM_SimStepRocks)->Arg(10)->Arg(1000)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

// rocks.world with one lidar at 10 Hz, 0.4 m above base_link, 30 m range, noise on: against
// BM_SimStep/rocks the cost of a 2D scanner (360 beams over 360 deg) and of a 3D one (32 channels over
// -25 .. +15 deg x 1024 beams), docs/performance-sim.md; the 3D one on terrain.world too (its rays meet
// the heightfield, which ODE's collider casts)
void BM_SimStepLidar(benchmark::State& state, const char* world_name, int channels, int beams) {
  WorldDescription world = bench_world(world_name);
  LidarSpec& l = world.sensors.lidars.emplace_back();
  l.name = "bench";
  l.xyz = Eigen::Vector3d(0.0, 0.0, 0.4);
  l.channels = channels;
  l.beams = beams;
  if (channels > 1) {
    l.elevation_min = -25.0 * 3.14159265358979323846 / 180.0;
    l.elevation_max = 15.0 * 3.14159265358979323846 / 180.0;
  }
  l.noise = 0.01;
  step_world(state, world);
}
BENCHMARK_CAPTURE(BM_SimStepLidar, rocks, "rocks.world", 1, 360)
    ->Name("BM_SimStepLidar2D/rocks")
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_SimStepLidar, rocks, "rocks.world", 32, 1024)
    ->Name("BM_SimStepLidar3D/rocks")
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_SimStepLidar, terrain, "terrain.world", 32, 1024)
    ->Name("BM_SimStepLidar3D/terrain")
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);

#if MOBMANIP_BENCH_HAVE_RENDER
// CPU seconds of the whole process (this thread and llvmpipe's rasteriser threads)
double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// rocks.world with one RGB-D camera (320 x 240, 60 deg, 10 Hz) on a mast 0.6 m above base_link looking
// 20 deg down, drawn by the off-screen renderer (OSMesa / llvmpipe, its default threads): against
// BM_SimStep/rocks the cost of a camera. Wall time (llvmpipe rasterises on threads of its own), so
// real_time_factor is sim time over wall time; the requirement is >= 5 on 2 cores.
void BM_SimStepCamera(benchmark::State& state, bool depth) {
  WorldDescription world = bench_world("rocks.world");
  CameraSensorSpec& c = world.sensors.cameras.emplace_back();
  c.name = "bench";
  c.xyz = Eigen::Vector3d(0.3, 0.0, 0.6);
  c.rpy = Eigen::Vector3d(0.0, 20.0 * 3.14159265358979323846 / 180.0, 0.0);
  c.depth = depth;
  c.depth_noise = depth ? 0.005 : 0.0;
  mobmanip::render::SensorCameraRenderer cameras;
  const double cpu_start = process_cpu_s();
  step_world(state, world, &cameras);
  // sim time over the CPU time of every thread (the step and llvmpipe's): the real-time factor of the
  // whole work done on one core, a bound below what 2 idle cores give, whatever else loads the machine
  state.counters["cpu_real_time_factor"] =
      world.physics.dt * static_cast<double>(state.iterations()) / (process_cpu_s() - cpu_start);
}
BENCHMARK_CAPTURE(BM_SimStepCamera, rgbd, true)
    ->Name("BM_SimStepCamera/rocks_rgbd_320x240_10hz")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK_CAPTURE(BM_SimStepCamera, rgb, false)
    ->Name("BM_SimStepCamera/rocks_rgb_320x240_10hz")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MinTime(3.0);
#endif

// what the Python package's step loop is compared with: one step with wheels commanded and the state read
// (copied, as the binding does) on flat ground, no controller
void BM_SimStepLoopFlat(benchmark::State& state) {
  const WorldDescription world = bench_world("flat.world");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  RoverCommand command;
  command.wheel_rate.fill(2.0);
  sim.set_command(command);
  double x = 0.0;
  for (auto _ : state) {
    sim.step();
    const RoverState copy = sim.state();
    x += copy.body.translation.x();
  }
  benchmark::DoNotOptimize(x);
}
BENCHMARK(BM_SimStepLoopFlat)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

// rocks.world and terrain.world with every wheel on dry sand (one <soil> over the whole course; rocks stay
// rigid): the wheel-soil model, its quadrature and the ruts against BM_SimStep of the same world
void BM_SimStepSoil(benchmark::State& state, const char* world_name) {
  WorldDescription world = bench_world(world_name);
  SoilSpec soil;
  soil.type = "dry_sand";
  mobmanip::soil_preset(soil.type, soil.params);
  soil.region = Eigen::Vector4d(-15.0, -15.0, 15.0, 15.0);  // both courses (terrain.world: its 30 m heightfield)
  world.soils.push_back(soil);
  step_world(state, world);
}
BENCHMARK_CAPTURE(BM_SimStepSoil, rocks, "rocks.world")->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_SimStepSoil, terrain, "terrain.world")->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace
