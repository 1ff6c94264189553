#pragma once
/// \file
/// \brief The rover's sensors (`<sensors>` of a world file, docs/world-format.md, or of a rover URDF,
/// docs/robot.md): an IMU, wheel encoders, and angle sensors on the steering, the rocker and bogie hinges
/// and the arm joints. What they are (SensorsSpec, read from the file), what they report (SensorReadings)
/// and the noise models that turn the simulator's exact state into those reports (one class per sensor
/// kind).
///
/// A sensor is sampled at its own rate in sim time: on the steps where floor(t rate) grows, t = steps dt,
/// so a rate that divides the physics rate samples exactly every 1 / (rate dt) steps (the first sample is
/// at t = 0). Between samples the readings hold. Noise comes from SplitMix64 streams seeded from the world
/// seed (each sensor kind its own stream): the same seed gives bit-identical readings, and a sensor whose
/// noise parameters are 0 reports the exact (quantised) value.
/// Units: m, s, rad (the world file writes angles in degrees, in attributes ending in `_deg`).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mobmanip/detail/random.hpp"
#include "mobmanip/dh.hpp"
#include "mobmanip/rocker_bogie_geometry.hpp"
#include "mobmanip/sim/arm_vector.hpp"

namespace mobmanip::sim {

/// \brief An inertial measurement unit (`<imu>`) on one link: 3-axis accelerometer and gyro in that
/// link's frame. Noise parameters are the Allan-variance ones of a datasheet.
struct ImuSpec {
  bool enabled = false;                 ///< an <imu> is declared (by the world or the rover)
  int line = 0;                         ///< line in the file that declares it, for messages
  std::string file;                     ///< that file (a rover URDF); empty: the world file
  std::string link;                     ///< the link it is fixed to (its frame is the IMU frame); empty: base_link
  double rate_hz = 100.0;               ///< Hz, samples per simulated second (at most the physics rate)
  double accel_noise_density = 0.0;     ///< m/s^2/sqrt(Hz), white noise: sigma = density sqrt(rate)
  double accel_bias_random_walk = 0.0;  ///< m/s^3/sqrt(Hz), bias drift: sigma of a step = value sqrt(dt)
  double gyro_noise_density = 0.0;      ///< rad/s/sqrt(Hz)
  double gyro_bias_random_walk = 0.0;   ///< rad/s^2/sqrt(Hz)
  double accel_range = 160.0;           ///< m/s^2, each axis saturates at +-range (16 g)
  double gyro_range = 34.9;             ///< rad/s, each axis saturates at +-range (2000 deg/s)
};

/// \brief Incremental wheel encoders on all six wheels (`<encoders>`): the accumulated angle as whole
/// ticks (floor), the rate from the tick difference between samples.
struct EncoderSpec {
  bool enabled = false;
  int line = 0;
  std::string file;               ///< the file that declares it (a rover URDF); empty: the world file
  double rate_hz = 100.0;         ///< Hz
  double ticks_per_rev = 4096.0;  ///< ticks per wheel revolution (an integer)
};

/// \brief Absolute angle sensors on a group of joints (`<steering>`, `<suspension>`, `<arm_encoders>`):
/// the true angle plus white noise, rounded to the resolution.
struct AngleSensorSpec {
  bool enabled = false;
  int line = 0;
  std::string file;         ///< the file that declares it (a rover URDF); empty: the world file
  double rate_hz = 100.0;   ///< Hz
  double resolution = 0.0;  ///< rad, one count (0: not quantised)
  double noise = 0.0;       ///< rad, standard deviation of the white noise of one sample
};

/// \brief Load cells in the wheel legs (`<wheel_forces>`): each wheel's contact force (RoverState's
/// wheel_contact_force: the rigid contacts' and the soil's) in base_link's frame, plus white noise per axis.
struct WheelForceSpec {
  bool enabled = false;
  int line = 0;
  std::string file;        ///< the file that declares it (a rover URDF); empty: the world file
  double rate_hz = 100.0;  ///< Hz
  double noise = 0.0;      ///< N, standard deviation of each axis of one sample
};

/// \brief A six-axis force-torque sensor (`<force_torque>`) in one of the rover's load joints (LoadJoint,
/// by its load_joint_name(); the arm's last joint, a wrist sensor, by default): the wrench the joint
/// transmits to its child (RoverState::joint_loads: at the anchor, in the child link's frame) plus white
/// noise per axis.
struct ForceTorqueSpec {
  bool enabled = false;
  int line = 0;
  std::string file;           ///< the file that declares it (a rover URDF); empty: the world file
  std::string joint;          ///< a load_joint_name(); empty: the arm's last joint
  double rate_hz = 100.0;     ///< Hz
  double force_noise = 0.0;   ///< N, standard deviation per axis
  double torque_noise = 0.0;  ///< N m, standard deviation per axis
};

/// The most rays one lidar scan may have (channels x beams).
inline constexpr long kMaxLidarRays = 1L << 21;

/// \brief A scanning range finder (`<lidar>`, any number, each with a name) on one link: `channels` rows
/// of `beams` rays each. Ray (c, b) leaves the sensor origin along (cos e cos a, cos e sin a, sin e) in the
/// sensor frame, a = azimuth_min + b (azimuth_max - azimuth_min) / (beams - 1) (or / beams when the span is
/// a full turn: no beam twice), e = elevation_min + c (elevation_max - elevation_min) / (channels - 1).
/// A 2D scanner is one channel at elevation 0.
struct LidarSpec {
  int line = 0;
  std::string file;                                 ///< the file that declares it (a rover URDF); empty: the world file
  std::string name;                                 ///< unique among the lidars
  bool named = false;                               ///< the file gave `name` (else lidar_N, N-th in its file)
  std::string link;                                 ///< the link it is mounted on; empty: base_link
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();    ///< m, sensor origin in the link frame
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();    ///< rad, sensor axes in the link frame (Z-Y-X)
  double rate_hz = 10.0;                            ///< Hz, scans per simulated second
  int beams = 360;                                  ///< rays per channel (per revolution)
  int channels = 1;                                 ///< rows of rays (1: a 2D scanner)
  double azimuth_min = -3.14159265358979323846;     ///< rad
  double azimuth_max = 3.14159265358979323846;      ///< rad
  double elevation_min = 0.0, elevation_max = 0.0;  ///< rad
  double range_min = 0.05;                          ///< m, nothing nearer is seen (the rays start here)
  double range_max = 30.0;                          ///< m, the farthest return
  double noise = 0.0;                               ///< m, standard deviation of the range noise of a return
  int rays() const { return beams * channels; }
};

/// The largest camera image side (px), width and height alike: what any GL 3.3 renderer can allocate.
inline constexpr int kMaxCameraSide = 4096;

/// \brief A camera (`<camera>` in `<sensors>`, any number, each with a name) on one link: an RGB image and
/// optionally a metric depth image, rendered through a SensorImageRenderer (sim/sensor_images.hpp).
/// Optical frame: the camera looks along its +x axis with +z up and +y left (the lidar's frame, the link
/// convention of the URDF); the image's columns run along -y (left to right) and its rows along -z (top to
/// bottom). Pixel (u, v) (0-based, top-left) sees along camera_pixel_ray(); its depth is the distance
/// along +x to the surface it sees.
struct CameraSensorSpec {
  int line = 0;
  std::string file;                               ///< the file that declares it (a rover URDF); empty: the world file
  std::string name;                               ///< unique among the cameras (names the folder DIR/NAME/)
  bool named = false;                             ///< the file gave `name` (else camera_N, N-th in its file)
  std::string link;                               ///< the link it is mounted on; empty: base_link
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  ///< m, optical centre in the link frame
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< rad, camera axes in the link frame (Z-Y-X)
  double rate_hz = 10.0;                          ///< Hz, images per simulated second
  int width = 320, height = 240;                  ///< px, 1 .. kMaxCameraSide
  double fov_y = 60.0 * 3.14159265358979323846 / 180.0;  ///< rad, vertical field of view, in (0, pi)
  double near_clip = 0.05;                               ///< m, nothing nearer is seen
  double far_clip = 50.0;                                ///< m, nothing farther is seen (no return)
  bool depth = true;                                     ///< render the depth image too
  double depth_noise = 0.0;  ///< m, standard deviation of the Gaussian noise of a depth return
  std::size_t pixels() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
};

/// \brief The direction pixel (u, v) of `camera` sees along, in the camera frame, scaled to x = 1 (so a
/// point at depth d is d times it). Pixel centres at u + 0.5, v + 0.5: with t = tan(fov_y / 2) and
/// a = width / height, y = -t a (2 (u + 0.5) / width - 1), z = t (1 - 2 (v + 0.5) / height).
inline Eigen::Vector3d camera_pixel_ray(const CameraSensorSpec& camera, double u, double v) {
  const double t = std::tan(0.5 * camera.fov_y);
  const double aspect = static_cast<double>(camera.width) / camera.height;
  return {1.0, -t * aspect * (2.0 * (u + 0.5) / camera.width - 1.0), t * (1.0 - 2.0 * (v + 0.5) / camera.height)};
}

/// \brief The sensors a `<sensors>` element declares: a world file's, or a rover URDF's (inside
/// `<mobmanip_rover>`, docs/robot.md); none is enabled unless declared. A simulation has the two merged
/// (merge_sensors()).
struct SensorsSpec {
  std::vector<LidarSpec> lidars;          ///< in the order of the file
  std::vector<CameraSensorSpec> cameras;  ///< in the order of the file
  ImuSpec imu;
  EncoderSpec encoders;
  AngleSensorSpec steering;      ///< one per wheel (0 for the fixed wheels)
  AngleSensorSpec suspension;    ///< rocker and bogie hinges (left, right)
  AngleSensorSpec arm_encoders;  ///< one per arm joint
  WheelForceSpec wheel_forces;
  ForceTorqueSpec force_torque;
  bool any() const;
};

/// \brief Calls `f(element, member)` for each sensor a `<sensors>` declares at most once (all but the
/// lidars and cameras), in the documented order: `element` its element's name ("imu"), `member` a pointer
/// to its spec in SensorsSpec (`SensorsSpec::*`). The one list of those kinds.
template <class F>
void for_each_single_sensor(F&& f) {
  f("imu", &SensorsSpec::imu);
  f("encoders", &SensorsSpec::encoders);
  f("steering", &SensorsSpec::steering);
  f("suspension", &SensorsSpec::suspension);
  f("arm_encoders", &SensorsSpec::arm_encoders);
  f("wheel_forces", &SensorsSpec::wheel_forces);
  f("force_torque", &SensorsSpec::force_torque);
}

inline bool SensorsSpec::any() const {
  bool some = !lidars.empty() || !cameras.empty();
  for_each_single_sensor([&](const char*, auto member) { some = some || (this->*member).enabled; });
  return some;
}

/// When a group of readings was last sampled.
struct SampleTime {
  bool present = false;                                    ///< this sensor is declared (world or rover)
  double time = std::numeric_limits<double>::quiet_NaN();  ///< s, sim time of the last sample (NaN: none yet)
  long samples = 0;                                        ///< samples so far
};

/// \brief One lidar's last scan: all its rays at the sample time (no motion within a scan).
struct LidarScan {
  std::string name;  ///< the <lidar>'s name
  SampleTime sample;
  int channels = 0, beams = 0;
  Frame pose;  ///< sensor frame -> world at the sample (the rays' origin and axes)
  /// m, ranges[c * beams + b] of ray (c, b) (LidarSpec): the distance to the nearest surface of the
  /// world (terrain, obstacles; never the rover) in [range_min, range_max], plus noise; +inf: no return
  std::vector<double> ranges;
};

/// \brief One camera's last image (RGB and, when the camera has depth, metric depth) at the sample time.
struct CameraImage {
  std::string name;  ///< the <camera>'s name
  SampleTime sample;
  int width = 0, height = 0;  ///< px
  Frame pose;                 ///< camera frame -> world at the sample (CameraSensorSpec's optical frame)
  /// width * height * 3 bytes, packed RGB8, top row first (row v, column u at 3 (v width + u))
  std::vector<std::uint8_t> rgb;
  /// m, width * height floats (empty without depth), as rgb: the depth along the camera's +x of the
  /// surface the pixel sees (terrain, obstacles and the rover itself), plus noise; +inf: no return
  /// (sky, or nothing between near_clip and far_clip)
  std::vector<float> depth;
};

/// \brief What the sensors report: the last sample of each, held until the next.
struct SensorReadings {
  SampleTime imu_sample;
  /// m/s^2, IMU frame: specific force, the mean acceleration of the IMU point over the last sample
  /// interval minus gravity, (0, 0, +g) at rest on level ground
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  /// rad/s, IMU frame: the mean angular rate over the last sample interval (rotation vector of the
  /// interval's relative rotation / its length)
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();

  SampleTime encoder_sample;
  std::array<std::int64_t, kWheelCount> wheel_ticks{};  ///< accumulated ticks since the start
  std::array<double, kWheelCount> wheel_angle{};        ///< rad, wheel_ticks 2 pi / ticks_per_rev
  std::array<double, kWheelCount> wheel_rate{};         ///< rad/s, tick difference over the sample interval

  SampleTime steer_sample;
  std::array<double, kWheelCount> steer{};  ///< rad, steering angles (0 for fixed wheels)

  SampleTime suspension_sample;
  std::array<double, 2> rocker{};  ///< rad, rocker hinge angles (left, right)
  std::array<double, 2> bogie{};   ///< rad, bogie hinge angles (left, right)

  SampleTime arm_sample;
  ArmVector arm_q;  ///< rad, one per arm joint

  SampleTime wheel_force_sample;
  std::array<Eigen::Vector3d, kWheelCount> wheel_force{};  ///< N, base_link frame: each wheel's contact force

  SampleTime force_torque_sample;
  Eigen::Vector3d ft_force = Eigen::Vector3d::Zero();   ///< N, the joint's child link frame
  Eigen::Vector3d ft_torque = Eigen::Vector3d::Zero();  ///< N m, about the joint's anchor, child link frame

  std::vector<LidarScan> lidars;     ///< one per <lidar>, in the world file's order
  std::vector<CameraImage> cameras;  ///< one per <camera>, in the world file's order
};

/// \brief When a sensor of `rate_hz` samples, on a physics step of `dt`: step k is a sample step when
/// floor(k dt rate) differs from the last sample step's (step 0 always is).
class SampleClock {
 public:
  SampleClock(double rate_hz, double dt) : rate_dt_(rate_hz * dt) {}
  /// True when step `step` (the state after `step` steps) is sampled; call once per step, in order.
  bool due(long step) {
    const auto n = static_cast<long>(static_cast<double>(step) * rate_dt_ + 1e-9);
    if (step != 0 && n == last_) return false;
    last_ = n;
    return true;
  }

 private:
  double rate_dt_;
  long last_ = -1;
};

/// \brief Standard normal deviates from a seeded SplitMix64 (Box-Muller: both of each pair are used).
class NormalDeviates {
 public:
  explicit NormalDeviates(std::uint64_t seed) : rng_(seed) {}
  double next();

 private:
  mobmanip::detail::SplitMix64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// \brief The IMU's noise model: exact kinematics of the IMU link in, accelerometer and gyro out.
class ImuModel {
 public:
  /// `gravity`: m/s^2, world frame, the gravity the simulation applies (effective_gravity(): tilted on a slope).
  ImuModel(const ImuSpec& spec, const Eigen::Vector3d& gravity, std::uint64_t seed);
  /// \brief One sample at sim time `t` (s) of the IMU link with world rotation `rotation` (IMU -> world),
  /// world velocity `velocity` (m/s) of its origin and world angular velocity `omega` (rad/s).
  /// The accelerometer reads R^T (a - g) with a the mean acceleration since the last sample,
  /// (v - v_last) / (t - t_last) (0 at the first sample); the gyro reads the rotation vector of
  /// R_last^T R over t - t_last (at the first sample R^T omega). Then bias + white noise, then saturation.
  void sample(double t, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& velocity, const Eigen::Vector3d& omega,
              SensorReadings& out);

 private:
  ImuSpec spec_;
  Eigen::Vector3d gravity_;
  NormalDeviates rng_;
  double last_t_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3d last_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero(), gyro_bias_ = Eigen::Vector3d::Zero();
};

/// \brief The wheel encoders: angle (rad) in, ticks, quantised angle and tick-difference rate out.
class WheelEncoderModel {
 public:
  explicit WheelEncoderModel(const EncoderSpec& spec)
      : rad_per_tick_(2.0 * 3.14159265358979323846 / spec.ticks_per_rev) {}
  /// One sample at sim time `t` (s) of the accumulated wheel angles (rad).
  void sample(double t, const std::array<double, kWheelCount>& angle, SensorReadings& out);

 private:
  double rad_per_tick_;
  double last_t_ = std::numeric_limits<double>::quiet_NaN();
  std::array<std::int64_t, kWheelCount> last_ticks_{};
};

/// \brief An angle sensor group: true angle + white noise, rounded to the resolution.
class AngleSensorModel {
 public:
  AngleSensorModel(const AngleSensorSpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {}
  /// The measured value of the true angle `value` (rad).
  double measure(double value);

 private:
  AngleSensorSpec spec_;
  NormalDeviates rng_;
};

/// \brief The sensors a simulation of a world with a rover has: the rover's (its URDF's `<sensors>`) with
/// the world's (the world file's `<sensors>`) over them. Per kind: a world `<imu>`, `<encoders>`,
/// `<steering>`, `<suspension>`, `<arm_encoders>`, `<wheel_forces>` or `<force_torque>` replaces the
/// rover's of that kind, whole; a world `<lidar>` or `<camera>` that names one of the rover's (its `name`
/// given) replaces it whole, in its place in the order, and is added after the rover's otherwise (one
/// without a name takes the next free default name: a world's unnamed lidar beside the rover's unnamed one
/// becomes lidar_2). A world cannot remove a rover's sensor.
SensorsSpec merge_sensors(const SensorsSpec& rover, const SensorsSpec& world);

/// \brief "FILE:LINE: ", the start of a message about the sensor declared at `line` of `file` (the
/// spec's `file`; empty: the world file `world_path`).
inline std::string sensor_where(const std::string& file, int line, const std::string& world_path) {
  return (file.empty() ? world_path : file) + ":" + std::to_string(line) + ": ";
}

/// \brief Checks a set of sensors: every rate at most the physics rate 1 / dt, and each lidar's
/// ranges and angles in order (range_min < range_max, min <= max angles, at most a full turn of azimuth).
/// \throws InputError "FILE:LINE: ..." at the sensor's line in its file (sensor_where()).
void check_sensors(const SensorsSpec& sensors, double dt, const std::string& world_path);

}  // namespace mobmanip::sim
