// Tests of rotation.hpp: the SO(3) logarithm against Eigen's AngleAxis, and direction errors.
#include "mobmanip/rotation.hpp"

#include <gtest/gtest.h>

#include "mobmanip/detail/random.hpp"

namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Vector3d random_unit(mobmanip::detail::SplitMix64& rng) {
  Vector3d v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return v.normalized();
}

TEST(RotationLog, InvertsAngleAxisOverTheWholeRange) {
  mobmanip::detail::SplitMix64 rng(3);
  for (int i = 0; i < 20000; ++i) {
    const Vector3d axis = random_unit(rng);
    // angles spread over (0, pi), with extra samples near 0 and near pi where the formula changes
    double angle = rng.uniform(0.0, M_PI);
    if (i % 5 == 0) angle = std::pow(10.0, rng.uniform(-9.0, -3.0));
    if (i % 5 == 1) angle = M_PI - std::pow(10.0, rng.uniform(-9.0, -1.0));
    const Matrix3d R = AngleAxisd(angle, axis).toRotationMatrix();
    const Vector3d w = mobmanip::rotation_log(R);
    // log is unique up to the sign of the axis at exactly pi; compare the rotation it rebuilds
    const Matrix3d back = AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    EXPECT_LT((back - R).norm(), 1e-12) << angle;
    EXPECT_NEAR(w.norm(), angle, 1e-12) << angle;
  }
  EXPECT_LT(mobmanip::rotation_log(Matrix3d::Identity()).norm(), 1e-300);
}

TEST(DirectionError, RotatesFromOntoTo) {
  mobmanip::detail::SplitMix64 rng(4);
  for (int i = 0; i < 5000; ++i) {
    const Vector3d a = random_unit(rng), b = random_unit(rng);
    const Vector3d w = mobmanip::direction_error(a, b);
    EXPECT_NEAR(w.dot(a), 0.0, 1e-12);  // shortest rotation: axis normal to both
    const Vector3d rotated = AngleAxisd(w.norm(), w.normalized()) * a;
    EXPECT_LT((rotated - b).norm(), 1e-9);
  }
  const Vector3d z = Vector3d::UnitZ();
  EXPECT_EQ(mobmanip::direction_error(z, z).norm(), 0.0);
  const Vector3d w = mobmanip::direction_error(z, -z);
  EXPECT_NEAR(w.norm(), M_PI, 1e-12);
  EXPECT_NEAR(w.dot(z), 0.0, 1e-12);
}

}  // namespace
