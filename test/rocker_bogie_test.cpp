// Tests of rocker_bogie.hpp: hand-derived straight and spin commands, Table 2's constraint rows (eqs. 7, 8),
// inverse -> forward round trips, the ICR property, saturation, the flip, slip detection, no allocation.
#include "mobmanip/rocker_bogie.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>

#include "mobmanip/detail/random.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Count every heap allocation of this test binary (checked around the per-call functions). Kept out of
// line so that the compiler does not pair an inlined new with the free inside delete.
__attribute__((noinline)) void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
__attribute__((noinline)) void operator delete(void* p) noexcept {
  std::free(p);
}
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using mobmanip::kWheelCount;
using mobmanip::RockerBogieGeometry;
using mobmanip::RockerBogieModel;
using mobmanip::WheelCommand;
using mobmanip::WheelStatus;

constexpr double kPi = 3.14159265358979323846;

RockerBogieGeometry asymmetric_geometry() {
  RockerBogieGeometry g;
  g.a = 0.55;
  g.c = 0.35;
  g.b = 0.8;
  g.wheel_radius = {{0.11, 0.12, 0.13, 0.14, 0.15, 0.16}};
  return g;
}

// A random twist the platform can realise: vy = 0 (fixed middle wheels), ICR far enough from every
// steerable wheel that no steering angle exceeds the limits; rejects the others.
Vector3d random_feasible_twist(mobmanip::detail::SplitMix64& rng, const RockerBogieModel& m) {
  for (;;) {
    const Vector3d t(rng.uniform(-2.0, 2.0), 0.0, rng.uniform(-3.0, 3.0));
    if (mobmanip::wheel_commands_from_twist(m, t).ok()) return t;
  }
}

TEST(RockerBogie, Table2AlphaIsThePolarAngleOfEachWheel) {
  const RockerBogieGeometry g = asymmetric_geometry();
  for (int i = 0; i < kWheelCount; ++i) {
    const Vector2d p = g.wheel_position(i);
    EXPECT_NEAR(mobmanip::table2_alpha(g, i), std::atan2(p.y(), p.x()), 1e-15) << "wheel " << i + 1;
  }
}

TEST(RockerBogie, StraightLineAllWheelsAheadAtVOverR) {
  const RockerBogieModel m(asymmetric_geometry());
  for (double v : {0.7, -0.4}) {
    const WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, Vector3d(v, 0.0, 0.0));
    ASSERT_EQ(cmd.status, WheelStatus::Ok);
    for (int i = 0; i < kWheelCount; ++i) {
      EXPECT_EQ(cmd.steering[i], 0.0) << "wheel " << i + 1;  // backwards too: the flip keeps gamma at 0
      EXPECT_NEAR(cmd.rate[i], v / m.geometry().wheel_radius[i], 1e-15) << "wheel " << i + 1;
    }
  }
}

TEST(RockerBogie, SpinInPlaceHandComputedAngles) {
  const RockerBogieGeometry g;  // a = c = 0.4, b = 0.7, r = 0.1
  const RockerBogieModel m(g);
  const double w = 1.3;
  const WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, Vector3d(0.0, 0.0, w));
  ASSERT_EQ(cmd.status, WheelStatus::Ok);
  const double front = std::atan(g.a / (g.b / 2)), rear = std::atan(g.c / (g.b / 2));
  const double lf = std::sqrt(g.a * g.a + g.b * g.b / 4), lr = std::sqrt(g.c * g.c + g.b * g.b / 4);
  const double r = 0.1;
  // FL moves along w (-b/2, a): up-left, flipped into [-pi/2, pi/2] and rolled backwards
  EXPECT_NEAR(cmd.steering[0], -front, 1e-15);
  EXPECT_NEAR(cmd.rate[0], -w * lf / r, 1e-13);
  EXPECT_NEAR(cmd.steering[1], 0.0, 0.0);
  EXPECT_NEAR(cmd.rate[1], -w * g.b / 2 / r, 1e-13);
  EXPECT_NEAR(cmd.steering[2], rear, 1e-15);
  EXPECT_NEAR(cmd.rate[2], -w * lr / r, 1e-13);
  EXPECT_NEAR(cmd.steering[3], -rear, 1e-15);
  EXPECT_NEAR(cmd.rate[3], w * lr / r, 1e-13);
  EXPECT_NEAR(cmd.rate[4], w * g.b / 2 / r, 1e-13);
  EXPECT_NEAR(cmd.steering[5], front, 1e-15);
  EXPECT_NEAR(cmd.rate[5], w * lf / r, 1e-13);
}

// The paper's constraint rows built from Table 2 (alpha_i, beta_i, l_i) as printed.
struct Rows {
  Eigen::RowVector3d rolling, sliding;
};
Rows table2_rows(const RockerBogieGeometry& g, int i, double gamma) {
  const double al = mobmanip::table2_alpha(g, i), be = mobmanip::table2_beta(g, i, gamma);
  const double l = g.wheel_position(i).norm();
  Rows r;
  r.rolling << std::sin(al + be), -std::cos(al + be), -l * std::cos(be);
  r.sliding << std::cos(al + be), std::sin(al + be), l * std::sin(be);
  return r;
}

TEST(RockerBogie, CommandsSatisfyEq7AndCorrectedEq8WithTable2Rows) {
  const RockerBogieGeometry g = asymmetric_geometry();
  const RockerBogieModel m(g);
  mobmanip::detail::SplitMix64 rng(7);
  double printed_eq8_worst = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const Vector3d t = random_feasible_twist(rng, m);
    const WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, t);
    for (int i = 0; i < kWheelCount; ++i) {
      const Rows rows = table2_rows(g, i, cmd.steering[i]);
      const double rphi = g.wheel_radius[i] * cmd.rate[i];
      EXPECT_NEAR(rows.rolling.dot(t), rphi, 1e-12) << "eq. 7, wheel " << i + 1;
      EXPECT_NEAR(rows.sliding.dot(t), 0.0, 1e-12) << "eq. 8 without -r phi_dot, wheel " << i + 1;
      printed_eq8_worst = std::fmax(printed_eq8_worst, std::fabs(rows.sliding.dot(t) - rphi));
    }
  }
  EXPECT_GT(printed_eq8_worst, 0.1);  // eq. 8 as printed (with - r phi_dot) is violated by rolling wheels
}

TEST(RockerBogie, Table2Beta4ExtraTwoPiChangesNoConstraint) {
  const RockerBogieGeometry g = asymmetric_geometry();
  for (double gamma : {-1.1, -0.3, 0.0, 0.5, 1.2}) {
    const double with = mobmanip::table2_beta(g, 3, gamma);
    const double without = (kPi / 2 + gamma) - mobmanip::table2_alpha(g, 3);
    EXPECT_NEAR(std::sin(with), std::sin(without), 1e-15);
    EXPECT_NEAR(std::cos(with), std::cos(without), 1e-15);
    EXPECT_NEAR(with - without, -2 * kPi, 1e-15);
  }
}

TEST(RockerBogie, RollingDirectionPerpendicularToLineFromIcr) {
  const RockerBogieGeometry g = asymmetric_geometry();
  const RockerBogieModel m(g);
  mobmanip::detail::SplitMix64 rng(11);
  for (int n = 0; n < 3000; ++n) {
    const Vector3d t = random_feasible_twist(rng, m);
    if (std::fabs(t.z()) < 1e-3) continue;
    const Vector2d icr(-t.y() / t.z(), t.x() / t.z());
    const WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, t);
    for (int i = 0; i < kWheelCount; ++i) {
      const Vector2d u(std::cos(cmd.steering[i]), std::sin(cmd.steering[i]));
      const Vector2d radial = g.wheel_position(i) - icr;
      EXPECT_NEAR(u.dot(radial.normalized()), 0.0, 1e-12) << "wheel " << i + 1;
      // speed of the contact point is |omega| times its distance to the ICR
      EXPECT_NEAR(std::fabs(cmd.rate[i]) * g.wheel_radius[i], std::fabs(t.z()) * radial.norm(), 1e-12);
    }
  }
}

TEST(RockerBogie, InverseForwardRoundTripRecoversTwist) {
  const RockerBogieModel m(asymmetric_geometry());
  mobmanip::detail::SplitMix64 rng(3);
  for (int n = 0; n < 5000; ++n) {
    const Vector3d t = random_feasible_twist(rng, m);
    const mobmanip::WheelOdometry odo = mobmanip::twist_from_wheels(m, mobmanip::wheel_commands_from_twist(m, t));
    EXPECT_NEAR((odo.twist - t).norm(), 0.0, 1e-12) << t.transpose();
    EXPECT_LT(odo.slip_rms, 1e-12);
  }
}

TEST(RockerBogie, ForwardObservesVyWhenAllWheelsAreParallel) {
  const RockerBogieGeometry g = asymmetric_geometry();
  const RockerBogieModel m(g);
  // eq. (10)'s rolling-only 6x3 matrix has a zero vy column when every gamma_i = 0: rank 2
  Eigen::Matrix<double, 6, 3> j1;
  for (int i = 0; i < kWheelCount; ++i) j1.row(i) = table2_rows(g, i, 0.0).rolling;
  EXPECT_LT(j1.col(1).norm(), 1e-15);
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 3>> lu(j1);
  EXPECT_EQ(lu.rank(), 2);
  // the stacked model still answers: straight wheels, equal rolling speeds -> pure vx, no slip
  std::array<double, kWheelCount> steering{}, rate{};
  for (int i = 0; i < kWheelCount; ++i) rate[i] = 0.5 / g.wheel_radius[i];
  const mobmanip::WheelOdometry odo = mobmanip::twist_from_wheels(m, steering, rate);
  EXPECT_NEAR((odo.twist - Vector3d(0.5, 0.0, 0.0)).norm(), 0.0, 1e-14);
  EXPECT_LT(odo.slip_rms, 1e-14);
}

TEST(RockerBogie, ForwardResidualLocatesASlippingWheel) {
  const RockerBogieGeometry g = asymmetric_geometry();
  const RockerBogieModel m(g);
  WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, Vector3d(0.6, 0.0, 0.4));
  ASSERT_TRUE(cmd.ok());
  cmd.rate[2] += 0.8;  // wheel 3 spins faster than the ground moves under it
  const mobmanip::WheelOdometry odo = mobmanip::twist_from_wheels(m, cmd);
  EXPECT_GT(odo.slip_rms, 0.01);
  int worst = 0;
  for (int i = 1; i < kWheelCount; ++i)
    if (odo.slip[i].norm() > odo.slip[worst].norm()) worst = i;
  EXPECT_EQ(worst, 2);
  EXPECT_LT(odo.slip[2].x(), 0.0);  // the body moves slower than wheel 3 claims along its rolling direction
  // the least-squares residual is orthogonal to the fit: sum_i M_i^T e_i = 0
  Vector3d balance = Vector3d::Zero();
  for (int i = 0; i < kWheelCount; ++i) {
    const double c = std::cos(cmd.steering[i]), s = std::sin(cmd.steering[i]);
    const Vector2d e(c * odo.slip[i].x() - s * odo.slip[i].y(), s * odo.slip[i].x() + c * odo.slip[i].y());
    const Vector2d p = g.wheel_position(i);
    balance += Vector3d(e.x(), e.y(), p.x() * e.y() - p.y() * e.x());
  }
  EXPECT_LT(balance.norm(), 1e-14);
}

TEST(RockerBogie, LateralVelocityMakesFixedWheelsSlide) {
  const RockerBogieModel m(asymmetric_geometry());
  const WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, Vector3d(0.3, 0.2, 0.1));
  EXPECT_EQ(cmd.status, WheelStatus::FixedWheelSlides);
  EXPECT_EQ(cmd.sliding_mask, (1u << 1) | (1u << 4));
  EXPECT_GT(mobmanip::twist_from_wheels(m, cmd).slip_rms, 0.01);
}

TEST(RockerBogie, TightTurnSaturatesInnerWheels) {
  const RockerBogieGeometry g;  // a = c = 0.4, b = 0.7, limits +-1.2
  const RockerBogieModel m(g);
  const double radius = g.b / 2 + 0.05;  // ICR 5 cm left of the inner wheels: atan(0.4 / 0.05) > 1.2
  const WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, Vector3d(0.5, 0.0, 0.5 / radius));
  EXPECT_EQ(cmd.status, WheelStatus::SteeringSaturated);
  EXPECT_EQ(cmd.saturated_mask, (1u << 0) | (1u << 2));  // inner front and inner rear only
  EXPECT_DOUBLE_EQ(cmd.steering[0], g.steer_max);
  EXPECT_DOUBLE_EQ(cmd.steering[2], g.steer_min);
  EXPECT_NEAR(cmd.steering[5], std::atan(g.a / (radius + g.b / 2)), 1e-15);  // outer front is fine
}

TEST(RockerBogie, FlipToTheOtherBranchWhenLimitsAreAsymmetric) {
  RockerBogieGeometry g;
  g.steer_min = -0.2;
  g.steer_max = 3.0;
  const RockerBogieModel m(g);
  const WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, Vector3d(0.0, 0.0, 1.0));
  ASSERT_EQ(cmd.status, WheelStatus::Ok);
  // FL moves along (-b/2, a): -atan(2a/b) is below the limit, so pi - atan(2a/b) with a positive rate
  EXPECT_NEAR(cmd.steering[0], kPi - std::atan(2 * g.a / g.b), 1e-15);
  EXPECT_GT(cmd.rate[0], 0.0);
}

TEST(RockerBogie, WorldTwistHelperUsesEq9) {
  const RockerBogieModel m(asymmetric_geometry());
  const double theta = 0.9;
  const Vector3d body(0.5, 0.0, -0.3);
  // world velocity of a rover heading theta moving forward at 0.5: (0.5 cos, 0.5 sin)
  const Vector3d world(0.5 * std::cos(theta), 0.5 * std::sin(theta), -0.3);
  EXPECT_NEAR((mobmanip::body_twist_from_world(world, theta) - body).norm(), 0.0, 1e-15);
  EXPECT_NEAR((mobmanip::world_twist_from_body(body, theta) - world).norm(), 0.0, 1e-15);
  const WheelCommand a = mobmanip::wheel_commands_from_world_twist(m, world, theta);
  const WheelCommand b = mobmanip::wheel_commands_from_twist(m, body);
  ASSERT_EQ(a.status, WheelStatus::Ok);
  for (int i = 0; i < kWheelCount; ++i) {
    EXPECT_NEAR(a.steering[i], b.steering[i], 1e-14);
    EXPECT_NEAR(a.rate[i], b.rate[i], 1e-13);
  }
}

TEST(RockerBogie, NonFiniteTwistIsInvalidInput) {
  const RockerBogieModel m(RockerBogieGeometry{});
  EXPECT_EQ(mobmanip::wheel_commands_from_twist(m, Vector3d(std::nan(""), 0, 0)).status, WheelStatus::InvalidInput);
  EXPECT_STREQ(mobmanip::to_string(WheelStatus::InvalidInput), "invalid_input");
  EXPECT_STREQ(mobmanip::to_string(WheelStatus::SteeringSaturated), "steering_saturated");
  EXPECT_STREQ(mobmanip::to_string(WheelStatus::FixedWheelSlides), "fixed_wheel_slides");
  EXPECT_STREQ(mobmanip::to_string(WheelStatus::Ok), "ok");
}

TEST(RockerBogie, InverseAndForwardDoNotAllocate) {
  const RockerBogieModel m(asymmetric_geometry());
  const long before = g_allocations.load();
  double sink = 0.0;
  for (int n = 0; n < 100; ++n) {
    const WheelCommand cmd = mobmanip::wheel_commands_from_twist(m, Vector3d(0.5, 0.0, 0.01 * n));
    sink += mobmanip::twist_from_wheels(m, cmd).twist.sum();
  }
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_TRUE(std::isfinite(sink));
  // the counter does see allocations: one escaping new
  std::unique_ptr<std::array<double, 8>> probe(new std::array<double, 8>{});
  volatile double* escape = probe->data();
  *escape = 1.0;
  EXPECT_EQ(g_allocations.load(), before + 1);
}

TEST(RockerBogieModel, InvalidGeometryIsReportedNotComputed) {
  const Eigen::Vector3d twist(0.3, 0.0, 0.2);
  for (int k = 0; k < 5; ++k) {
    mobmanip::RockerBogieGeometry g;
    if (k == 0) g.b = 0.0;
    if (k == 1) g.a = -0.4;
    if (k == 2) g.wheel_radius[3] = 0.0;
    if (k == 3) g.c = std::numeric_limits<double>::quiet_NaN();
    if (k == 4) g.steer_min = g.steer_max;
    const mobmanip::RockerBogieModel model(g);
    EXPECT_FALSE(model.valid()) << k;
    EXPECT_EQ(mobmanip::wheel_commands_from_twist(model, twist).status, mobmanip::WheelStatus::InvalidInput) << k;
    std::array<double, mobmanip::kWheelCount> zero{};
    const mobmanip::WheelOdometry odo = mobmanip::twist_from_wheels(model, zero, zero);
    EXPECT_TRUE(std::isnan(odo.twist.x())) << k;
    for (const auto& s : odo.slip) EXPECT_TRUE(s.array().isNaN().all()) << k;  // set, not left uninitialised
  }
  EXPECT_TRUE(mobmanip::RockerBogieModel(mobmanip::RockerBogieGeometry{}).valid());
}

}  // namespace
