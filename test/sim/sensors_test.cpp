// The sensor models (sensors.hpp) against hand-derived readings, and the sensors of a running Simulation
// against its ground truth.

#include "mobmanip/sim/sensors.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

Eigen::Matrix3d rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// At rest the accelerometer reads -g in its own frame: (0, 0, +g) level, tilted with the body.
TEST(ImuModel, AtRestReadsGravityInItsFrame) {
  ImuSpec spec;
  ImuModel imu(spec, kGravity, 1);
  SensorReadings r;
  for (int k = 0; k < 3; ++k) {
    imu.sample(0.01 * k, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), r);
    EXPECT_LT((r.accel - Eigen::Vector3d(0.0, 0.0, 9.81)).norm(), 1e-9) << r.accel.transpose();
    EXPECT_LT(r.gyro.norm(), 1e-12);
  }
  // pitched nose-down by 10 deg: gravity has a +x component in the body frame of g sin(10 deg)
  const Eigen::Matrix3d pitched = rotation(10.0 * kPi / 180.0, Eigen::Vector3d::UnitY());
  ImuModel tilted(spec, kGravity, 1);
  tilted.sample(0.0, pitched, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), r);
  tilted.sample(0.01, pitched, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), r);
  const double s = std::sin(10.0 * kPi / 180.0), c = std::cos(10.0 * kPi / 180.0);
  EXPECT_LT((r.accel - Eigen::Vector3d(-9.81 * s, 0.0, 9.81 * c)).norm(), 1e-9) << r.accel.transpose();
}

// A constant rate about a fixed axis: the gyro reads it exactly (the interval's rotation vector), in the
// IMU frame; a point on a circle: the accelerometer reads the mean acceleration dv / dt minus gravity.
TEST(ImuModel, ReadsTheIntervalsRateAndAcceleration) {
  ImuSpec spec;
  ImuModel imu(spec, kGravity, 1);
  SensorReadings r;
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  const double rate = 0.7, dt = 0.01;
  const Eigen::Matrix3d base = rotation(0.4, Eigen::Vector3d::UnitX());
  for (int k = 0; k < 5; ++k) {
    const Eigen::Matrix3d rk = rotation(rate * dt * k, axis) * base;               // world rate `rate` about `axis`
    const Eigen::Vector3d v(std::cos(0.5 * k * dt), std::sin(0.5 * k * dt), 0.0);  // speed 1 m/s, turning at 0.5 rad/s
    imu.sample(k * dt, rk, v, rate * axis, r);
    EXPECT_LT((r.gyro - rk.transpose() * (rate * axis)).norm(), 1e-12) << k;
    if (k == 0) continue;
    const Eigen::Vector3d v0(std::cos(0.5 * (k - 1) * dt), std::sin(0.5 * (k - 1) * dt), 0.0);
    const Eigen::Vector3d want = rk.transpose() * ((v - v0) / dt - kGravity);
    EXPECT_LT((r.accel - want).norm(), 1e-9) << k;
    // the mean centripetal acceleration is close to v omega = 0.5 m/s^2
    EXPECT_NEAR((v - v0).norm() / dt, 0.5, 1e-4);
  }
}

// White noise of density N at rate f has sigma N sqrt(f) per sample; the same seed repeats it bit for bit,
// another seed does not; saturation clips each axis.
TEST(ImuModel, NoiseHasItsDensityAndRepeatsWithTheSeed) {
  ImuSpec spec;
  spec.rate_hz = 200.0;
  spec.accel_noise_density = 0.004;  // sigma 0.004 sqrt(200) = 0.0566 m/s^2
  spec.gyro_noise_density = 0.0005;  // sigma 0.00707 rad/s
  ImuModel a(spec, kGravity, 7), b(spec, kGravity, 7), other(spec, kGravity, 8);
  SensorReadings ra, rb, ro;
  const int n = 20000;
  double sum_a = 0.0, sum_a2 = 0.0, sum_g2 = 0.0;
  bool differ = false;
  for (int k = 0; k < n; ++k) {
    const double t = k / spec.rate_hz;
    a.sample(t, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ra);
    b.sample(t, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), rb);
    other.sample(t, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ro);
    ASSERT_EQ(ra.accel, rb.accel);
    ASSERT_EQ(ra.gyro, rb.gyro);
    differ = differ || ro.accel != ra.accel;
    sum_a += ra.accel.x();
    sum_a2 += ra.accel.x() * ra.accel.x();
    sum_g2 += ra.gyro.squaredNorm() / 3.0;
  }
  EXPECT_TRUE(differ);
  const double mean = sum_a / n, sigma = std::sqrt(sum_a2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.0566 / std::sqrt(n));
  EXPECT_NEAR(sigma, 0.004 * std::sqrt(200.0), 0.03 * 0.0566);  // 3 %: ~4 standard errors of 20000 samples
  EXPECT_NEAR(std::sqrt(sum_g2 / n), 0.0005 * std::sqrt(200.0), 0.03 * 0.00707);

  ImuSpec narrow;
  narrow.accel_range = 5.0;
  narrow.gyro_range = 1.0;
  ImuModel clip(narrow, kGravity, 1);
  clip.sample(0.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, -3.0, 2.0), ra);
  EXPECT_EQ(ra.accel, Eigen::Vector3d(0.0, 0.0, 5.0));
  EXPECT_EQ(ra.gyro, Eigen::Vector3d(0.5, -1.0, 1.0));
}

// The bias random walk: after time T its spread is K sqrt(T) (white noise off).
TEST(ImuModel, BiasWalksWithItsRandomWalk) {
  ImuSpec spec;
  spec.gyro_bias_random_walk = 0.001;  // rad/s/sqrt(s)
  const int runs = 400, steps = 100;   // 100 samples of 0.01 s: T = 1 s, spread 0.001 rad/s
  double sum2 = 0.0;
  for (int run = 0; run < runs; ++run) {
    ImuModel imu(spec, kGravity, static_cast<std::uint64_t>(run + 1));
    SensorReadings r;
    for (int k = 0; k <= steps; ++k)
      imu.sample(0.01 * k, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), r);
    sum2 += r.gyro.squaredNorm() / 3.0;
    EXPECT_LT((r.accel - Eigen::Vector3d(0.0, 0.0, 9.81)).norm(), 1e-12);  // the accelerometer has none
  }
  EXPECT_NEAR(std::sqrt(sum2 / runs), 0.001, 0.1 * 0.001);  // 1200 values: ~5 standard errors
}

TEST(WheelEncoderModel, CountsWholeTicksAndRatesFromTheirDifference) {
  EncoderSpec spec;
  spec.ticks_per_rev = 4096;
  WheelEncoderModel enc(spec);
  SensorReadings r;
  const double tick = 2.0 * kPi / 4096.0;
  std::array<double, kWheelCount> angle{0.0, 1.0, -1.0, 10.5 * tick, 2.0 * kPi, -0.25 * tick};
  enc.sample(0.0, angle, r);
  const std::array<std::int64_t, kWheelCount> want{0, 651, -652, 10, 4096, -1};  // floor(angle / tick)
  EXPECT_EQ(r.wheel_ticks, want);
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    EXPECT_EQ(r.wheel_rate[i], 0.0);
    EXPECT_NEAR(r.wheel_angle[i], want[i] * tick, 1e-15);
    EXPECT_LE(r.wheel_angle[i], angle[i] + 1e-15);
    EXPECT_GT(r.wheel_angle[i], angle[i] - tick);
  }
  for (auto& a : angle) a += 0.3;  // 0.3 rad in 0.05 s: 6 rad/s, within one tick per interval
  enc.sample(0.05, angle, r);
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    EXPECT_NEAR(r.wheel_rate[i], 6.0, tick / 0.05 + 1e-12) << i;
    EXPECT_EQ(r.wheel_rate[i], (r.wheel_ticks[i] - want[i]) * tick / 0.05);
  }
}

TEST(AngleSensorModel, RoundsToItsResolutionAndIsExactWithoutNoise) {
  AngleSensorSpec exact;
  AngleSensorModel e(exact, 1);
  EXPECT_EQ(e.measure(0.123456789), 0.123456789);
  AngleSensorSpec counts;
  counts.resolution = 0.01;
  AngleSensorModel q(counts, 1);
  EXPECT_NEAR(q.measure(0.123456789), 0.12, 1e-15);
  EXPECT_NEAR(q.measure(-0.125001), -0.13, 1e-15);
  AngleSensorSpec noisy;
  noisy.noise = 0.002;
  AngleSensorModel n1(noisy, 3), n2(noisy, 3);
  double sum2 = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const double v = n1.measure(0.5);
    ASSERT_EQ(v, n2.measure(0.5));
    sum2 += (v - 0.5) * (v - 0.5);
  }
  EXPECT_NEAR(std::sqrt(sum2 / 10000), 0.002, 0.03 * 0.002);
}

// floor(t rate) grows: every 10th step at 100 Hz on 1 ms, 300 samples a second at 300 Hz.
TEST(SampleClock, SamplesAtItsRateInSimTime) {
  SampleClock c100(100.0, 0.001), c300(300.0, 0.001), c1000(1000.0, 0.001);
  std::vector<long> due;
  int n300 = 0, n1000 = 0;
  for (long k = 0; k < 1000; ++k) {
    if (c100.due(k)) due.push_back(k);
    n300 += c300.due(k) ? 1 : 0;
    n1000 += c1000.due(k) ? 1 : 0;
  }
  ASSERT_EQ(due.size(), 100u);
  for (std::size_t i = 0; i < due.size(); ++i) EXPECT_EQ(due[i], static_cast<long>(10 * i));
  EXPECT_EQ(n300, 300);
  EXPECT_EQ(n1000, 1000);
}

// ---- in the simulation -------------------------------------------------------------------------------

std::string sensor_world(const std::string& sensors, const std::string& extra = "") {
  return rover_line() + "\n<ground/>\n" + extra + "<sensors>\n" + sensors + "\n</sensors>";
}

// the mean IMU reading over `seconds` (one per sample), and the mean of -g in the body frame meanwhile
struct MeanReadings {
  Eigen::Vector3d accel = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::Zero();
};
MeanReadings mean_readings(Simulation& sim, Controller& controller, double seconds) {
  MeanReadings m;
  long last = sim.sensors().imu_sample.samples, n = 0;
  const Eigen::Vector3d g = effective_gravity(sim.world().physics);
  run_steps(sim, controller, seconds, [&](const RoverState& s) {
    if (sim.sensors().imu_sample.samples == last) return;
    last = sim.sensors().imu_sample.samples;
    m.accel += sim.sensors().accel;
    m.gyro += sim.sensors().gyro;
    m.up -= s.body.rotation.transpose() * g;
    ++n;
  });
  m.accel /= static_cast<double>(n);
  m.gyro /= static_cast<double>(n);
  m.up /= static_cast<double>(n);
  return m;
}

const char* kAllSensors =
    "<imu rate_hz=\"200\"/><encoders rate_hz=\"100\" ticks_per_rev=\"4096\"/><steering rate_hz=\"50\"/>"
    "<suspension rate_hz=\"50\"/><arm_encoders rate_hz=\"50\"/>";

// Noise off: the joint sensors read the state at their sample times; the IMU at rest reads gravity; the
// controller sees the readings through RoverState::sensors.
TEST(SimulationSensors, NoiselessSensorsReadTheState) {
  const WorldDescription world = world_from_text(sensor_world(kAllSensors));
  Simulation sim(world, load_rover_model(world.rover.urdf));
  ASSERT_EQ(sim.state().sensors, &sim.sensors());
  const SensorReadings& r = sim.sensors();
  EXPECT_TRUE(r.imu_sample.present && r.encoder_sample.present && r.arm_sample.present);
  EXPECT_EQ(r.imu_sample.time, 0.0);
  FixedCommand drive;
  drive.command.wheel_rate.fill(2.0);
  drive.command.steer = {0.1, 0.0, -0.1, 0.1, 0.0, -0.1};
  run_steps(sim, drive, 2.0, [&](const RoverState& s) {
    if (r.encoder_sample.time == s.time)
      for (std::size_t i = 0; i < kWheelCount; ++i) {
        EXPECT_LE(r.wheel_angle[i], s.wheel_angle[i]);
        EXPECT_GT(r.wheel_angle[i], s.wheel_angle[i] - 2.0 * kPi / 4096.0);
      }
    if (r.steer_sample.time == s.time) {
      EXPECT_EQ(r.steer, s.steer);
    }
    if (r.suspension_sample.time == s.time) {
      EXPECT_EQ(r.rocker, s.rocker);
      EXPECT_EQ(r.bogie, s.bogie);
    }
    if (r.arm_sample.time == s.time) {
      EXPECT_EQ(r.arm_q, s.arm_q);
    }
  });
  EXPECT_NEAR(r.imu_sample.time, 2.0, 1e-12);
  EXPECT_EQ(r.imu_sample.samples, 401);
  EXPECT_EQ(r.encoder_sample.samples, 201);
  EXPECT_EQ(r.steer_sample.samples, 101);
  // the gyro's yaw rate is the body's (mean over the last 5 ms, so close to the instantaneous one)
  EXPECT_NEAR(r.gyro.z(), (sim.state().body.rotation.transpose() * sim.state().angular_velocity).z(), 0.02);

  // standing still: the body jitters on its contacts (a few mm/s, 1-2 m/s^2 between 5 ms samples), so over
  // the last second the accelerometer's mean is -g in the body frame: the mean acceleration is dv / 1 s
  FixedCommand stop;
  run_steps(sim, stop, 2.0, [](const RoverState&) {});
  const MeanReadings rest = mean_readings(sim, stop, 1.0);
  EXPECT_LT((rest.accel - rest.up).norm(), 0.02) << rest.accel.transpose();
  EXPECT_LT(rest.gyro.norm(), 0.002);
}

// On a slope the gravity is tilted: at rest the IMU reads the tilted gravity, not (0, 0, g).
TEST(SimulationSensors, OnASlopeTheAccelerometerSeesTheTiltedGravity) {
  WorldDescription world = world_from_text(sensor_world("<imu rate_hz=\"100\"/>"));
  apply_world_override(world, "slope_deg", "8");
  apply_world_override(world, "suspension.locked", "1");
  apply_world_override(world, "friction", "3");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  FixedCommand stop;
  run_steps(sim, stop, 1.0, [](const RoverState&) {});
  const MeanReadings rest = mean_readings(sim, stop, 1.0);
  EXPECT_LT((rest.accel - rest.up).norm(), 0.02) << rest.accel.transpose();
  // the body stands nearly parallel to the slope: g sin(8 deg) = 1.37 m/s^2 along its x axis
  EXPECT_NEAR(std::hypot(rest.accel.x(), rest.accel.y()), 9.81 * std::sin(8.0 * kPi / 180.0), 0.1);
}

// The same seed gives bit-identical noisy readings; another seed other readings.
TEST(SimulationSensors, TheWorldSeedRepeatsTheNoise) {
  const std::string noisy =
      "<imu rate_hz=\"100\" accel_noise_density=\"0.003\" gyro_noise_density=\"0.0002\" "
      "gyro_bias_random_walk=\"1e-4\"/><steering noise_deg=\"0.1\"/><suspension noise_deg=\"0.1\"/>";
  const auto readings = [&](std::int64_t seed) {
    WorldDescription world = world_from_text(sensor_world(noisy));
    world.seed = static_cast<std::uint64_t>(seed);
    Simulation sim(world, load_rover_model(world.rover.urdf));
    FixedCommand drive;
    drive.command.wheel_rate.fill(1.0);
    std::vector<double> out;
    run_steps(sim, drive, 0.5, [&](const RoverState&) {
      const SensorReadings& r = sim.sensors();
      out.insert(out.end(), {r.accel.x(), r.accel.y(), r.accel.z(), r.gyro.z(), r.steer[0], r.rocker[1]});
    });
    return out;
  };
  const std::vector<double> a = readings(5), b = readings(5), c = readings(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// The simulation checks what the world file cannot: the IMU link exists, the rate after --set physics.dt.
TEST(SimulationSensors, ABadLinkOrRateIsAnErrorAtItsLine) {
  const RoverModel model = load_rover_model(source_path("urdf/rover.urdf"));
  const WorldDescription bad_link = world_from_text(sensor_world("<imu link=\"mast\"/>"));
  try {
    Simulation sim(bad_link, model);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.world:5: attribute 'link' of <imu>: the rover has no link 'mast'"), std::string::npos) << m;
    EXPECT_NE(m.find("base_link"), std::string::npos) << m;
  }
  WorldDescription fast = world_from_text(sensor_world("\n<encoders rate_hz=\"800\"/>"));
  apply_world_override(fast, "physics.dt", "0.002");
  try {
    Simulation sim(fast, model);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.world:6: attribute 'rate_hz' of <encoders>: 800 Hz is above the "
                                         "physics rate of 500 Hz"),
              std::string::npos)
        << e.what();
  }
}

// A world without <sensors> reports none (and the state's pointer is still set).
TEST(SimulationSensors, AWorldWithoutSensorsHasNone) {
  const WorldDescription world = world_from_text(rover_line() + "\n<ground/>");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  sim.step();
  ASSERT_NE(sim.state().sensors, nullptr);
  EXPECT_FALSE(sim.sensors().imu_sample.present);
  EXPECT_EQ(sim.sensors().imu_sample.samples, 0);
  EXPECT_EQ(sim.sensors().encoder_sample.samples, 0);
}

// ---- a rover's sensors and a world's --------------------------------------------------------------------

LidarSpec lidar(const std::string& name, double rate_hz, bool named = true) {
  LidarSpec l;
  l.name = name;
  l.named = named;
  l.rate_hz = rate_hz;
  return l;
}

CameraSensorSpec camera(const std::string& name, int width, bool named = true) {
  CameraSensorSpec c;
  c.name = name;
  c.named = named;
  c.width = width;
  return c;
}

std::vector<std::string> names(const std::vector<LidarSpec>& lidars) {
  std::vector<std::string> out;
  for (const LidarSpec& l : lidars) out.push_back(l.name);
  return out;
}

// Per kind the world's replaces the rover's; lidars and cameras by name, the world's others after the rover's.
TEST(MergeSensors, TheWorldOverridesTheRoverByKindAndByName) {
  SensorsSpec rover;
  for (auto* rate : {&rover.imu.rate_hz, &rover.encoders.rate_hz, &rover.steering.rate_hz, &rover.suspension.rate_hz,
                     &rover.arm_encoders.rate_hz, &rover.wheel_forces.rate_hz, &rover.force_torque.rate_hz})
    *rate = 10.0;
  rover.imu.enabled = rover.encoders.enabled = rover.suspension.enabled = rover.force_torque.enabled = true;
  rover.imu.file = rover.encoders.file = "rover.urdf";
  rover.imu.link = "mast";
  rover.lidars = {lidar("front", 10.0), lidar("rear", 10.0)};
  rover.cameras = {camera("mast", 64)};
  SensorsSpec world;
  world.imu.enabled = true;  // replaces the rover's, link and all
  world.imu.rate_hz = 50.0;
  world.steering.enabled = true;  // the rover has none: added
  world.steering.rate_hz = 20.0;
  world.force_torque.enabled = true;
  world.force_torque.rate_hz = 30.0;
  world.lidars = {lidar("top", 5.0), lidar("front", 20.0)};
  world.cameras = {camera("hand", 32), camera("mast", 128)};

  const SensorsSpec m = merge_sensors(rover, world);
  EXPECT_TRUE(m.imu.enabled);
  EXPECT_EQ(m.imu.rate_hz, 50.0);
  EXPECT_EQ(m.imu.link, "");
  EXPECT_EQ(m.imu.file, "");  // the world's: its messages name the world file
  EXPECT_TRUE(m.encoders.enabled);
  EXPECT_EQ(m.encoders.rate_hz, 10.0);  // the world has none: the rover's stays
  EXPECT_EQ(m.encoders.file, "rover.urdf");
  EXPECT_TRUE(m.steering.enabled);
  EXPECT_EQ(m.steering.rate_hz, 20.0);
  EXPECT_TRUE(m.suspension.enabled);
  EXPECT_EQ(m.suspension.rate_hz, 10.0);
  EXPECT_FALSE(m.arm_encoders.enabled);
  EXPECT_FALSE(m.wheel_forces.enabled);
  EXPECT_EQ(m.force_torque.rate_hz, 30.0);
  EXPECT_EQ(names(m.lidars), (std::vector<std::string>{"front", "rear", "top"}));
  EXPECT_EQ(m.lidars[0].rate_hz, 20.0);  // the world's "front", in the rover's place
  EXPECT_EQ(m.lidars[1].rate_hz, 10.0);
  ASSERT_EQ(m.cameras.size(), 2u);
  EXPECT_EQ(m.cameras[0].name, "mast");
  EXPECT_EQ(m.cameras[0].width, 128);
  EXPECT_EQ(m.cameras[1].name, "hand");

  // either side alone is itself
  const SensorsSpec only_rover = merge_sensors(rover, SensorsSpec{});
  EXPECT_EQ(names(only_rover.lidars), (std::vector<std::string>{"front", "rear"}));
  EXPECT_EQ(only_rover.imu.link, "mast");
  EXPECT_FALSE(only_rover.steering.enabled);
  const SensorsSpec only_world = merge_sensors(SensorsSpec{}, world);
  EXPECT_EQ(names(only_world.lidars), (std::vector<std::string>{"top", "front"}));
  EXPECT_FALSE(only_world.encoders.enabled);
  EXPECT_FALSE(merge_sensors(SensorsSpec{}, SensorsSpec{}).any());
}

// A file's lidars and cameras are named or take kind_N (the N-th of their kind); which is recorded.
TEST(MergeSensors, TheLoaderRecordsWhichNamesWereGiven) {
  const WorldDescription w = world_from_text(
      rover_line() + "<ground/><sensors><lidar/><lidar name=\"top\"/><camera name=\"mast\"/><camera/></sensors>");
  ASSERT_EQ(w.sensors.lidars.size(), 2u);
  EXPECT_EQ(w.sensors.lidars[0].name, "lidar_1");
  EXPECT_FALSE(w.sensors.lidars[0].named);
  EXPECT_TRUE(w.sensors.lidars[1].named);
  ASSERT_EQ(w.sensors.cameras.size(), 2u);
  EXPECT_TRUE(w.sensors.cameras[0].named);
  EXPECT_EQ(w.sensors.cameras[1].name, "camera_2");
  EXPECT_FALSE(w.sensors.cameras[1].named);
}

// A world's lidar or camera without a name is another sensor, never the rover's of its default name: it
// takes the next default name the rover's do not use.
TEST(MergeSensors, AnUnnamedWorldSensorIsAddedUnderTheNextFreeDefaultName) {
  SensorsSpec rover;
  rover.lidars = {lidar("lidar_1", 10.0, false), lidar("lidar_2", 10.0, true)};  // the second named so
  rover.cameras = {camera("camera_1", 64, false)};
  SensorsSpec world;
  world.lidars = {lidar("lidar_1", 20.0, false), lidar("lidar_2", 5.0, false)};
  world.cameras = {camera("camera_1", 32, false), camera("camera_1", 16, true)};  // the second names the rover's
  const SensorsSpec m = merge_sensors(rover, world);
  EXPECT_EQ(names(m.lidars), (std::vector<std::string>{"lidar_1", "lidar_2", "lidar_3", "lidar_4"}));
  EXPECT_EQ(m.lidars[0].rate_hz, 10.0);  // the rover's stay as they were
  EXPECT_EQ(m.lidars[1].rate_hz, 10.0);
  EXPECT_EQ(m.lidars[2].rate_hz, 20.0);
  EXPECT_EQ(m.lidars[3].rate_hz, 5.0);
  ASSERT_EQ(m.cameras.size(), 2u);
  EXPECT_EQ(m.cameras[0].width, 16);  // replaced by the world's named camera_1
  EXPECT_EQ(m.cameras[1].name, "camera_2");
  EXPECT_EQ(m.cameras[1].width, 32);
}

// worlds/rover_sensors.world: the rover's sensors (urdf/rover_sensors.urdf) in the simulation, the world's
// <imu> in place of the rover's; the rover's lidar scans the world's wall.
TEST(SimulationSensors, ARoversSensorsAreSimulatedUnderTheWorlds) {
  const WorldDescription world = load_world(source_path("worlds/rover_sensors.world"));
  const RoverModel model = load_rover_model(world.rover.urdf);
  EXPECT_TRUE(world.sensors.imu.enabled);
  EXPECT_TRUE(world.sensors.lidars.empty());
  ASSERT_EQ(model.sensors.lidars.size(), 1u);
  EXPECT_GT(model.sensors.imu.accel_noise_density, 0.0);
  Simulation sim(world, model);
  const SensorsSpec& s = sim.world().sensors;
  EXPECT_EQ(s.imu.rate_hz, 100.0);
  EXPECT_EQ(s.imu.accel_noise_density, 0.0);  // the world's IMU, noise-free
  EXPECT_TRUE(s.encoders.enabled && s.suspension.enabled);
  EXPECT_FALSE(s.steering.enabled);
  const SensorReadings& r = sim.sensors();
  EXPECT_TRUE(r.imu_sample.present && r.encoder_sample.present && r.suspension_sample.present);
  EXPECT_FALSE(r.steer_sample.present);
  ASSERT_EQ(r.lidars.size(), 1u);
  EXPECT_EQ(r.lidars[0].name, "front");
  FixedCommand stop;
  run_steps(sim, stop, 0.25, [](const RoverState&) {});
  EXPECT_EQ(r.lidars[0].sample.samples, 3);  // t = 0, 0.1, 0.2
  EXPECT_EQ(r.imu_sample.samples, 26);
  // beam 180 looks straight ahead (azimuth 0): the wall's face at x = 3.9, the lidar 0.3 m ahead of base_link
  ASSERT_EQ(r.lidars[0].ranges.size(), 360u);
  EXPECT_NEAR(r.lidars[0].ranges[180], 3.9 - 0.3 - sim.state().body.translation.x(), 0.05);
}

}  // namespace
}  // namespace mobmanip::sim::test
