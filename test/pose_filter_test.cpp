// The error-state pose filter (pose_filter.hpp) against analytic motions (a line, a circle, a slope), a
// known gyro bias, a tilt at rest, finite differences of its Jacobians, a hand-computed Kalman gain, and the
// statistics of its error on noisy data drawn from the filter's own model (the normalised estimation
// error squared).

#include "mobmanip/pose_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "mobmanip/rotation.hpp"

namespace mobmanip {
namespace {

using Vector9d = PoseFilter::Vector9d;
using Matrix9d = PoseFilter::Matrix9d;

const RockerBogieModel kModel{RockerBogieGeometry{}};
constexpr double kG = 9.81;

// the forward model's odometry of a rigid motion with body twist (vx, vy, omega): wheels from the inverse
// model (eqs. 7, 8), back through twist_from_wheels
WheelOdometry odometry_of(double vx, double vy, double omega) {
  const WheelCommand c = wheel_commands_from_twist(kModel, Eigen::Vector3d(vx, vy, omega));
  EXPECT_TRUE(c.ok());
  return twist_from_wheels(kModel, c.steering, c.rate);
}

// what an ideal accelerometer reads at rest (or at a constant velocity): R^T (0, 0, g)
Eigen::Vector3d at_rest(const Eigen::Matrix3d& R) {
  return R.transpose() * Eigen::Vector3d(0.0, 0.0, kG);
}

// an odometry result given directly (any twist, any slip residual), as twist_from_wheels returns it
WheelOdometry odometry_with(double vx, double vy, double omega, double slip_rms = 0.0) {
  WheelOdometry odo;
  odo.twist = Eigen::Vector3d(vx, vy, omega);
  odo.slip_rms = slip_rms;
  return odo;
}

// Drives n IMU samples of dt from the filter's attitude: the truth turns at the body rate `omega` (rad/s)
// with the body velocity v of `odo`, the gyro reads omega + bias, the accelerometer the specific force of
// that motion, R^T g e_z + omega x v, the wheels report `odo` every `per_wheel` samples. Returns the true
// attitude at the end.
Eigen::Quaterniond drive(PoseFilter& f, const WheelOdometry& odo, const Eigen::Vector3d& omega, int n, double dt,
                         const Eigen::Vector3d& bias = Eigen::Vector3d::Zero(), int per_wheel = 2) {
  Eigen::Quaterniond truth = f.attitude();
  for (int k = 0; k < n; ++k) {
    if (k % per_wheel == 0) {
      EXPECT_EQ(f.update_wheels(odo), PoseFilterStatus::Ok);
    }
    truth = (truth * PoseFilter::exp_quaternion(omega * dt)).normalized();
    const Eigen::Vector3d v(odo.twist.x(), odo.twist.y(), 0.0);
    EXPECT_EQ(f.update_imu(omega + bias, at_rest(truth.toRotationMatrix()) + omega.cross(v), dt), PoseFilterStatus::Ok);
  }
  return truth;
}

// Straight driving on level ground at heading 0.5: the position is v t along the heading, exactly; nothing
// else moves.
TEST(PoseFilter, StraightDrivingIsALine) {
  PoseFilter f;
  f.reset({0.0, 0.0, 0.5});
  drive(f, odometry_of(0.5, 0.0, 0.0), Eigen::Vector3d::Zero(), 1000, 0.01);
  EXPECT_NEAR(f.position().x(), 5.0 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(f.position().y(), 5.0 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(f.position().z(), 0.0, 1e-12);
  EXPECT_NEAR(f.planar_pose().heading, 0.5, 1e-12);
  EXPECT_NEAR(f.gyro_bias().norm(), 0.0, 1e-15);
}

// A constant twist (vx, omega) from the origin: the circle of radius vx / omega about (0, R), at any IMU
// interval (the prediction integrates the constant body twist exactly). The wheels' yaw rate agrees with the
// gyro, so the bias stays 0.
TEST(PoseFilter, AConstantRateTurnIsTheAnalyticArc) {
  const double vx = 0.3, omega = 0.25, radius = vx / omega;
  for (const double dt : {0.005, 0.05, 0.25}) {
    PoseFilter f;
    const int n = static_cast<int>(std::lround(20.0 / dt));
    drive(f, odometry_of(vx, 0.0, omega), Eigen::Vector3d(0.0, 0.0, omega), n, dt);
    const double a = omega * n * dt;
    EXPECT_NEAR(f.position().x(), radius * std::sin(a), 1e-9) << dt;
    EXPECT_NEAR(f.position().y(), radius * (1.0 - std::cos(a)), 1e-9) << dt;
    EXPECT_NEAR(f.planar_pose().heading, wrap_angle(a), 1e-9) << dt;
    EXPECT_NEAR(f.gyro_bias().norm(), 0.0, 1e-12) << dt;
  }
}

// Up a 0.2 rad slope (pitch -0.2, nose up) at 0.3 m/s for 10 s: 3 m along the slope, i.e. 3 cos 0.2
// forward and 3 sin 0.2 up, where the planar dead reckoning counts 3 m forward.
TEST(PoseFilter, DrivingUpASlopeClimbs) {
  PoseFilter f;
  f.reset({}, 0.0, 0.0, -0.2);
  drive(f, odometry_of(0.3, 0.0, 0.0), Eigen::Vector3d::Zero(), 2000, 0.005);
  EXPECT_NEAR(f.position().x(), 3.0 * std::cos(0.2), 1e-9);
  EXPECT_NEAR(f.position().y(), 0.0, 1e-12);
  EXPECT_NEAR(f.position().z(), 3.0 * std::sin(0.2), 1e-9);
  EXPECT_NEAR(f.roll_pitch_yaw().y(), -0.2, 1e-12);
}

// A constant gyro bias with exact wheels and accelerometer: 10 s at rest, then 110 s of driving in turns.
// The z bias is measured by the wheels' yaw rate; x and y by the tilt the bias would build up against the
// accelerometer. Each axis is within 2e-5 rad/s (0.5 % to 1 % of the bias) after 120 s; the heading,
// which the raw bias would turn by 0.48 rad over the run, is off by less than 0.01 rad.
TEST(PoseFilter, AConstantGyroBiasIsEstimatedAndRemoved) {
  const Eigen::Vector3d bias(0.003, -0.002, 0.004);
  PoseFilter f;
  const double dt = 0.005;
  drive(f, odometry_of(0.0, 0.0, 0.0), Eigen::Vector3d::Zero(), 2000, dt, bias);
  const double omega = 0.1;
  drive(f, odometry_of(0.3, 0.0, omega), Eigen::Vector3d(0.0, 0.0, omega), 22000, dt, bias);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.gyro_bias()(i), bias(i), 2e-5) << i;
  EXPECT_NEAR(wrap_angle(f.planar_pose().heading - omega * 110.0), 0.0, 0.01);
  EXPECT_GT(bias.z() * 120.0, 0.4);  // what the uncorrected bias would have turned
  // the filter's own sigma of the z bias is what bounds it: the estimate lies within 3 sigma
  EXPECT_LT(std::fabs(f.gyro_bias().z() - bias.z()), 3.0 * std::sqrt(f.covariance()(8, 8)) + 1e-9);
}

// At rest on a tilt (roll 0.2, pitch -0.15, yaw 0.7), started level with a 0.5 rad attitude sigma: roll
// and pitch converge to the tilt (the accelerometer reads R^T g e_z exactly); yaw is not observed by it.
// The first updates, far from linear, leave a small bias estimate (1e-6 rad/s after 10 s) that holds the
// tilt a few microradians off; both fade as the bias gain falls.
TEST(PoseFilter, ATiltedRoverAtRestReadsRollAndPitch) {
  PoseFilterSettings s;
  s.initial_attitude_sigma = 0.5;
  PoseFilter f(s);
  f.reset({0.0, 0.0, 0.7});
  const Eigen::Matrix3d R = PoseFilter::quaternion_from_rpy(0.2, -0.15, 0.7).toRotationMatrix();
  ASSERT_EQ(f.update_wheels(odometry_of(0.0, 0.0, 0.0)), PoseFilterStatus::Ok);
  auto rest = [&](int n) {
    for (int k = 0; k < n; ++k)
      ASSERT_EQ(f.update_imu(Eigen::Vector3d::Zero(), at_rest(R), 0.005), PoseFilterStatus::Ok);
  };
  rest(2000);  // 10 s
  EXPECT_NEAR(f.roll_pitch_yaw().x(), 0.2, 5e-6);
  EXPECT_NEAR(f.roll_pitch_yaw().y(), -0.15, 5e-6);
  rest(10000);  // 60 s: the residual shrinks as the gain on the bias does (about 1 / t)
  const Eigen::Vector3d rpy = f.roll_pitch_yaw();
  EXPECT_NEAR(rpy.x(), 0.2, 5e-7);
  EXPECT_NEAR(rpy.y(), -0.15, 5e-7);
  EXPECT_NEAR(rpy.z(), 0.7, 0.05);  // moved only through the linearisation of the first updates
  EXPECT_NEAR((PoseFilter::gravity_direction(f.attitude()) - at_rest(R) / kG).norm(), 0.0, 5e-7);
  EXPECT_LT(f.gyro_bias().norm(), 1e-7);
}

// The accelerometer's measurement Jacobian H = [h]x against central differences of h(q Exp(d)).
TEST(PoseFilter, TheGravityJacobianIsTheFiniteDifference) {
  for (const auto& rpy :
       {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.3, -0.4, 1.2), Eigen::Vector3d(-1.0, 1.1, -2.5)}) {
    const Eigen::Quaterniond q = PoseFilter::quaternion_from_rpy(rpy.x(), rpy.y(), rpy.z());
    const Eigen::Matrix3d H = PoseFilter::gravity_direction_jacobian(q);
    const double e = 1e-6;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d d = e * Eigen::Vector3d::Unit(i);
      const Eigen::Vector3d column = (PoseFilter::gravity_direction(q * PoseFilter::exp_quaternion(d)) -
                                      PoseFilter::gravity_direction(q * PoseFilter::exp_quaternion(-d))) /
                                     (2.0 * e);
      EXPECT_NEAR((column - H.col(i)).norm(), 0.0, 1e-9) << rpy.transpose() << " column " << i;
    }
  }
}

// The error (dp, dtheta, db) of `b` relative to `a`: p_b - p_a, Log(R_a^T R_b), b_b - b_a.
Vector9d error_between(const PoseFilter& a, const PoseFilter& b) {
  Vector9d e;
  e << b.position() - a.position(), rotation_log(a.rotation().transpose() * b.rotation()),
      b.gyro_bias() - a.gyro_bias();
  return e;
}

// One prediction's transition F against differences of the nominal propagation: a filter started from the
// state perturbed by +-d along each error axis, both predicted over dt (accelerometer gated out), differ by
// F (2 d) to second order. The db block of dp' is J_l's first order, off by |phi| |v| dt^2 / 3 at most.
TEST(PoseFilter, TheTransitionIsTheFiniteDifferenceOfThePrediction) {
  const Eigen::Quaterniond q = PoseFilter::quaternion_from_rpy(0.2, -0.3, 0.8);
  const Eigen::Vector3d p(1.0, -2.0, 0.5), b(0.01, -0.02, 0.015), gyro(0.3, -0.2, 0.5);
  const WheelOdometry odo = odometry_with(0.4, 0.1, 0.0);
  const double dt = 0.02, e = 1e-6;
  const Matrix9d F = PoseFilter::transition(q, gyro - b, Eigen::Vector3d(0.4, 0.1, 0.0), dt);
  auto predicted = [&](const Vector9d& d) {
    PoseFilter f;
    f.reset(p + d.segment<3>(0), q * PoseFilter::exp_quaternion(d.segment<3>(3)), b + d.segment<3>(6),
            Matrix9d::Identity());
    EXPECT_EQ(f.update_wheels(odo), PoseFilterStatus::Ok);
    EXPECT_EQ(f.update_imu(gyro, Eigen::Vector3d::Zero(), dt), PoseFilterStatus::Gated);
    return f;
  };
  const PoseFilter nominal = predicted(Vector9d::Zero());
  for (int i = 0; i < 9; ++i) {
    const Vector9d d = e * Vector9d::Unit(i);
    const Vector9d column = (error_between(nominal, predicted(d)) - error_between(nominal, predicted(-d))) / (2.0 * e);
    // the db columns: J_l's second-order term, (1/6) phi x (phi x v), differentiated: |phi| |v| dt^2 / 3
    const double neglected = i < 6 ? 0.0 : (gyro - b).norm() * dt * 0.4123 * dt * dt / 3.0;
    EXPECT_NEAR((column - F.col(i)).norm(), 0.0, 1e-7 + neglected) << "column " << i << ": " << column.transpose();
  }
}

// The wheels' yaw-rate update is a scalar Kalman update on b_z: a yaw rate off by y moves the bias by
// -k y with k = P_bz / (P_bz + sigma^2 + N^2 / T), sigma = yaw_rate_noise + yaw_rate_speed_gain |v| +
// yaw_rate_relative_error |omega_w| + slip_yaw_rate_gain max(0, slip_rms - slip_noise_floor). A claimed
// 0.05 rad/s has sigma 0.005 + 0.025 at rest; slipping wheels (slip_rms 0.1 m/s) count (0.93 / 0.03)^2 ~ 960
// times less, wheels at 0.3 m/s (0.33 / 0.03)^2 ~ 120 times less; slip_rms within the floor (encoder
// noise) changes nothing.
TEST(PoseFilter, TheWheelYawRateIsAScalarUpdateWeightedBySpeedAndSlip) {
  for (const auto& [speed, slip] :
       {std::pair{0.0, 0.0}, std::pair{0.0, 0.1}, std::pair{0.3, 0.0}, std::pair{0.0, 0.008}}) {
    PoseFilterSettings s;
    PoseFilter f(s);
    f.reset();
    ASSERT_EQ(f.update_wheels(odometry_with(speed, 0.0, 0.0)), PoseFilterStatus::Ok);
    const double dt = 0.01;
    ASSERT_EQ(f.update_imu(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), dt), PoseFilterStatus::Gated);
    const double p_bz = f.covariance()(8, 8);
    // the wheels claim a turn the gyro did not see
    ASSERT_EQ(f.update_wheels(odometry_with(speed, 0.0, 0.05, slip)), PoseFilterStatus::Ok);
    const double sigma = s.yaw_rate_noise + s.yaw_rate_speed_gain * speed + s.yaw_rate_relative_error * 0.05 +
                         s.slip_yaw_rate_gain * std::fmax(0.0, slip - 0.01);
    const double k = p_bz / (p_bz + sigma * sigma + s.gyro_noise_density * s.gyro_noise_density / dt);
    EXPECT_NEAR(f.gyro_bias().z(), -k * 0.05, 1e-15) << speed << " " << slip;
    EXPECT_NEAR(f.covariance()(8, 8), (1.0 - k) * p_bz, 1e-18) << speed << " " << slip;
  }
}

// The wheels' yaw rate is gated at yaw_rate_gate sigmas of its innovation, S = P_bz + sigma^2 + N^2 / T: the
// wheels at rest report 0 while the gyro reads the body swaying at a rate w; at 3.9 sigma the rate is used,
// at 4.1 it is dropped (Gated) and the bias and its covariance are kept, bit for bit.
TEST(PoseFilter, AYawRateFarFromTheGyroIsGated) {
  for (const double sigmas : {3.9, 4.1}) {
    PoseFilterSettings s;
    PoseFilter f(s);
    f.reset();
    ASSERT_EQ(f.update_wheels(odometry_of(0.0, 0.0, 0.0)), PoseFilterStatus::Ok);
    const double dt = 0.01;
    const double S = f.covariance()(8, 8) + s.gyro_bias_random_walk * s.gyro_bias_random_walk * dt +
                     s.yaw_rate_noise * s.yaw_rate_noise + s.gyro_noise_density * s.gyro_noise_density / dt;
    const double w = sigmas * std::sqrt(S);
    ASSERT_EQ(f.update_imu(Eigen::Vector3d(0.0, 0.0, w), Eigen::Vector3d::Zero(), dt), PoseFilterStatus::Gated);
    const PoseFilter before = f;
    const PoseFilterStatus status = f.update_wheels(odometry_of(0.0, 0.0, 0.0));
    if (sigmas < 4.0) {
      EXPECT_EQ(status, PoseFilterStatus::Ok);
      // the scalar update: the bias moves by k w, k = P_bz / S
      EXPECT_NEAR(f.gyro_bias().z(),
                  (S - s.yaw_rate_noise * s.yaw_rate_noise - s.gyro_noise_density * s.gyro_noise_density / dt) / S * w,
                  1e-15);
    } else {
      EXPECT_EQ(status, PoseFilterStatus::Gated);
      EXPECT_EQ(f.gyro_bias(), before.gyro_bias());
      EXPECT_EQ(f.covariance(), before.covariance());
    }
  }
}

// The odometry's velocity is that of the interval just past: from rest, two IMU samples of 0.01 s, then the
// wheels report 0.4 m/s, and the position is 0.4 m/s * 0.02 s along the heading (0.5 rad), as the truth
// moved; the following interval adds the same again.
TEST(PoseFilter, TheOdometryVelocityCountsForTheIntervalItWasMeasuredOver) {
  PoseFilter f;
  f.reset({0.0, 0.0, 0.5});
  ASSERT_EQ(f.update_wheels(odometry_of(0.0, 0.0, 0.0)), PoseFilterStatus::Ok);
  const Eigen::Vector3d g = at_rest(f.rotation());
  for (int interval = 1; interval <= 2; ++interval) {
    for (int i = 0; i < 2; ++i) ASSERT_EQ(f.update_imu(Eigen::Vector3d::Zero(), g, 0.01), PoseFilterStatus::Ok);
    ASSERT_EQ(f.update_wheels(odometry_of(0.4, 0.0, 0.0)), PoseFilterStatus::Ok);
    EXPECT_NEAR(f.position().x(), interval * 0.008 * std::cos(0.5), 1e-15) << interval;
    EXPECT_NEAR(f.position().y(), interval * 0.008 * std::sin(0.5), 1e-15) << interval;
  }
}

// A long run (1 h at 100 Hz) of random motion, slip and accelerometer readings, some gated: the covariance
// stays exactly symmetric and positive definite (its Cholesky factorisation succeeds, its least eigenvalue
// is positive).
TEST(PoseFilter, TheCovarianceStaysSymmetricPositiveDefinite) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PoseFilter f;
  f.reset();
  for (int k = 0; k < 360000; ++k) {
    const WheelOdometry odo = odometry_with(0.3 * u(rng), 0.05 * u(rng), 0.3 * u(rng), std::fabs(0.05 * u(rng)));
    const PoseFilterStatus wheels = f.update_wheels(odo);
    ASSERT_TRUE(wheels == PoseFilterStatus::Ok || wheels == PoseFilterStatus::Gated);
    const Eigen::Vector3d gyro(0.2 * u(rng), 0.2 * u(rng), 0.3 * u(rng));
    const Eigen::Vector3d accel = at_rest(f.rotation()) + Eigen::Vector3d(u(rng), u(rng), 1.5 * u(rng));
    const PoseFilterStatus st = f.update_imu(gyro, accel, 0.01);
    ASSERT_TRUE(st == PoseFilterStatus::Ok || st == PoseFilterStatus::Gated);
    if (k % 1000 != 999) continue;
    const Matrix9d& P = f.covariance();
    ASSERT_TRUE(P.isApprox(P.transpose(), 0.0) && (P - P.transpose()).cwiseAbs().maxCoeff() == 0.0) << k;
    ASSERT_EQ(Eigen::LLT<Matrix9d>(P).info(), Eigen::Success) << k;
    ASSERT_GT(Eigen::SelfAdjointEigenSolver<Matrix9d>(P).eigenvalues().minCoeff(), 0.0) << k;
  }
}

// The chi-square quantile of n degrees of freedom at the standard normal quantile z (Wilson-Hilferty).
double chi_square_quantile(double n, double z) {
  const double a = 2.0 / (9.0 * n);
  return n * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

// Noisy data drawn from the filter's own model: a truth that turns at a varying body rate and drives at
// 0.3 m/s along its tilted x axis (with a white vertical velocity), a gyro with a random-walk bias and white
// noise, an accelerometer reading R^T g e_z + omega x v plus white noise (no other acceleration: the dynamic
// noise set to 0), wheels with white velocity and yaw-rate noise (no systematic terms), each at the settings' levels;
// the start drawn from the initial covariance. The normalised estimation error squared e^T P^-1 e, averaged over 100
// runs, lies at each of 6 checked times within the two-sided 99 % interval of chi-square(900) / 100, [7.94, 10.13]
// around the state dimension 9 (the runs are independent; the times are not, so this is 6 looks at one sample).
TEST(PoseFilter, TheEstimationErrorIsConsistentWithTheCovariance) {
  PoseFilterSettings s;
  s.accel_dynamic_noise = 0.0;
  // the speed and relative terms of the wheels' yaw-rate sigma stand for systematic errors, which this
  // model has none of: its yaw rate noise is white at yaw_rate_noise
  s.yaw_rate_speed_gain = s.yaw_rate_relative_error = 0.0;
  s.yaw_rate_gate = std::numeric_limits<double>::infinity();  // nor outliers: a gate would cut its tails
  s.gyro_bias_random_walk = 1e-4;  // a fast walk, so that the bias error matters within the run
  const int runs = 100, per_wheel = 2, samples = 6000, check_every = 1000;
  const double dt = 0.01;
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto gauss3 = [&](double sigma) -> Eigen::Vector3d {
    Eigen::Vector3d g;
    for (int i = 0; i < 3; ++i) g(i) = sigma * n01(rng);  // in order (a constructor's arguments are not)
    return g;
  };
  std::array<double, samples / check_every> nees{};
  for (int run = 0; run < runs; ++run) {
    Eigen::Quaterniond q = PoseFilter::quaternion_from_rpy(0.1, -0.05, 0.3);
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), b = gauss3(s.initial_bias_sigma);
    PoseFilter f(s);
    f.reset(p + gauss3(s.initial_position_sigma), q * PoseFilter::exp_quaternion(gauss3(s.initial_attitude_sigma)),
            Eigen::Vector3d::Zero(), PoseFilter::initial_covariance(s));
    const double T = per_wheel * dt;
    const Eigen::Vector3d density(s.velocity_noise_density, s.velocity_noise_density,
                                  s.vertical_velocity_noise_density);
    Eigen::Vector3d v = Eigen::Vector3d::Zero();  // m/s, body: the true velocity of the current interval
    double turned = 0.0;                          // rad, the true z rotation of the last interval
    for (int k = 0; k < samples; ++k) {
      if (k % per_wheel == 0) {
        // the wheels report (0.3, 0), and the truth moves over the interval to come at that plus a white
        // noise of the settings' density; the yaw rate is the last interval's true mean z rate plus its noise
        WheelOdometry odo;
        odo.twist = Eigen::Vector3d(0.3, 0.0, turned / T + s.yaw_rate_noise * n01(rng));
        ASSERT_EQ(f.update_wheels(odo), PoseFilterStatus::Ok);
        v = Eigen::Vector3d(0.3, 0.0, 0.0) + density.cwiseProduct(gauss3(1.0)) / std::sqrt(T);
        turned = 0.0;
      }
      const double t = k * dt;
      const Eigen::Vector3d omega(0.05 * std::sin(0.3 * t), 0.04 * std::cos(0.2 * t), 0.2 * std::sin(0.1 * t));
      const Eigen::Vector3d gyro = omega + b + gauss3(s.gyro_noise_density / std::sqrt(dt));
      p += q.toRotationMatrix() * (PoseFilter::left_jacobian(omega * dt) * v * dt);
      q = (q * PoseFilter::exp_quaternion(omega * dt)).normalized();
      b += gauss3(s.gyro_bias_random_walk * std::sqrt(dt));
      turned += omega.z() * dt;
      const Eigen::Vector3d accel = at_rest(q.toRotationMatrix()) + omega.cross(Eigen::Vector3d(0.3, 0.0, 0.0)) +
                                    gauss3(s.accel_noise_density / std::sqrt(dt));
      ASSERT_EQ(f.update_imu(gyro, accel, dt), PoseFilterStatus::Ok);
      if ((k + 1) % check_every != 0) continue;
      Vector9d e;
      e << p - f.position(), rotation_log(f.rotation().transpose() * q.toRotationMatrix()), b - f.gyro_bias();
      nees[(k + 1) / check_every - 1] += e.dot(f.covariance().ldlt().solve(e)) / runs;
    }
  }
  const double lo = chi_square_quantile(9.0 * runs, -2.576) / runs, hi = chi_square_quantile(9.0 * runs, 2.576) / runs;
  EXPECT_NEAR(lo, 7.94, 0.01);  // Wilson-Hilferty: within 1e-3 of the exact quantiles at 900 dof
  EXPECT_NEAR(hi, 10.13, 0.01);
  for (std::size_t i = 0; i < nees.size(); ++i) {
    EXPECT_GT(nees[i], lo) << "at " << (i + 1) * check_every * dt << " s";
    EXPECT_LT(nees[i], hi) << "at " << (i + 1) * check_every * dt << " s";
  }
}

// NaN or infinite input, or a bad interval: a status, and the state is kept bit for bit.
TEST(PoseFilter, NonFiniteInputIsRejectedAndTheStateKept) {
  PoseFilter f;
  f.reset({1.0, 2.0, 0.3});
  drive(f, odometry_of(0.2, 0.0, 0.1), Eigen::Vector3d(0.0, 0.0, 0.1), 50, 0.01);
  const Eigen::Vector3d p = f.position(), b = f.gyro_bias();
  const Eigen::Quaterniond q = f.attitude();
  const Matrix9d P = f.covariance();
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d g(0.0, 0.0, kG);
  EXPECT_EQ(f.update_imu(Eigen::Vector3d(nan, 0.0, 0.0), g, 0.01), PoseFilterStatus::NonFinite);
  EXPECT_EQ(f.update_imu(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, inf, kG), 0.01), PoseFilterStatus::NonFinite);
  EXPECT_EQ(f.update_imu(Eigen::Vector3d::Zero(), g, nan), PoseFilterStatus::BadInterval);
  EXPECT_EQ(f.update_imu(Eigen::Vector3d::Zero(), g, 0.0), PoseFilterStatus::BadInterval);
  EXPECT_EQ(f.update_imu(Eigen::Vector3d::Zero(), g, -0.01), PoseFilterStatus::BadInterval);
  WheelOdometry bad = odometry_of(0.2, 0.0, 0.1);
  bad.twist.z() = nan;
  EXPECT_EQ(f.update_wheels(bad), PoseFilterStatus::NonFinite);
  bad = odometry_of(0.2, 0.0, 0.1);
  bad.slip_rms = inf;
  EXPECT_EQ(f.update_wheels(bad), PoseFilterStatus::NonFinite);
  EXPECT_EQ(f.position(), p);
  EXPECT_EQ(f.attitude().coeffs(), q.coeffs());
  EXPECT_EQ(f.gyro_bias(), b);
  EXPECT_EQ(f.covariance(), P);
  EXPECT_EQ(f.wheel_velocity(), Eigen::Vector3d(odometry_of(0.2, 0.0, 0.1).twist.x(), 0.0, 0.0));
}

}  // namespace
}  // namespace mobmanip
