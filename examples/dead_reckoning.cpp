// Dead-reckoning drift from the simulated sensors: each world's mission runs at several cruise speeds with
// an IMU, wheel encoders and steering angle sensors declared, and the library turns the readings into a pose
// three ways: DeadReckoning on the wheels alone (the forward wheel model, eq. 10), DeadReckoning with the
// heading of an AttitudeFilter on the gyro, and the error-state PoseFilter (gyro, accelerometer, wheel
// velocity and yaw rate, in 3D). The last two run a second time on a gyro with a constant turn-on bias
// added, which the simulated IMU lacks. Each mission starts with 5 s at rest. All are compared with the simulator's
// ground truth; the slip residual's flag is compared with slip events found from the truth. docs/validation.md ("Dead
// reckoning") holds the tables this prints and the plots of scripts/experiments/dead_reckoning.py.
//
// usage: dead_reckoning [--speeds V,V,...] [--csv DIR] [WORLD ...]
//   default: speeds 0.1,0.2,0.4 m/s, worlds flat rocks terrain; --csv writes DIR/runs.csv (one row a run)
//   and DIR/samples.csv (every estimate and the truth at 10 Hz)

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mobmanip/angles.hpp"
#include "mobmanip/odometry.hpp"
#include "mobmanip/pose_filter.hpp"
#include "mobmanip/sim/control_loop.hpp"
#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace {

using namespace mobmanip;
using namespace mobmanip::sim;

// a slip event: the forward model of the true wheel rates and steering angles against the true body
// velocity, |(dvx, dvy, reach domega)| above this (m/s; reach: the farthest wheel from the reference point)
constexpr double kSlipEventThreshold = 0.03;
// rad/s, body axes: the turn-on bias added to the gyro for the "biased" estimators (a MEMS part's is
// 0.1 to 1 deg/s; the simulated IMU has only the bias random walk)
const Eigen::Vector3d kTurnOnBias = Eigen::Vector3d(0.1, -0.1, 0.2) * kDegToRad;
constexpr double kCruiseSpeed = 0.3;  // m/s, the worlds' own speed: their durations fit it
constexpr int kSampleDivider = 10;    // one samples.csv row per 10 encoder samples (10 Hz)
constexpr double kStandstill = 5.0;   // s at rest before the mission, as a rover does to level its IMU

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

// the pose filter with the IMU's datasheet numbers
PoseFilterSettings filter_settings(const ImuSpec& imu) {
  PoseFilterSettings s;
  s.gyro_noise_density = imu.gyro_noise_density;
  s.gyro_bias_random_walk = imu.gyro_bias_random_walk;
  s.accel_noise_density = imu.accel_noise_density;
  return s;
}

// the estimators, in the order of kMethodNames
enum Method { kWheels, kGyro, kFilter, kGyroBiased, kFilterBiased, kMethods };
const char* const kMethodNames[kMethods] = {"wheels", "gyro", "filter", "gyro_biased", "filter_biased"};

struct Estimate {
  PlanarPose pose;
  double z = std::nan("");  // m, the pose filter's height (the planar ones have none)
};

struct Drift {
  double position_m = 0.0, heading_rad = 0.0, height_m = std::nan("");
};

struct SlipCount {
  long samples = 0, events = 0, flagged = 0, both = 0;
  long event_runs = 0, event_runs_flagged = 0;  // contiguous runs of event samples, and those with a flag
  bool in_event = false, event_flagged = false;
  void add(bool event, bool flag) {
    ++samples;
    events += event;
    flagged += flag;
    both += event && flag;
    if (event && !in_event) ++event_runs;
    if (event) event_flagged = event_flagged || flag;
    if (!event && in_event && event_flagged) ++event_runs_flagged;
    if (!event) event_flagged = false;
    in_event = event;
  }
  void finish() {
    if (in_event && event_flagged) ++event_runs_flagged;
  }
  double precision() const { return flagged ? static_cast<double>(both) / static_cast<double>(flagged) : std::nan(""); }
  double recall() const { return events ? static_cast<double>(both) / static_cast<double>(events) : std::nan(""); }
};

struct Result {
  std::string world, outcome;
  double speed = 0.0, distance_m = 0.0;  // the true path length of the reference point in the plane
  std::array<Drift, kMethods> drift;
  SlipCount slip;
};

Drift drift_of(const Estimate& e, const RoverState& truth) {
  const Eigen::Vector3d& p = truth.body.translation;
  return {std::hypot(e.pose.x - p.x(), e.pose.y - p.y()), std::fabs(wrap_angle(e.pose.heading - truth.yaw)),
          std::fabs(e.z - p.z())};
}

// one sensor group's new sample since `last` (samples count), with its interval
bool fresh(const SampleTime& sample, long& last, double& last_time, double& interval) {
  if (sample.samples == last) return false;
  last = sample.samples;
  interval = sample.time - last_time;
  last_time = sample.time;
  return interval > 0.0;
}

// Every estimator, fed from one stream of readings.
class Estimators {
 public:
  Estimators(const RockerBogieModel& model, const PoseFilterSettings& settings, const RoverState& s)
      : wheels_(model), gyro_(model), gyro_biased_(model), filter_(settings), filter_biased_(settings) {
    const PlanarPose start{s.body.translation.x(), s.body.translation.y(), s.yaw};
    for (DeadReckoning* d : {&wheels_, &gyro_, &gyro_biased_}) d->reset(start);
    for (AttitudeFilter* a : {&attitude_, &attitude_biased_}) a->reset(s.roll, s.pitch, s.yaw);
    for (PoseFilter* f : {&filter_, &filter_biased_}) f->reset(start, s.body.translation.z(), s.roll, s.pitch);
    yaw_at_enc_ = yaw_biased_at_enc_ = s.yaw;
  }

  void imu(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt) {
    const Eigen::Vector3d biased = gyro + kTurnOnBias;
    attitude_.update(gyro, accel, dt);
    attitude_biased_.update(biased, accel, dt);
    filter_.update_imu(gyro, accel, dt);
    filter_biased_.update_imu(biased, accel, dt);
  }

  void encoders(const SensorReadings& in, double dt) {
    wheels_.update(in.steer, in.wheel_rate, dt);
    gyro_.update_with_turn(in.steer, in.wheel_rate, attitude_.yaw() - yaw_at_enc_, dt);
    gyro_biased_.update_with_turn(in.steer, in.wheel_rate, attitude_biased_.yaw() - yaw_biased_at_enc_, dt);
    yaw_at_enc_ = attitude_.yaw();
    yaw_biased_at_enc_ = attitude_biased_.yaw();
    filter_.update_wheels(wheels_.odometry());
    filter_biased_.update_wheels(wheels_.odometry());
  }

  std::array<Estimate, kMethods> estimates() const {
    return {Estimate{wheels_.pose()}, Estimate{gyro_.pose()}, of(filter_), Estimate{gyro_biased_.pose()},
            of(filter_biased_)};
  }
  bool slipping() const { return wheels_.slipping(); }
  double slip_rms() const { return wheels_.odometry().slip_rms; }

 private:
  static Estimate of(const PoseFilter& f) { return {f.planar_pose(), f.position().z()}; }

  DeadReckoning wheels_, gyro_, gyro_biased_;
  AttitudeFilter attitude_, attitude_biased_;
  PoseFilter filter_, filter_biased_;
  double yaw_at_enc_ = 0.0, yaw_biased_at_enc_ = 0.0;
};

// the truth's slip: the forward model of the true wheel rates and steering against the true body twist
double true_slip(const RockerBogieModel& model, const RoverState& s) {
  const WheelOdometry odo = twist_from_wheels(model, s.steer, s.wheel_rate);
  const Eigen::Matrix3d Rt = s.body.rotation.transpose();
  const Eigen::Vector3d v = Rt * s.linear_velocity, w = Rt * s.angular_velocity;
  return std::sqrt(std::pow(odo.twist.x() - v.x(), 2) + std::pow(odo.twist.y() - v.y(), 2) +
                   std::pow(model.reach() * (odo.twist.z() - w.z()), 2));
}

void write_sample(std::ostream* out, const Result& r, const RoverState& s, const Estimators& e, bool event) {
  if (!out) return;
  const Eigen::Vector3d& p = s.body.translation;
  *out << r.world << ',' << r.speed << ',' << s.time << ',' << r.distance_m << ',' << p.x() << ',' << p.y() << ','
       << p.z() << ',' << s.yaw;
  for (const Estimate& m : e.estimates()) {
    *out << ',' << m.pose.x << ',' << m.pose.y << ',' << m.pose.heading;
    if (!std::isnan(m.z)) *out << ',' << m.z;
  }
  *out << ',' << e.slip_rms() << ',' << e.slipping() << ',' << event << '\n';
}

void write_sample_header(std::ostream& out) {
  out << "world,speed,t,distance,x,y,z,yaw";
  for (int m = 0; m < kMethods; ++m) {
    const std::string n = kMethodNames[m];
    out << ',' << n << "_x," << n << "_y," << n << "_heading";
    if (m == kFilter || m == kFilterBiased) out << ',' << n << "_z";
  }
  out << ",slip_rms,slipping,slip_event\n";
}

Result run_world(const std::string& name, double speed, std::ostream* samples) {
  RunOptions options;
  options.world_path = find_world(name, "dead_reckoning");
  std::ostringstream value;
  value << speed;
  options.overrides.emplace_back("speed", value.str());
  WorldDescription world = load_run_world(options);
  world.duration = world.duration * std::max(1.0, kCruiseSpeed / speed) * 1.25 + kStandstill;  // slower runs
  MissionTask rest;
  rest.type = MissionTask::Type::Wait;
  rest.name = "standstill";
  rest.duration = kStandstill;
  world.mission.insert(world.mission.begin(), rest);
  add_sensors(world.sensors);
  Simulation sim(world, load_rover_model(world.rover.urdf));
  MissionController mission;
  mission.start(sim.model(), sim.world());
  ControlLoop loop(sim, mission);

  const RoverState& s = sim.state();
  const RockerBogieModel wheel_model(sim.model().geometry);
  Estimators est(wheel_model, filter_settings(world.sensors.imu), s);
  long imu_seen = sim.sensors().imu_sample.samples, enc_seen = sim.sensors().encoder_sample.samples;
  double imu_time = 0.0, enc_time = 0.0, interval = 0.0;
  Result r;
  r.world = name;
  r.speed = speed;
  Eigen::Vector2d last_point = s.body.translation.head<2>();
  const long steps = std::lround(world.duration / world.physics.dt);
  while (loop.steps() < steps && !mission.finished() && sim.finite()) {
    loop.step();
    const SensorReadings& in = sim.sensors();
    if (fresh(in.imu_sample, imu_seen, imu_time, interval)) est.imu(in.gyro, in.accel, interval);
    if (!fresh(in.encoder_sample, enc_seen, enc_time, interval)) continue;
    est.encoders(in, interval);
    const bool event = true_slip(wheel_model, s) > kSlipEventThreshold;
    r.slip.add(event, est.slipping());
    r.distance_m += (s.body.translation.head<2>() - last_point).norm();
    last_point = s.body.translation.head<2>();
    if (r.slip.samples % kSampleDivider == 0) write_sample(samples, r, s, est, event);
  }
  r.slip.finish();
  r.outcome = mission.finished() ? "completed" : "timeout";
  const std::array<Estimate, kMethods> final_estimates = est.estimates();
  for (int m = 0; m < kMethods; ++m) r.drift[m] = drift_of(final_estimates[m], s);
  return r;
}

// "| position m (% of distance) | heading deg (deg/m) |" of one estimator
void print_drift(const Drift& d, double distance) {
  std::printf(" %.3f (%.2f %%) | %.3f (%.4f) |", d.position_m, 100.0 * d.position_m / distance,
              d.heading_rad * kRadToDeg, d.heading_rad * kRadToDeg / distance);
}

void print_drift_header() {
  std::printf(
      "| world | speed m/s | outcome | distance m | wheels: position m (%% of distance) | heading deg (deg/m) | "
      "wheels + gyro: position | heading | filter: position | heading | filter height m | biased gyro: wheels + "
      "gyro position | heading | biased gyro: filter position | heading |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
}

void print_drift_row(const Result& r) {
  std::printf("| %s | %.1f | %s | %.2f |", r.world.c_str(), r.speed, r.outcome.c_str(), r.distance_m);
  for (const Method m : {kWheels, kGyro, kFilter}) print_drift(r.drift[m], r.distance_m);
  std::printf(" %.3f |", r.drift[kFilter].height_m);
  for (const Method m : {kGyroBiased, kFilterBiased}) print_drift(r.drift[m], r.distance_m);
  std::printf("\n");
}

void print_slip_table(const std::vector<Result>& results) {
  std::printf(
      "\n| world | speed m/s | encoder samples | slip events (samples) | flagged | precision | recall | "
      "slip events (runs) | runs flagged |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Result& r : results) {
    const SlipCount& c = r.slip;
    std::printf("| %s | %.1f | %ld | %ld (%.1f %%) | %ld (%.1f %%) | %.2f | %.2f | %ld | %ld |\n", r.world.c_str(),
                r.speed, c.samples, c.events, 100.0 * c.events / std::max(1L, c.samples), c.flagged,
                100.0 * c.flagged / std::max(1L, c.samples), c.precision(), c.recall(), c.event_runs,
                c.event_runs_flagged);
  }
}

void write_runs(const std::string& path, const std::vector<Result>& results) {
  std::ofstream out(path);
  if (!out) throw OutputError("dead_reckoning: cannot write " + path);
  out << "world,speed,outcome,distance";
  for (const char* n : kMethodNames) out << ',' << n << "_position," << n << "_heading";
  out << ",filter_height,filter_biased_height,samples,slip_events,flagged,flagged_events,event_runs,"
         "event_runs_flagged\n";
  for (const Result& r : results) {
    out << r.world << ',' << r.speed << ',' << r.outcome << ',' << r.distance_m;
    for (const Drift& d : r.drift) out << ',' << d.position_m << ',' << d.heading_rad;
    const SlipCount& c = r.slip;
    out << ',' << r.drift[kFilter].height_m << ',' << r.drift[kFilterBiased].height_m << ',' << c.samples << ','
        << c.events << ',' << c.flagged << ',' << c.both << ',' << c.event_runs << ',' << c.event_runs_flagged << '\n';
  }
}

struct Options {
  std::vector<std::string> worlds;
  std::vector<double> speeds{0.1, 0.2, 0.4};
  std::string csv_dir;
};

std::vector<double> parse_speeds(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(v > 0.0 && v <= 5.0))
      throw InputError("option --speeds: '" + item + "' is not a speed in (0, 5] m/s");
    out.push_back(v);
  }
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--speeds" || a == "--csv") && i + 1 >= argc) throw InputError("option " + a + ": needs a value");
    if (a == "--speeds") {
      o.speeds = parse_speeds(argv[++i]);
    } else if (a == "--csv") {
      o.csv_dir = argv[++i];
    } else {
      o.worlds.push_back(a);
    }
  }
  if (o.worlds.empty()) o.worlds = {"flat", "rocks", "terrain"};
  return o;
}

int run(const Options& o) {
  std::ofstream samples;
  if (!o.csv_dir.empty()) {
    samples.open(o.csv_dir + "/samples.csv");
    if (!samples) throw OutputError("dead_reckoning: cannot write " + o.csv_dir + "/samples.csv");
    write_sample_header(samples);
  }
  std::vector<Result> results;
  print_drift_header();
  for (const auto& w : o.worlds) {
    for (const double v : o.speeds) {
      results.push_back(run_world(w, v, samples.is_open() ? &samples : nullptr));
      print_drift_row(results.back());
      std::fflush(stdout);
    }
  }
  print_slip_table(results);
  if (!o.csv_dir.empty()) write_runs(o.csv_dir + "/runs.csv", results);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--help") == 0) {
    std::printf(
        "usage: dead_reckoning [--speeds V,V,...] [--csv DIR] [WORLD ...]\n"
        "  default: --speeds 0.1,0.2,0.4, worlds flat rocks terrain\n");
    return 0;
  }
  try {
    return run(parse(argc, argv));
  } catch (const InputError& e) {
    std::fprintf(stderr, "dead_reckoning: %s\n", e.what());
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
