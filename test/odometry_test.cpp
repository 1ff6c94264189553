// Dead reckoning and the attitude filter (odometry.hpp) against analytic motions: a constant twist is a
// circle, a rigid motion leaves no slip, a filter at rest finds the true tilt.

#include "mobmanip/odometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace mobmanip {
namespace {

const RockerBogieModel kModel{RockerBogieGeometry{}};

// the wheels of a rigid motion with body twist (vx, vy, omega): the inverse model (eqs. 7, 8)
WheelCommand wheels_of(double vx, double vy, double omega) {
  const WheelCommand c = wheel_commands_from_twist(kModel, Eigen::Vector3d(vx, vy, omega));
  EXPECT_TRUE(c.ok());
  return c;
}

// A constant twist (vx, omega) from the origin drives the circle of radius R = vx / omega about (0, R):
// x = R sin(omega t), y = R (1 - cos(omega t)), heading omega t, at any step length (the arc is exact).
TEST(DeadReckoning, AConstantTwistDrivesTheAnalyticCircle) {
  const double vx = 0.3, omega = 0.25, radius = vx / omega;
  const WheelCommand c = wheels_of(vx, 0.0, omega);
  for (const double dt : {0.001, 0.05, 0.5}) {
    DeadReckoning dr(kModel);
    const int n = static_cast<int>(std::lround(20.0 / dt));
    for (int k = 0; k < n; ++k) dr.update(c.steering, c.rate, dt);
    const double t = n * dt, a = omega * t;
    EXPECT_NEAR(dr.pose().x, radius * std::sin(a), 1e-9) << dt;
    EXPECT_NEAR(dr.pose().y, radius * (1.0 - std::cos(a)), 1e-9) << dt;
    EXPECT_NEAR(dr.pose().heading, a, 1e-12) << dt;
    EXPECT_NEAR(dr.distance(), vx * t, 1e-9) << dt;
    EXPECT_FALSE(dr.slipping());
  }
}

// A right turn started at a pose: the circle whose centre lies at the pose plus R(theta0) (-vy, vx) / omega
// (vy = 0: the fixed middle wheels cannot crab).
TEST(DeadReckoning, ATurnFromAPoseIsItsCircle) {
  const double vx = 0.4, vy = 0.0, omega = -0.25, dt = 0.02;
  const WheelCommand c = wheels_of(vx, vy, omega);
  DeadReckoning dr(kModel);
  const PlanarPose start{1.0, -2.0, 0.7};
  dr.reset(start);
  for (int k = 0; k < 300; ++k) dr.update(c.steering, c.rate, dt);
  const double t = 300 * dt;
  const Eigen::Vector2d centre =
      Eigen::Vector2d(start.x, start.y) + Eigen::Rotation2Dd(start.heading) * Eigen::Vector2d(-vy, vx) / omega;
  const Eigen::Vector2d from_centre = Eigen::Rotation2Dd(omega * t) * (Eigen::Vector2d(start.x, start.y) - centre);
  EXPECT_NEAR(dr.pose().x, centre.x() + from_centre.x(), 1e-9);
  EXPECT_NEAR(dr.pose().y, centre.y() + from_centre.y(), 1e-9);
  EXPECT_NEAR(dr.pose().heading, start.heading + omega * t, 1e-12);
}

// Straight driving: no turn, the series branch of the arc; x = v t exactly.
TEST(DeadReckoning, StraightDrivingIsALine) {
  const WheelCommand c = wheels_of(0.5, 0.0, 0.0);
  DeadReckoning dr(kModel);
  dr.reset({0.0, 0.0, 0.5});
  for (int k = 0; k < 1000; ++k) dr.update(c.steering, c.rate, 0.01);
  EXPECT_NEAR(dr.pose().x, 5.0 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(dr.pose().y, 5.0 * std::sin(0.5), 1e-12);
  EXPECT_EQ(dr.pose().heading, 0.5);
}

// A heading from elsewhere (a gyro) replaces the wheels' yaw rate: wheels that claim straight driving
// with a gyro turning at omega give the same circle as the turning wheels.
TEST(DeadReckoning, AnExternalTurnSetsTheHeading) {
  const double vx = 0.3, omega = 0.25, dt = 0.01;
  const WheelCommand straight = wheels_of(vx, 0.0, 0.0);
  DeadReckoning dr(kModel);
  for (int k = 0; k < 1000; ++k) dr.update_with_turn(straight.steering, straight.rate, omega * dt, dt);
  const double a = omega * 10.0, radius = vx / omega;
  EXPECT_NEAR(dr.pose().x, radius * std::sin(a), 1e-9);
  EXPECT_NEAR(dr.pose().y, radius * (1.0 - std::cos(a)), 1e-9);
  EXPECT_NEAR(dr.pose().heading, a, 1e-12);
}

// The slip residual: zero for a rigid motion, linear in the rate error injected on one wheel (the
// least-squares residual of a linear model), and the flag trips above the threshold.
TEST(DeadReckoning, TheSlipResidualIsZeroForARigidMotionAndGrowsWithSlip) {
  const WheelCommand c = wheels_of(0.3, 0.0, 0.2);
  DeadReckoning dr(kModel, 0.02);
  EXPECT_LT(dr.update(c.steering, c.rate, 0.01).slip_rms, 1e-12);
  EXPECT_FALSE(dr.slipping());
  double previous = 0.0, first = 0.0;
  for (int k = 1; k <= 5; ++k) {
    std::array<double, kWheelCount> slipping = c.rate;
    slipping[2] += 0.2 * k;  // the rear left wheel spins 0.2 k rad/s faster than the body moves it
    const double rms = dr.update(c.steering, slipping, 0.01).slip_rms;
    if (k == 1) first = rms;
    EXPECT_GT(rms, previous);
    EXPECT_NEAR(rms, k * first, 1e-12);
    previous = rms;
  }
  // one wheel of six off by e = r delta (the others agree): the residual is e sqrt((1 - h) / 6), h in (0, 1)
  // the leverage of that wheel; here 0.1 m * 0.2 rad/s = 0.02 m/s
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 0.02 / std::sqrt(6.0));
  std::array<double, kWheelCount> big = c.rate;
  big[2] += 2.0;
  dr.update(c.steering, big, 0.01);
  EXPECT_TRUE(dr.slipping());
}

Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// At rest on a tilt, from level: roll and pitch converge to the true tilt, the error shrinking by
// (1 - k)^n, k = dt / (tau + dt): e^-1 after one time constant.
TEST(AttitudeFilter, AtRestConvergesToTheTrueTilt) {
  const double roll = 0.12, pitch = -0.2, dt = 0.01;
  const Eigen::Vector3d f = rpy_rotation(roll, pitch, 0.9).transpose() * Eigen::Vector3d(0.0, 0.0, 9.81);
  AttitudeFilterConfig config;
  config.time_constant = 0.5;
  AttitudeFilter filter(config);
  const int per_tau = 50;
  for (int k = 0; k < per_tau; ++k) EXPECT_TRUE(filter.update(Eigen::Vector3d::Zero(), f, dt));
  const double shrink = std::pow(1.0 - dt / (0.5 + dt), per_tau);
  EXPECT_NEAR(roll - filter.roll(), roll * shrink, 1e-12);
  EXPECT_NEAR(pitch - filter.pitch(), pitch * shrink, 1e-12);
  EXPECT_NEAR(shrink, std::exp(-1.0), 0.01);
  for (int k = 0; k < 40 * per_tau; ++k) filter.update(Eigen::Vector3d::Zero(), f, dt);
  EXPECT_NEAR(filter.roll(), roll, 1e-12);
  EXPECT_NEAR(filter.pitch(), pitch, 1e-12);
  EXPECT_EQ(filter.yaw(), 0.0);  // no rate: yaw does not move
}

// The gyro alone (accelerometer gated out): a yaw rate about the body z axis of a level body turns yaw
// at that rate; rolling about x turns roll. And at a tilt, a turn about the world vertical (body rates
// R^T (0, 0, w)) turns only yaw, at w.
TEST(AttitudeFilter, TheGyroIntegratesTheEulerRates) {
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();  // |f| = 0: the gate rejects it
  AttitudeFilter yaw_only;
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(yaw_only.update(Eigen::Vector3d(0.0, 0.0, 0.3), none, 0.01));
  EXPECT_NEAR(yaw_only.yaw(), 0.3, 1e-12);
  EXPECT_EQ(yaw_only.roll(), 0.0);
  AttitudeFilter roll_only;
  for (int k = 0; k < 100; ++k) roll_only.update(Eigen::Vector3d(0.2, 0.0, 0.0), none, 0.01);
  EXPECT_NEAR(roll_only.roll(), 0.2, 1e-12);

  AttitudeFilter tilted;
  const double roll = 0.1, pitch = 0.15, w = 0.4, dt = 1e-4;
  tilted.reset(roll, pitch, 0.0);
  const Eigen::Vector3d body_rate = rpy_rotation(roll, pitch, 0.0).transpose() * Eigen::Vector3d(0.0, 0.0, w);
  for (int k = 0; k < 10000; ++k) tilted.update(body_rate, none, dt);  // 1 s; the rate is the same at any yaw
  EXPECT_NEAR(tilted.yaw(), w, 1e-9);
  EXPECT_NEAR(tilted.roll(), roll, 1e-9);
  EXPECT_NEAR(tilted.pitch(), pitch, 1e-9);
}

// Accelerating (|f| far from g) the accelerometer does not pull the tilt.
TEST(AttitudeFilter, AnAcceleratingBodyIsGatedOut) {
  AttitudeFilter filter;
  EXPECT_FALSE(filter.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(5.0, 0.0, 9.81), 0.01));  // |f| = 1.12 g
  EXPECT_EQ(filter.pitch(), 0.0);
  EXPECT_TRUE(filter.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(3.0, 0.0, 9.81), 0.01));  // 1.05 g: passes
  EXPECT_LT(filter.pitch(), 0.0);  // a specific force along +x reads as a nose-up (negative) pitch
}

}  // namespace
}  // namespace mobmanip
