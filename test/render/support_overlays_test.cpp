// The live viewer's support overlays (support_overlays.hpp): the hull, the force segments, the centre of mass.

#include "mobmanip/viewer/support_overlays.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mobmanip::viewer {
namespace {

// six wheel contacts of a rover 1 m long and 0.8 m wide, the middle pair pulled inwards
sim::ScenePoses six_wheels() {
  sim::ScenePoses p;
  p.contact_points = {{0.5, 0.4, 0.0},  {0.0, 0.3, 0.01}, {-0.5, 0.4, 0.0},
                      {0.5, -0.4, 0.0}, {0.0, -0.3, 0.0}, {-0.5, -0.4, 0.02}};
  for (std::size_t i = 0; i < p.contact_points.size(); ++i) p.contact_forces.emplace_back(0.0, 1.0, 30.0);
  p.centre_of_mass = Eigen::Vector3d(0.1, 0.0, 0.45);
  p.stability_margin = 0.6;
  return p;
}

TEST(SupportPolygon, ConvexHullOfTheContactsClosedCounterClockwise) {
  const std::vector<Eigen::Vector3d> hull = support_polygon(six_wheels().contact_points);
  // the four corners (the middle wheels are inside), starting at the lowest x, closed
  const std::vector<Eigen::Vector3d> expected = {
      {-0.5, -0.4, 0.02}, {0.5, -0.4, 0.0}, {0.5, 0.4, 0.0}, {-0.5, 0.4, 0.0}, {-0.5, -0.4, 0.02}};
  ASSERT_EQ(hull.size(), expected.size());
  for (std::size_t i = 0; i < hull.size(); ++i) EXPECT_EQ(hull[i], expected[i]) << i;
  double area2 = 0.0;  // shoelace: positive when counter-clockwise
  for (std::size_t i = 0; i + 1 < hull.size(); ++i)
    area2 += hull[i].x() * hull[i + 1].y() - hull[i + 1].x() * hull[i].y();
  EXPECT_NEAR(0.5 * area2, 0.8, 1e-12);
  EXPECT_EQ(support_polygon({{0, 0, 0}, {1, 0, 0}}).size(), 2u);  // no polygon from two points
}

TEST(SupportOverlays, NothingUnlessAsked) {
  std::vector<std::vector<Eigen::Vector3d>> lines = {{{0, 0, 0}, {1, 0, 0}}};
  std::vector<Eigen::Vector3f> rgb;
  add_support_overlays(six_wheels(), SupportOverlays{}, Eigen::Vector3f(1, 0, 0), lines, rgb);
  EXPECT_EQ(lines.size(), 1u);
  ASSERT_EQ(rgb.size(), 1u);  // the mission's line keeps the default colour
  EXPECT_EQ(rgb[0], Eigen::Vector3f(1, 0, 0));
}

TEST(SupportOverlays, ContactsCrossesAndForceSegments) {
  std::vector<std::vector<Eigen::Vector3d>> lines;
  std::vector<Eigen::Vector3f> rgb;
  SupportOverlays which;
  which.contacts = true;
  const sim::ScenePoses p = six_wheels();
  add_support_overlays(p, which, Eigen::Vector3f(1, 0, 0), lines, rgb);
  ASSERT_EQ(lines.size(), 6u * 3u);  // two cross arms and a force segment per contact
  ASSERT_EQ(rgb.size(), lines.size());
  const std::vector<Eigen::Vector3d>& force = lines[2];
  ASSERT_EQ(force.size(), 2u);
  EXPECT_EQ(force[0], p.contact_points[0]);
  EXPECT_LT((force[1] - (p.contact_points[0] + Eigen::Vector3d(0.0, 0.01, 0.3))).norm(), 1e-12);  // 0.01 m/N
}

TEST(SupportOverlays, PolygonColouredByTheMarginAndThePlumbLine) {
  std::vector<std::vector<Eigen::Vector3d>> lines;
  std::vector<Eigen::Vector3f> rgb;
  SupportOverlays which;
  which.support = which.com = true;
  sim::ScenePoses p = six_wheels();
  add_support_overlays(p, which, Eigen::Vector3f(1, 0, 0), lines, rgb);
  ASSERT_EQ(lines.size(), 1u + 3u);  // the polygon, the cross's two arms, the plumb line
  EXPECT_EQ(lines[0].size(), 5u);
  EXPECT_GT(rgb[0].y(), rgb[0].x());  // a margin of 0.6 rad: green
  const std::vector<Eigen::Vector3d>& plumb = lines[3];
  EXPECT_EQ(plumb[0], p.centre_of_mass);
  EXPECT_EQ(plumb[1], Eigen::Vector3d(0.1, 0.0, 0.0));  // down to the lowest contact
  lines.clear();
  rgb.clear();
  p.stability_margin = 0.05;  // near tipping: red
  add_support_overlays(p, which, Eigen::Vector3f(1, 0, 0), lines, rgb);
  EXPECT_GT(rgb[0].x(), rgb[0].y());
  // unknown centre of mass: no cross, no plumb line
  p.centre_of_mass = Eigen::Vector3d::Constant(std::nan(""));
  lines.clear();
  add_support_overlays(p, which, Eigen::Vector3f(1, 0, 0), lines, rgb);
  EXPECT_EQ(lines.size(), 1u);
}

}  // namespace
}  // namespace mobmanip::viewer
