#pragma once
/// \file
/// \brief An error-state Kalman filter for the rover's 3D body pose: the gyro turns the attitude, the wheel
/// odometry's body velocity (eq. 10, `twist_from_wheels`) moves the position along the body's tilted axes,
/// the accelerometer's gravity direction corrects roll and pitch (and the horizontal gyro bias), and the
/// wheels' yaw rate measures the gyro's z rate minus its bias (the yaw bias). docs/estimation.md derives
/// it, with the Jacobians.
///
/// Frames and units: world z up (gravity along -z); body frame of rocker_bogie.hpp (x forward, y left, z
/// up), the IMU axes being the body axes. The attitude q is the unit quaternion body -> world (R = R(q)),
/// errors are right perturbations R_true = R Exp(dtheta) (dtheta in body axes). m, s, rad. The state is a
/// fixed-size nominal (p, q, b_g) and a 9x9 covariance of the error (dp, dtheta, db_g); no update allocates.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "mobmanip/odometry.hpp"
#include "mobmanip/rocker_bogie.hpp"

namespace mobmanip {

/// Settings of the pose filter: the IMU's datasheet numbers (Allan-variance parameters) and the wheels'.
struct PoseFilterSettings {
  double gravity = 9.81;                ///< m/s^2, |g|
  double gyro_noise_density = 1e-4;     ///< rad/s/sqrt(Hz), angle random walk: var(angle) += N^2 dt
  double gyro_bias_random_walk = 1e-5;  ///< rad/s^2/sqrt(Hz): var(b_g) += K^2 dt
  double accel_noise_density = 0.002;   ///< m/s^2/sqrt(Hz): a sample's sigma is N / sqrt(dt)
  /// m/s^2, 1 sigma of the body's own acceleration that the gate lets through (bumps, speed changes):
  /// added to the accelerometer's white noise in the gravity-direction update
  double accel_dynamic_noise = 0.3;
  /// the accelerometer corrects only while | |f| / g - 1 | is below this (the AttitudeFilter's gate)
  double accel_gate = 0.1;
  /// m/s/sqrt(Hz), the wheels' horizontal velocity error as a white noise: var(position) += q^2 dt per axis
  double velocity_noise_density = 0.01;
  /// m/s/sqrt(Hz), the same along body z, which the planar wheel model sets to 0 (suspension motion)
  double vertical_velocity_noise_density = 0.02;
  /// m/s, slip_rms up to this is the encoders' and steering sensors' own noise (quantisation), not slip: the
  /// noise terms below grow with slip_rms beyond it
  double slip_noise_floor = 0.01;
  /// sqrt(s), the velocity noise density grows by this times the slip beyond the floor (m/s)
  double slip_velocity_gain = 1.0;
  /// rad/s, 1 sigma of the wheels' yaw rate of one odometry sample at rest and without slip
  double yaw_rate_noise = 0.005;
  /// rad/m, the yaw rate's sigma grows by this times the wheels' speed |(vx, vy)| (m/s): the planar model's
  /// yaw error on uneven ground is systematic and grows with speed (docs/validation.md section 4), so the
  /// moving wheels must not pin the yaw bias; at rest their zero rate does
  double yaw_rate_speed_gain = 1.0;
  /// the yaw rate's sigma grows by this times its own magnitude |omega_w| (rad/s): turning in place, the
  /// wheels skid and over- or under-count the turn by a systematic fraction, which must not pin the yaw bias
  double yaw_rate_relative_error = 0.5;
  /// 1/m, the yaw rate's sigma grows by this times the slip beyond the floor (m/s): slipping wheels' yaw is
  /// not trusted
  double slip_yaw_rate_gain = 10.0;
  /// the wheels' yaw rate is dropped when its innovation y exceeds this many sigmas, y^2 > gate^2 S: the body
  /// still swaying on the suspension after the wheels stopped turns at a rate the wheels cannot see
  double yaw_rate_gate = 4.0;
  double initial_position_sigma = 1e-3;  ///< m, reset(): 1 sigma of each position axis
  double initial_attitude_sigma = 0.01;  ///< rad, reset(): 1 sigma of each attitude error axis
  double initial_bias_sigma = 0.005;     ///< rad/s, reset(): 1 sigma of each gyro bias axis (turn-on bias)
};

/// What a filter call did with its input.
enum class PoseFilterStatus {
  Ok,          ///< used
  Gated,       ///< update_imu: the accelerometer not used, | |f| / g - 1 | beyond the gate (the prediction made);
               ///< update_wheels: the yaw rate not used, beyond yaw_rate_gate (the velocity taken)
  NonFinite,   ///< a NaN or infinite input: nothing changed
  BadInterval  ///< dt not positive (or not finite): nothing changed
};

/// \brief The error-state Kalman filter of the body pose (docs/estimation.md).
///
/// Nominal state x = (p, q, b_g): position (m, world) of the body reference point, attitude (body -> world),
/// gyro bias (rad/s, body). Error state dx = (dp, dtheta, db_g) in R^9, covariance P. Per IMU sample
/// (update_imu): predict with omega = gyro - b_g over dt,
///   q <- q Exp(omega dt),  p <- p + R J_l(omega dt) v dt,
/// with v the last wheel odometry's body velocity (vx, vy, 0): the exact motion at a constant body twist
/// (J_l the left Jacobian of SO(3): a planar turn gives arc_displacement's arc), so that motion along a
/// slope moves p in 3D. Then the accelerometer's direction f / |f| measures R^T e_z (gravity in the body)
/// when it passes the gate. Per odometry sample (update_wheels): the wheels' yaw rate omega_w measures the
/// mean gyro z rate since the last odometry sample minus b_g,z, with a variance growing with the wheels'
/// speed, |omega_w| and slip_rms; and its body velocity is held for the predictions that follow. The
/// formulation is Sola's error-state Kalman filter ("Quaternion kinematics for the error-state Kalman
/// filter", 2017) with right (body-axis) attitude errors.
class PoseFilter {
 public:
  using Vector9d = Eigen::Matrix<double, 9, 1>;
  using Matrix9d = Eigen::Matrix<double, 9, 9>;
  static constexpr int kPosition = 0, kAttitude = 3, kBias = 6;  ///< offsets of the error blocks in dx

  explicit PoseFilter(const PoseFilterSettings& settings = {}) : settings_(settings) { reset(); }

  /// \brief Starts from `position` (m, world), `attitude` (body -> world, normalised here) and gyro bias
  /// `bias` (rad/s) with error covariance `covariance`; no wheel velocity until update_wheels().
  void reset(const Eigen::Vector3d& position, const Eigen::Quaterniond& attitude, const Eigen::Vector3d& bias,
             const Matrix9d& covariance) {
    p_ = position;
    q_ = attitude.normalized();
    bias_ = bias;
    P_ = covariance;
    symmetrise();
    velocity_.setZero();
    slip_ = 0.0;
    gyro_z_sum_ = gyro_time_ = 0.0;
  }

  /// \brief Starts from a planar pose at height `z` (m) with roll and pitch (rad, Z-Y-X), zero bias, and
  /// the settings' initial covariance.
  void reset(const PlanarPose& pose = {}, double z = 0.0, double roll = 0.0, double pitch = 0.0) {
    reset(Eigen::Vector3d(pose.x, pose.y, z), quaternion_from_rpy(roll, pitch, pose.heading), Eigen::Vector3d::Zero(),
          initial_covariance(settings_));
  }

  /// The diagonal covariance of the settings' initial sigmas.
  static Matrix9d initial_covariance(const PoseFilterSettings& s) {
    Vector9d d;
    d << Eigen::Vector3d::Constant(s.initial_position_sigma * s.initial_position_sigma),
        Eigen::Vector3d::Constant(s.initial_attitude_sigma * s.initial_attitude_sigma),
        Eigen::Vector3d::Constant(s.initial_bias_sigma * s.initial_bias_sigma);
    return d.asDiagonal();
  }

  /// \brief One IMU sample over `dt` (s): body rate `gyro` (rad/s) and specific force `accel` (m/s^2),
  /// both IMU (= body) axes. Predicts, then corrects with the gravity direction unless gated: the specific
  /// force less the centripetal term omega x v (the wheels' velocity turning with the body) is taken as
  /// gravity, and its correction is kept to tilt and the horizontal bias (the gain's components along the
  /// body's vertical h, and on position, are removed: a body acceleration the gate lets through must not
  /// turn the heading through the covariance's correlations).
  /// \return Ok, Gated (predicted only), NonFinite or BadInterval (state unchanged).
  PoseFilterStatus update_imu(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) return PoseFilterStatus::BadInterval;
    if (!gyro.allFinite() || !accel.allFinite()) return PoseFilterStatus::NonFinite;
    predict(gyro, dt);
    const Eigen::Vector3d gravity = accel - (gyro - bias_).cross(velocity_);
    const double f = gravity.norm();
    if (!(std::fabs(f / settings_.gravity - 1.0) < settings_.accel_gate)) return PoseFilterStatus::Gated;
    const double white = settings_.accel_noise_density * settings_.accel_noise_density / dt;
    const double sigma2 = (white + settings_.accel_dynamic_noise * settings_.accel_dynamic_noise) /
                          (settings_.gravity * settings_.gravity);
    const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * sigma2;
    Eigen::Matrix<double, 3, 9> H = Eigen::Matrix<double, 3, 9>::Zero();
    H.block<3, 3>(0, kAttitude) = gravity_direction_jacobian(q_);
    // the centripetal term was removed with the estimated bias: a bias error db leaves [v]x db / g in f / |f|
    H.block<3, 3>(0, kBias) = skew(velocity_) / settings_.gravity;
    const Eigen::Vector3d h = gravity_direction(q_);
    const Eigen::Matrix3d horizontal = Eigen::Matrix3d::Identity() - h * h.transpose();
    Matrix9d keep = Matrix9d::Zero();
    keep.block<3, 3>(kAttitude, kAttitude) = horizontal;
    keep.block<3, 3>(kBias, kBias) = horizontal;
    correct<3>(H, gravity / f - h, R, keep);
    return PoseFilterStatus::Ok;
  }

  /// \brief One wheel odometry sample (twist_from_wheels / DeadReckoning::odometry()). Its yaw rate (rad/s)
  /// corrects the yaw bias against the gyro's mean z rate since the last call, with sigma yaw_rate_noise +
  /// yaw_rate_speed_gain |(vx, vy)| + yaw_rate_relative_error |omega_w| + slip_yaw_rate_gain s,
  /// s = max(0, slip_rms - slip_noise_floor); its
  /// (vx, vy) is the velocity of the interval just past (the encoders' rates are differences over it): the
  /// position moves by R (v_new - v_old) T to replace the held velocity of the predictions over those T
  /// seconds, and v_new is held for the predictions until the next call, with a noise growing with s.
  /// Before any IMU sample only the velocity is taken.
  /// \return Ok, Gated (the yaw rate beyond yaw_rate_gate: only the velocity taken), or NonFinite (state
  /// unchanged).
  PoseFilterStatus update_wheels(const WheelOdometry& odometry) {
    if (!odometry.twist.allFinite() || !std::isfinite(odometry.slip_rms)) return PoseFilterStatus::NonFinite;
    const Eigen::Vector3d velocity(odometry.twist.x(), odometry.twist.y(), 0.0);
    p_ += rotation() * ((velocity - velocity_) * gyro_time_);
    velocity_ = velocity;
    slip_ = std::fmax(0.0, std::fabs(odometry.slip_rms) - settings_.slip_noise_floor);
    PoseFilterStatus status = PoseFilterStatus::Ok;
    if (gyro_time_ > 0.0) {
      const double sigma = settings_.yaw_rate_noise + settings_.yaw_rate_speed_gain * velocity_.norm() +
                           settings_.yaw_rate_relative_error * std::fabs(odometry.twist.z()) +
                           settings_.slip_yaw_rate_gain * slip_;
      // the mean gyro rate over the interval carries white noise of variance N^2 / T as well
      const double gyro_white = settings_.gyro_noise_density * settings_.gyro_noise_density / gyro_time_;
      Eigen::Matrix<double, 1, 9> H = Eigen::Matrix<double, 1, 9>::Zero();
      H(0, kBias + 2) = -1.0;
      const double y = odometry.twist.z() - (gyro_z_sum_ / gyro_time_ - bias_.z());
      const double r = sigma * sigma + gyro_white;
      if (y * y <= settings_.yaw_rate_gate * settings_.yaw_rate_gate * (P_(kBias + 2, kBias + 2) + r)) {
        correct<1>(H, Eigen::Matrix<double, 1, 1>(y), Eigen::Matrix<double, 1, 1>(r));
      } else {
        status = PoseFilterStatus::Gated;
      }
    }
    gyro_z_sum_ = gyro_time_ = 0.0;
    return status;
  }

  /// m, world: the body reference point.
  const Eigen::Vector3d& position() const { return p_; }
  /// Body -> world.
  const Eigen::Quaterniond& attitude() const { return q_; }
  Eigen::Matrix3d rotation() const { return q_.toRotationMatrix(); }
  /// rad, Z-Y-X Euler angles (roll, pitch, yaw) of the attitude, as AttitudeFilter and the simulator's state.
  Eigen::Vector3d roll_pitch_yaw() const {
    const Eigen::Matrix3d R = rotation();
    return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::fmax(-1.0, std::fmin(1.0, -R(2, 0)))),
            std::atan2(R(1, 0), R(0, 0))};
  }
  /// rad/s, body axes: the gyro bias estimate.
  const Eigen::Vector3d& gyro_bias() const { return bias_; }
  /// The error state's covariance, order (dp m, dtheta rad, db_g rad/s).
  const Matrix9d& covariance() const { return P_; }
  /// The world-plane pose: (x, y) of the position and the yaw.
  PlanarPose planar_pose() const { return {p_.x(), p_.y(), roll_pitch_yaw().z()}; }
  /// m/s, body: the velocity the predictions use (the last odometry's vx, vy; z = 0).
  const Eigen::Vector3d& wheel_velocity() const { return velocity_; }
  const PoseFilterSettings& settings() const { return settings_; }

  /// \brief The measurement function of the accelerometer update: gravity's direction in the body,
  /// h(q) = R(q)^T e_z (what f / |f| reads at rest).
  static Eigen::Vector3d gravity_direction(const Eigen::Quaterniond& q) {
    return q.conjugate() * Eigen::Vector3d::UnitZ();
  }
  /// \brief dh / d(dtheta) at dtheta = 0 for R_true = R Exp(dtheta): (R Exp(dtheta))^T e_z
  /// = (I - [dtheta]x) R^T e_z = h + [h]x dtheta, so H = [h]x.
  static Eigen::Matrix3d gravity_direction_jacobian(const Eigen::Quaterniond& q) { return skew(gravity_direction(q)); }

  /// \brief The exponential map of SO(3) as a unit quaternion: Exp(phi) rotates by |phi| (rad) about
  /// phi / |phi|; the Taylor series of sin(t/2)/t below 1e-8 rad.
  static Eigen::Quaterniond exp_quaternion(const Eigen::Vector3d& phi) {
    const double t = phi.norm();
    const double half_sinc = t < 1e-8 ? 0.5 - t * t / 48.0 : std::sin(0.5 * t) / t;
    return Eigen::Quaterniond(std::cos(0.5 * t), half_sinc * phi.x(), half_sinc * phi.y(), half_sinc * phi.z());
  }

  /// \brief The left Jacobian of SO(3): J_l(phi) = I + (1 - cos t) / t^2 [phi]x + (t - sin t) / t^3 [phi]x^2,
  /// t = |phi|, the integral over s in [0, 1] of Exp(s phi); series below 1e-4 rad.
  static Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& phi) {
    const double t2 = phi.squaredNorm(), t = std::sqrt(t2);
    double a, b;  // (1 - cos t) / t^2, (t - sin t) / t^3
    if (t < 1e-4) {
      a = 0.5 - t2 / 24.0;
      b = 1.0 / 6.0 - t2 / 120.0;
    } else {
      a = (1.0 - std::cos(t)) / t2;
      b = (t - std::sin(t)) / (t2 * t);
    }
    const Eigen::Matrix3d S = skew(phi);
    return Eigen::Matrix3d::Identity() + a * S + b * S * S;
  }

  /// [v]x: the matrix of v x (the cross product).
  static Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return S;
  }

  /// \brief The error-state transition F of one prediction at attitude `q` with bias-free rate `omega`
  /// (rad/s), body velocity `v` (m/s) over `dt` (s), phi = omega dt, d = J_l(phi) v dt:
  ///   dp' = dp - R [d]x dtheta + (R [v]x dt^2 / 2) db_g,  dtheta' = Exp(phi)^T dtheta - J_r(phi) dt db_g,
  ///   db_g' = db_g,  with J_r(phi) = J_l(phi)^T (the db_g term of dp' is J_l's first order).
  static Matrix9d transition(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega, const Eigen::Vector3d& v,
                             double dt) {
    const Eigen::Vector3d phi = omega * dt;
    const Eigen::Matrix3d J = left_jacobian(phi), R = q.toRotationMatrix();
    Matrix9d F = Matrix9d::Identity();
    F.block<3, 3>(kPosition, kAttitude) = -R * skew(J * v * dt);
    F.block<3, 3>(kPosition, kBias) = 0.5 * dt * dt * R * skew(v);
    F.block<3, 3>(kAttitude, kAttitude) = exp_quaternion(phi).toRotationMatrix().transpose();
    F.block<3, 3>(kAttitude, kBias) = -dt * J.transpose();
    return F;
  }

  /// \brief A unit quaternion of Z-Y-X Euler angles (rad): R = Rz(yaw) Ry(pitch) Rx(roll).
  static Eigen::Quaterniond quaternion_from_rpy(double roll, double pitch, double yaw) {
    return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  }

 private:
  // the nominal propagation and P <- F P F^T + Q (docs/estimation.md, "Prediction")
  void predict(const Eigen::Vector3d& gyro, double dt) {
    const Eigen::Vector3d omega = gyro - bias_;
    const Matrix9d F = transition(q_, omega, velocity_, dt);
    const Eigen::Matrix3d R = q_.toRotationMatrix();
    p_ += R * (left_jacobian(omega * dt) * velocity_ * dt);
    q_ = (q_ * exp_quaternion(omega * dt)).normalized();
    gyro_z_sum_ += gyro.z() * dt;
    gyro_time_ += dt;
    const double qv = settings_.velocity_noise_density + settings_.slip_velocity_gain * slip_;
    const double qz = settings_.vertical_velocity_noise_density + settings_.slip_velocity_gain * slip_;
    const Eigen::Vector3d body_velocity_var(qv * qv, qv * qv, qz * qz);
    P_ = F * P_ * F.transpose();
    P_.block<3, 3>(kPosition, kPosition) += R * body_velocity_var.asDiagonal() * R.transpose() * dt;
    P_.block<3, 3>(kAttitude, kAttitude).diagonal().array() +=
        settings_.gyro_noise_density * settings_.gyro_noise_density * dt;
    P_.block<3, 3>(kBias, kBias).diagonal().array() +=
        settings_.gyro_bias_random_walk * settings_.gyro_bias_random_walk * dt;
    symmetrise();
  }

  // the Kalman update with innovation y = z - h(x) and the gain restricted to `keep` K (all of it by
  // default), then the error injected into the nominal state and the covariance moved to the new tangent
  // space (docs/estimation.md, "Updates"); the Joseph form gives P for any gain, the optimal one or not
  template <int M>
  void correct(const Eigen::Matrix<double, M, 9>& H, const Eigen::Matrix<double, M, 1>& y,
               const Eigen::Matrix<double, M, M>& R, const Matrix9d& keep = Matrix9d::Identity()) {
    const Eigen::Matrix<double, 9, M> PHt = P_ * H.transpose();
    const Eigen::Matrix<double, M, M> S = H * PHt + R;
    const Eigen::Matrix<double, 9, M> K = keep * (PHt * S.inverse());
    const Vector9d dx = K * y;
    const Matrix9d IKH = Matrix9d::Identity() - K * H;
    P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
    p_ += dx.segment<3>(kPosition);
    const Eigen::Vector3d dtheta = dx.segment<3>(kAttitude);
    q_ = (q_ * exp_quaternion(dtheta)).normalized();
    bias_ += dx.segment<3>(kBias);
    // reset Jacobian G = diag(I, I - [dtheta / 2]x, I): the covariance of the error about the new nominal
    Matrix9d G = Matrix9d::Identity();
    G.block<3, 3>(kAttitude, kAttitude) -= 0.5 * skew(dtheta);
    P_ = G * P_ * G.transpose();
    symmetrise();
  }

  // P <- (P + P^T) / 2 through a copy (assigning an expression of P^T to P would alias)
  void symmetrise() {
    const Matrix9d transposed = P_.transpose();
    P_ = 0.5 * (P_ + transposed);
  }

  const PoseFilterSettings settings_;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Matrix9d P_ = Matrix9d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();  // m/s, body: the last odometry's (vx, vy, 0)
  double slip_ = 0.0;                                   // m/s, the last odometry's slip_rms beyond the floor
  double gyro_z_sum_ = 0.0, gyro_time_ = 0.0;           // rad, s: the gyro's z integral since the last odometry
};

}  // namespace mobmanip
