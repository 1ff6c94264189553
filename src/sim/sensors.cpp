// The sensor noise models (sensors.hpp): IMU, wheel encoders, angle sensors; the merge of a rover's and a
// world's <sensors>, and their checks.

#include "mobmanip/sim/sensors.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "text.hpp"

namespace mobmanip::sim {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// `v` plus `sigma` times a standard normal deviate per axis (nothing drawn when sigma is 0: exact)
void add_noise(Eigen::Vector3d& v, double sigma, NormalDeviates& rng) {
  if (sigma == 0.0) return;
  for (int i = 0; i < 3; ++i) v[i] += sigma * rng.next();
}

Eigen::Vector3d saturated(const Eigen::Vector3d& v, double range) {
  return v.cwiseMax(-range).cwiseMin(range);
}

}  // namespace

double NormalDeviates::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - rng_.uniform();  // (0, 1]: the log stays finite
  const double u2 = rng_.uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_ = radius * std::sin(kTwoPi * u2);
  has_spare_ = true;
  return radius * std::cos(kTwoPi * u2);
}

ImuModel::ImuModel(const ImuSpec& spec, const Eigen::Vector3d& gravity, std::uint64_t seed)
    : spec_(spec), gravity_(gravity), rng_(seed) {}

void ImuModel::sample(double t, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& velocity,
                      const Eigen::Vector3d& omega, SensorReadings& out) {
  Eigen::Vector3d accel_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro = rotation.transpose() * omega;
  const double interval = t - last_t_;
  if (interval > 0.0) {  // false at the first sample (NaN)
    accel_world = (velocity - last_velocity_) / interval;
    const Eigen::AngleAxisd turn(last_rotation_.transpose() * rotation);
    gyro = turn.axis() * (turn.angle() / interval);
    // bias random walk over the interval
    add_noise(accel_bias_, spec_.accel_bias_random_walk * std::sqrt(interval), rng_);
    add_noise(gyro_bias_, spec_.gyro_bias_random_walk * std::sqrt(interval), rng_);
  }
  Eigen::Vector3d accel = rotation.transpose() * (accel_world - gravity_) + accel_bias_;
  gyro += gyro_bias_;
  const double root_rate = std::sqrt(spec_.rate_hz);
  add_noise(accel, spec_.accel_noise_density * root_rate, rng_);
  add_noise(gyro, spec_.gyro_noise_density * root_rate, rng_);
  out.accel = saturated(accel, spec_.accel_range);
  out.gyro = saturated(gyro, spec_.gyro_range);
  last_t_ = t;
  last_rotation_ = rotation;
  last_velocity_ = velocity;
}

void WheelEncoderModel::sample(double t, const std::array<double, kWheelCount>& angle, SensorReadings& out) {
  const double interval = t - last_t_;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const auto ticks = static_cast<std::int64_t>(std::floor(angle[i] / rad_per_tick_));
    out.wheel_ticks[i] = ticks;
    out.wheel_angle[i] = static_cast<double>(ticks) * rad_per_tick_;
    out.wheel_rate[i] = interval > 0.0 ? static_cast<double>(ticks - last_ticks_[i]) * rad_per_tick_ / interval : 0.0;
    last_ticks_[i] = ticks;
  }
  last_t_ = t;
}

double AngleSensorModel::measure(double value) {
  if (spec_.noise != 0.0) value += spec_.noise * rng_.next();
  if (spec_.resolution > 0.0) value = spec_.resolution * std::round(value / spec_.resolution);
  return value;
}

namespace {

// a lidar's ranges and angles in order; one line at its <lidar>
void check_lidar(const LidarSpec& l, const std::string& world_path) {
  const std::string where = sensor_where(l.file, l.line, world_path) + "<lidar> " + detail::quote(l.name) + ": ";
  if (!(l.range_min < l.range_max))
    throw InputError(where + "range_min " + detail::format_number(l.range_min) + " m is not below range_max " +
                     detail::format_number(l.range_max) + " m");
  if (l.azimuth_min > l.azimuth_max || l.azimuth_max - l.azimuth_min > kTwoPi * (1.0 + 1e-12))
    throw InputError(where + "azimuth_min_deg must not exceed azimuth_max_deg, and they span at most 360 deg");
  if (l.elevation_min > l.elevation_max)
    throw InputError(where + "elevation_min_deg must not exceed elevation_max_deg");
  if (static_cast<long>(l.beams) * l.channels > kMaxLidarRays)
    throw InputError(where + "channels x beams = " + std::to_string(static_cast<long>(l.beams) * l.channels) +
                     " rays, more than " + std::to_string(kMaxLidarRays));
}

// a camera's intrinsics in order; one line at its <camera>
void check_camera(const CameraSensorSpec& c, const std::string& world_path) {
  const std::string where = sensor_where(c.file, c.line, world_path) + "<camera> " + detail::quote(c.name) + ": ";
  if (!(c.near_clip < c.far_clip))
    throw InputError(where + "near " + detail::format_number(c.near_clip) + " m is not below far " +
                     detail::format_number(c.far_clip) + " m");
  if (!(c.fov_y > 0.0 && c.fov_y < 0.5 * kTwoPi))
    throw InputError(where + "fov_deg " + detail::format_number(c.fov_y * 360.0 / kTwoPi) +
                     " is not inside (0, 180) deg");
}

// `list` with each of `over` in place of the one it names, or after them all; one without a name (`kind`_N
// by default) takes the next default name that `list` does not use
template <class Spec>
void merge_by_name(std::vector<Spec>& list, const std::vector<Spec>& over, const std::string& kind) {
  const auto find = [&](const std::string& name) {
    return std::find_if(list.begin(), list.end(), [&](const Spec& mine) { return mine.name == name; });
  };
  for (const Spec& s : over) {
    const auto same = s.named ? find(s.name) : list.end();
    if (same != list.end()) {
      *same = s;
      continue;
    }
    Spec added = s;
    for (std::size_t n = list.size() + 1; !added.named && find(added.name) != list.end(); ++n)
      added.name = kind + "_" + std::to_string(n);
    list.push_back(added);
  }
}

}  // namespace

SensorsSpec merge_sensors(const SensorsSpec& rover, const SensorsSpec& world) {
  SensorsSpec out = rover;
  for_each_single_sensor([&](const char*, auto member) {
    if ((world.*member).enabled) out.*member = world.*member;
  });
  merge_by_name(out.lidars, world.lidars, "lidar");
  merge_by_name(out.cameras, world.cameras, "camera");
  return out;
}

void check_sensors(const SensorsSpec& sensors, double dt, const std::string& world_path) {
  const auto check = [&](bool enabled, const auto& spec, const char* element) {
    if (!enabled || spec.rate_hz <= 1.0 / dt * (1.0 + 1e-12)) return;
    throw InputError(sensor_where(spec.file, spec.line, world_path) + "attribute 'rate_hz' of <" + element +
                     ">: " + detail::format_number(spec.rate_hz) + " Hz is above the physics rate of " +
                     detail::format_number(1.0 / dt) + " Hz (1 / physics dt)");
  };
  for_each_single_sensor(
      [&](const char* element, auto member) { check((sensors.*member).enabled, sensors.*member, element); });
  for (const LidarSpec& l : sensors.lidars) {
    check(true, l, "lidar");
    check_lidar(l, world_path);
  }
  for (const CameraSensorSpec& c : sensors.cameras) {
    check(true, c, "camera");
    check_camera(c, world_path);
  }
}

}  // namespace mobmanip::sim
