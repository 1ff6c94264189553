// The servo law against hand-derived motor commands: the proportional term, the integral's accumulation,
// its anti-windup cap (the integral holds at the cap while saturated and unwinds at once when the error
// turns), the target, velocity and effort clamps, and the gains the simulator derives from one gain.

#include "physics/actuators.hpp"

#include <gtest/gtest.h>

namespace mobmanip::sim::physics::test {
namespace {

// a servo with only a proportional gain of 20 /s, a 2 rad/s speed limit and a 7 N m effort
ServoLaw p_only() {
  ServoLaw law;
  law.gains = ServoGains{20.0, 0.0, 0.3};
  law.max_velocity = 2.0;
  law.max_force = 7.0;
  return law;
}

// the simulator's servo of gain 20 /s: ki = 20^2 / 4 = 100 /s^2, the integral term capped at 0.3 rad/s
ServoLaw pi_servo() {
  ServoLaw law = p_only();
  law.gains = critically_damped_gains(20.0);
  return law;
}

TEST(ServoLaw, ProportionalTermPlusFeedForward) {
  double integral = 0.0;
  // e = 0.25 - 0.2 = 0.05 rad: v = 20 * 0.05 = 1 rad/s; with 0.5 rad/s feed-forward, 1.5 rad/s
  MotorCommand m = p_only().update(0.2, 0.25, 0.0, 0.001, integral);
  EXPECT_NEAR(m.velocity, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.max_force, 7.0);
  m = p_only().update(0.2, 0.25, 0.5, 0.001, integral);
  EXPECT_NEAR(m.velocity, 1.5, 1e-12);
  // a negative error drives the other way: e = -0.02, v = -0.4 rad/s
  EXPECT_NEAR(p_only().update(0.0, -0.02, 0.0, 0.001, integral).velocity, -0.4, 1e-12);
}

TEST(ServoLaw, CriticallyDampedGains) {
  const ServoGains g = critically_damped_gains(20.0);
  EXPECT_DOUBLE_EQ(g.proportional, 20.0);
  EXPECT_DOUBLE_EQ(g.integral, 100.0);
  EXPECT_DOUBLE_EQ(g.integral_limit, 0.3);
}

// a constant error of 0.01 rad for 10 steps of 1 ms: I = 10 * 0.01 * 0.001 = 1e-4 rad s, and
// v = 20 * 0.01 + 100 * 1e-4 = 0.21 rad/s
TEST(ServoLaw, IntegralAccumulatesTheError) {
  const ServoLaw law = pi_servo();
  double integral = 0.0;
  MotorCommand m;
  for (int k = 1; k <= 10; ++k) {
    m = law.update(0.0, 0.01, 0.0, 0.001, integral);
    EXPECT_NEAR(integral, k * 1e-5, 1e-15) << k;
    EXPECT_NEAR(m.velocity, 0.2 + 100.0 * k * 1e-5, 1e-12) << k;
  }
}

// a large error for 10 s: the integral stops at 0.3 / 100 = 0.003 rad s (its term at 0.3 rad/s), not at
// 10 * 0.05 = 0.5 rad s; when the error turns to -0.01 rad it unwinds from the cap at once
TEST(ServoLaw, AntiWindupHoldsTheIntegralAtItsCap) {
  const ServoLaw law = pi_servo();
  double integral = 0.0;
  for (int k = 0; k < 10000; ++k) law.update(0.0, 0.05, 0.0, 0.001, integral);
  EXPECT_NEAR(integral, 0.003, 1e-15);
  // saturated: P = 1 rad/s, I = 0.3 rad/s; the 2 rad/s speed limit is not reached
  EXPECT_NEAR(law.update(0.0, 0.05, 0.0, 0.001, integral).velocity, 1.3, 1e-12);
  const MotorCommand m = law.update(0.0, -0.01, 0.0, 0.001, integral);
  EXPECT_NEAR(integral, 0.003 - 1e-5, 1e-15);
  EXPECT_NEAR(m.velocity, -0.2 + 100.0 * (0.003 - 1e-5), 1e-12);
  // and the same below: -0.003 rad s
  for (int k = 0; k < 10000; ++k) law.update(0.0, -0.05, 0.0, 0.001, integral);
  EXPECT_NEAR(integral, -0.003, 1e-15);
}

TEST(ServoLaw, VelocityAndEffortClamps) {
  double integral = 0.0;
  // e = 1 rad: 20 rad/s asked, 2 rad/s given, either way; the force cap is the joint's effort
  MotorCommand m = p_only().update(0.0, 1.0, 0.0, 0.001, integral);
  EXPECT_DOUBLE_EQ(m.velocity, 2.0);
  EXPECT_DOUBLE_EQ(m.max_force, 7.0);
  EXPECT_DOUBLE_EQ(p_only().update(0.0, -1.0, 0.0, 0.001, integral).velocity, -2.0);
  // the feed-forward is clamped with the rest
  EXPECT_DOUBLE_EQ(p_only().update(0.0, 0.0, 5.0, 0.001, integral).velocity, 2.0);
}

TEST(ServoLaw, TargetsAreClampedToARevoluteJointsLimits) {
  Joint j;
  j.type = JointType::Revolute;
  j.lower = -0.5;
  j.upper = 0.4;
  j.velocity = 3.0;
  j.effort = 12.0;
  const ServoLaw law = servo_law_for(j, ServoGains{20.0, 0.0, 0.3});
  double integral = 0.0;
  // a target of 1 rad is held at the upper limit 0.4: from q = 0.35, e = 0.05, v = 1 rad/s
  EXPECT_NEAR(law.update(0.35, 1.0, 0.0, 0.001, integral).velocity, 1.0, 1e-12);
  EXPECT_NEAR(law.update(-0.45, -2.0, 0.0, 0.001, integral).velocity, -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(law.max_velocity, 3.0);
  EXPECT_DOUBLE_EQ(law.update(0.0, 0.3, 0.0, 0.001, integral).max_force, 12.0);
  // a continuous joint is not clamped; a joint without speed or effort gets 10 rad/s and 50 N m
  Joint c;
  c.type = JointType::Continuous;
  const ServoLaw free = servo_law_for(c, ServoGains{20.0, 0.0, 0.3});
  EXPECT_NEAR(free.update(0.0, 0.3, 0.0, 0.001, integral).velocity, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(free.max_velocity, 10.0);
  EXPECT_DOUBLE_EQ(free.max_force, 50.0);
}

// a 6 N m motor of no-load speed 4 rad/s: at 1 rad/s it drives forward with at most 6 (1 - 1/4) = 4.5 N m
// and brakes (pushes back) with the full 6 N m; at -3 rad/s driving backwards it has 6 (1 - 3/4) = 1.5 N m
TEST(MotorLine, TheTorqueFallsLinearlyToZeroAtTheNoLoadSpeed) {
  const MotorLine line{6.0, 4.0};
  EXPECT_DOUBLE_EQ(line.torque_limit(0.0, 2.0), 6.0);
  EXPECT_DOUBLE_EQ(line.torque_limit(1.0, 2.0), 4.5);
  EXPECT_DOUBLE_EQ(line.torque_limit(1.0, 0.5), 6.0);
  EXPECT_DOUBLE_EQ(line.torque_limit(-3.0, -5.0), 1.5);
  EXPECT_DOUBLE_EQ(line.torque_limit(-3.0, 0.0), 6.0);
  EXPECT_DOUBLE_EQ(line.torque_limit(4.0, 9.0), 0.0);  // at the no-load speed: nothing left
  EXPECT_DOUBLE_EQ(line.torque_limit(5.0, 9.0), 0.0);  // beyond it (driven by a slope): still nothing
  EXPECT_DOUBLE_EQ(line.torque_limit(5.0, 0.0), 6.0);  // but the brake has the stall torque
  // without a no-load speed the limit is the stall torque at any rate
  const MotorLine constant{6.0, 0.0};
  for (double w : {-50.0, 0.0, 3.0, 50.0}) EXPECT_DOUBLE_EQ(constant.torque_limit(w, w + 1.0), 6.0);
}

}  // namespace
}  // namespace mobmanip::sim::physics::test
