#pragma once
/// \file
/// \brief Dead reckoning from wheel odometry (the forward 6-wheel model, paper eq. 10) and an attitude
/// filter fusing a gyro with an accelerometer: what a rover knows of its motion from encoders and an IMU.
///
/// Frames and units: the body frame of rocker_bogie.hpp (x forward, y left, z up); the planar pose
/// (x, y, heading) is in the world plane, heading from world x to body x, counter-clockwise positive
/// (eq. 9). Attitude: Z-Y-X Euler angles (roll phi about x, pitch theta about y, yaw psi about z) of the
/// body in a world frame with z up. m, s, rad. Each class holds a const model and a few numbers of state;
/// update() takes one sample and never allocates.

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "mobmanip/angles.hpp"
#include "mobmanip/detail/sincos.hpp"
#include "mobmanip/rocker_bogie.hpp"

namespace mobmanip {

/// A planar pose: position (m) and heading (rad) in the world plane.
struct PlanarPose {
  double x = 0.0, y = 0.0, heading = 0.0;
};

/// \brief The world-plane displacement (m) of a body starting at `heading` (rad) that moves for `dt` (s)
/// with the body twist (vx, vy) (m/s, body axes) while its heading turns by `turn` (rad) at a constant
/// rate: the exact arc, integral over [0, dt] of R(heading + turn t / dt)^T (vx, vy) (eq. 9 inverted).
/// With w = turn / dt: (1 / w) [sin(turn), -(1 - cos(turn)); 1 - cos(turn), sin(turn)] (vx, vy), rotated
/// by `heading`; the series in `turn` below 1e-4 rad (no division by a vanishing w).
inline Eigen::Vector2d arc_displacement(double vx, double vy, double heading, double turn, double dt) {
  double sin_over, cos_over;  // sin(turn) / turn, (1 - cos(turn)) / turn
  if (std::fabs(turn) < 1e-4) {
    const double t2 = turn * turn;
    sin_over = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    cos_over = turn * (0.5 - t2 / 24.0);
  } else {
    sin_over = std::sin(turn) / turn;
    cos_over = (1.0 - std::cos(turn)) / turn;
  }
  const double bx = dt * (sin_over * vx - cos_over * vy), by = dt * (cos_over * vx + sin_over * vy);
  double s, c;
  detail::sincos(heading, s, c);
  return {c * bx - s * by, s * bx + c * by};
}

/// \brief Dead reckoning: each sample's wheel steering angles and rates go through the forward model
/// (twist_from_wheels, eq. 10 corrected) to a body twist, integrated as an exact arc (arc_displacement)
/// into the planar pose. The heading turns by the wheels' yaw rate, or by a heading change given from
/// elsewhere (a gyro: update_with_turn). The slip residual slip_rms (how far the six wheels disagree
/// with any rigid planar motion, m/s) flags slip when it exceeds the threshold.
class DeadReckoning {
 public:
  /// `slip_threshold`: m/s, slip_rms above it sets slipping().
  explicit DeadReckoning(const RockerBogieModel& model, double slip_threshold = 0.02)
      : model_(model), slip_threshold_(slip_threshold) {}

  /// Starts again from `pose`, with no distance travelled.
  void reset(const PlanarPose& pose = {}) {
    pose_ = pose;
    distance_ = 0.0;
    slipping_ = false;
  }

  /// \brief One sample over `dt` (s): steering angles gamma_i (rad) and wheel rates phi_dot_i (rad/s),
  /// Table 2 order, held over the interval. The heading turns by omega dt of the wheels' twist.
  /// \return The forward model's twist and slip of this sample.
  const WheelOdometry& update(const std::array<double, kWheelCount>& steering,
                              const std::array<double, kWheelCount>& rate, double dt) {
    odometry_ = twist_from_wheels(model_, steering, rate);
    integrate(odometry_.twist.z() * dt, dt);
    return odometry_;
  }

  /// \brief As update(), but the heading turns by `turn` (rad) over the interval, measured elsewhere (the
  /// gyro's yaw increment): the wheels give only the linear velocity.
  const WheelOdometry& update_with_turn(const std::array<double, kWheelCount>& steering,
                                        const std::array<double, kWheelCount>& rate, double turn, double dt) {
    odometry_ = twist_from_wheels(model_, steering, rate);
    integrate(turn, dt);
    return odometry_;
  }

  const PlanarPose& pose() const { return pose_; }
  /// m, path length so far (the integral of |(vx, vy)|).
  double distance() const { return distance_; }
  /// The last sample's forward model result (twist, per-wheel slip, slip_rms).
  const WheelOdometry& odometry() const { return odometry_; }
  /// The last sample's slip_rms exceeded the threshold: its pose increment is suspect.
  bool slipping() const { return slipping_; }
  const RockerBogieModel& model() const { return model_; }

 private:
  void integrate(double turn, double dt) {
    const double vx = odometry_.twist.x(), vy = odometry_.twist.y();
    const Eigen::Vector2d d = arc_displacement(vx, vy, pose_.heading, turn, dt);
    pose_.x += d.x();
    pose_.y += d.y();
    pose_.heading += turn;
    distance_ += std::hypot(vx, vy) * dt;
    slipping_ = odometry_.slip_rms > slip_threshold_;
  }

  const RockerBogieModel model_;
  const double slip_threshold_;
  PlanarPose pose_;
  WheelOdometry odometry_;
  double distance_ = 0.0;
  bool slipping_ = false;
};

/// Settings of the attitude filter.
struct AttitudeFilterConfig {
  double time_constant = 1.0;  ///< s, tau: how fast roll and pitch follow the accelerometer
  double gravity = 9.81;       ///< m/s^2, |g|
  /// the accelerometer corrects only while | |f| / g - 1 | is below this (at larger specific forces the
  /// body accelerates and f is not gravity)
  double accel_gate = 0.1;
};

/// \brief A complementary attitude filter: the gyro's body rates (rad/s) integrated through the Z-Y-X
/// Euler kinematics
///   phi_dot = p + (q s_phi + r c_phi) tan theta,  theta_dot = q c_phi - r s_phi,
///   psi_dot = (q s_phi + r c_phi) / c_theta,
/// then roll and pitch pulled towards the accelerometer's tilt by k = dt / (tau + dt) (a first-order
/// low-pass on the accelerometer, a high-pass on the gyro, crossing at 1 / (2 pi tau) Hz). At rest the
/// specific force is R^T (0, 0, g) = g (-s_theta, c_theta s_phi, c_theta c_phi), so
///   phi_acc = atan2(f_y, f_z),  theta_acc = atan2(-f_x, sqrt(f_y^2 + f_z^2)).
/// Yaw has no absolute reference here: it is the gyro's integral (dead reckoning's heading source).
/// Pitch stays away from +-90 deg (the Euler rates' singularity).
class AttitudeFilter {
 public:
  explicit AttitudeFilter(const AttitudeFilterConfig& config = {}) : config_(config) {}

  /// Starts from the given angles (rad).
  void reset(double roll, double pitch, double yaw) {
    roll_ = roll;
    pitch_ = pitch;
    yaw_ = yaw;
  }

  /// \brief One IMU sample over `dt` (s): body angular rate `gyro` (rad/s) and specific force `accel`
  /// (m/s^2), both in the body (IMU) frame.
  /// \return True when the accelerometer corrected roll and pitch (it passed the gate).
  bool update(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt) {
    double sr, cr;
    detail::sincos(roll_, sr, cr);
    const double cp = std::cos(pitch_), tp = std::tan(pitch_);
    const double qr = gyro.y() * sr + gyro.z() * cr;
    roll_ += (gyro.x() + qr * tp) * dt;
    pitch_ += (gyro.y() * cr - gyro.z() * sr) * dt;
    yaw_ += qr / cp * dt;
    const double f = accel.norm();
    if (!(std::fabs(f / config_.gravity - 1.0) < config_.accel_gate)) return false;
    const double k = dt / (config_.time_constant + dt);
    roll_ += k * wrap_angle(std::atan2(accel.y(), accel.z()) - roll_);
    pitch_ += k * (std::atan2(-accel.x(), std::hypot(accel.y(), accel.z())) - pitch_);
    return true;
  }

  double roll() const { return roll_; }
  double pitch() const { return pitch_; }
  double yaw() const { return yaw_; }
  const AttitudeFilterConfig& config() const { return config_; }

 private:
  const AttitudeFilterConfig config_;
  double roll_ = 0.0, pitch_ = 0.0, yaw_ = 0.0;
};

}  // namespace mobmanip
