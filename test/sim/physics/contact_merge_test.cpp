// The wheel contact merge against hand-computed merged contacts: points whose normals agree within
// 15 deg become one at their mean position with the deepest member's depth and normal; points on
// different faces stay apart.

#include "physics/contact_merge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mobmanip::sim::physics::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

ContactPoint point(double x, double y, double z, const Eigen::Vector3d& normal, double depth) {
  return ContactPoint{Eigen::Vector3d(x, y, z), normal, depth};
}

// merges a copy of `in`; returns the merged points and their member counts
std::vector<ContactPoint> merged(std::vector<ContactPoint> in, std::vector<int>* counts = nullptr) {
  std::vector<int> count(in.size(), -1);
  const int n = merge_wheel_contacts(in.data(), count.data(), static_cast<int>(in.size()));
  in.resize(static_cast<std::size_t>(n));
  count.resize(static_cast<std::size_t>(n));
  if (counts) *counts = count;
  return in;
}

void expect_vec(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-15) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// a wheel on flat ground: ODE's two points on the rim edges, 0.1 m apart across the tyre
TEST(ContactMerge, TwoRimPointsOnFlatGroundBecomeOneOnTheMidPlane) {
  std::vector<int> counts;
  const auto m = merged({point(1.0, 0.30, 0.0, kUp, 0.001), point(1.0, 0.40, 0.0, kUp, 0.003)}, &counts);
  ASSERT_EQ(m.size(), 1u);
  expect_vec(m[0].pos, Eigen::Vector3d(1.0, 0.35, 0.0));
  EXPECT_DOUBLE_EQ(m[0].depth, 0.003);
  expect_vec(m[0].normal, kUp);
  EXPECT_EQ(counts[0], 2);
}

// the deepest member gives the normal: the first point is shallower and tilted 10 deg
TEST(ContactMerge, NormalsWithin15DegreesMergeWithTheDeepestMembersNormal) {
  const Eigen::Vector3d tilted(std::sin(10 * kDeg), 0.0, std::cos(10 * kDeg));
  const auto m = merged({point(0.0, 0.0, 0.0, tilted, 0.002), point(0.2, 0.0, 0.1, kUp, 0.004)});
  ASSERT_EQ(m.size(), 1u);
  expect_vec(m[0].pos, Eigen::Vector3d(0.1, 0.0, 0.05));
  EXPECT_DOUBLE_EQ(m[0].depth, 0.004);
  expect_vec(m[0].normal, kUp);
  // and the other way round: the deeper tilted point's normal wins
  const auto r = merged({point(0.0, 0.0, 0.0, kUp, 0.001), point(0.2, 0.0, 0.1, tilted, 0.004)});
  ASSERT_EQ(r.size(), 1u);
  expect_vec(r[0].normal, tilted);
}

// a step's edge and its tread: normals 20 deg (and 90 deg) apart stay two points, untouched
TEST(ContactMerge, PointsOnDifferentFacesStayApart) {
  const Eigen::Vector3d tilted(std::sin(20 * kDeg), 0.0, std::cos(20 * kDeg));
  const std::vector<ContactPoint> in{point(0.0, 0.0, 0.0, kUp, 0.001), point(0.3, 0.0, 0.0, tilted, 0.002),
                                     point(0.5, 0.0, 0.2, -Eigen::Vector3d::UnitX(), 0.003)};
  std::vector<int> counts;
  const auto m = merged(in, &counts);
  ASSERT_EQ(m.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    expect_vec(m[i].pos, in[i].pos, 0.0);
    expect_vec(m[i].normal, in[i].normal, 0.0);
    EXPECT_EQ(m[i].depth, in[i].depth);
    EXPECT_EQ(counts[i], 1);
  }
}

// tread, edge, tread, edge, tread: two merged points, in the order of their first members, at the
// means of their members (tread: (0 + 0.3 + 0.6) / 3 = 0.3; edge: (1 + 2) / 2 = 1.5 along z)
TEST(ContactMerge, InterleavedFacesMergeIntoOnePointPerFace) {
  const Eigen::Vector3d side = -Eigen::Vector3d::UnitX();
  std::vector<int> counts;
  const auto m =
      merged({point(0.0, 0.0, 0.0, kUp, 0.001), point(0.5, 0.0, 1.0, side, 0.002), point(0.3, 0.0, 0.0, kUp, 0.005),
              point(0.5, 0.0, 2.0, side, 0.001), point(0.6, 0.0, 0.0, kUp, 0.002)},
             &counts);
  ASSERT_EQ(m.size(), 2u);
  expect_vec(m[0].pos, Eigen::Vector3d(0.3, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(m[0].depth, 0.005);
  EXPECT_EQ(counts[0], 3);
  expect_vec(m[1].pos, Eigen::Vector3d(0.5, 0.0, 1.5));
  EXPECT_DOUBLE_EQ(m[1].depth, 0.002);
  expect_vec(m[1].normal, side);
  EXPECT_EQ(counts[1], 2);
}

TEST(ContactMerge, OnePointOrNoneIsLeftAsItIs) {
  const auto one = merged({point(1.0, 2.0, 3.0, kUp, 0.01)});
  ASSERT_EQ(one.size(), 1u);
  expect_vec(one[0].pos, Eigen::Vector3d(1.0, 2.0, 3.0), 0.0);
  EXPECT_TRUE(merged({}).empty());
}

}  // namespace
}  // namespace mobmanip::sim::physics::test
