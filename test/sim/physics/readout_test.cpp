// The readout's continuous joint angles: a hinge's steps are taken across ODE's +-pi wrap, so that a
// wheel's angle keeps growing past pi.

#include "physics/readout.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mobmanip::sim::physics::test {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

TEST(JointAngles, StepsAcrossThePlusMinusPiWrapAreSmall) {
  // ODE reads 3.1 then -3.1: the joint moved forward by 2 pi - 6.2 rad, not back by 6.2
  EXPECT_NEAR(wrapped_angle_step(-3.1, 3.1), kTwoPi - 6.2, 1e-12);
  EXPECT_NEAR(wrapped_angle_step(3.1, -3.1), 6.2 - kTwoPi, 1e-12);
  // steps away from the wrap are the plain difference
  EXPECT_DOUBLE_EQ(wrapped_angle_step(0.3, 0.1), 0.3 - 0.1);
  EXPECT_DOUBLE_EQ(wrapped_angle_step(-1.0, 1.5), -2.5);
}

// a wheel turning at 0.05 rad per reading for three turns, read as ODE does (wrapped into (-pi, pi]):
// the accumulated angle is the true one
TEST(JointAngles, AccumulatedStepsFollowAJointTurningSeveralTimes) {
  double unwrapped = 0.0, previous = 0.0;
  for (int k = 1; k <= 377; ++k) {
    const double truth = 0.05 * k;
    const double reading = std::remainder(truth, kTwoPi);
    unwrapped += wrapped_angle_step(reading, previous);
    previous = reading;
    ASSERT_NEAR(unwrapped, truth, 1e-9) << k;
  }
}

}  // namespace
}  // namespace mobmanip::sim::physics::test
