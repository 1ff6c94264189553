#include "mobmanip/render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mr = mobmanip::render;

namespace {

constexpr double kPi = 3.14159265358979323846;

mobmanip::sim::ScenePoses focus_at(const Eigen::Vector3d& p, double yaw, double t) {
  mobmanip::sim::ScenePoses poses;
  poses.focus = p;
  poses.focus_yaw = yaw;
  poses.time = t;
  return poses;
}

TEST(Camera, TargetProjectsToTheImageCentre) {
  mr::CameraView v;
  v.eye = Eigen::Vector3d(3.0, -2.0, 1.5);
  v.target = Eigen::Vector3d(0.5, 0.5, 0.2);
  Eigen::Vector2d p;
  ASSERT_TRUE(mr::project_to_pixel(v, 640, 480, v.target, &p));
  EXPECT_NEAR(p.x(), 320.0, 1e-3);
  EXPECT_NEAR(p.y(), 240.0, 1e-3);
  // a point above the target is higher in the image (smaller y); one behind the eye is rejected
  ASSERT_TRUE(mr::project_to_pixel(v, 640, 480, v.target + Eigen::Vector3d(0, 0, 0.5), &p));
  EXPECT_LT(p.y(), 240.0);
  EXPECT_FALSE(mr::project_to_pixel(v, 640, 480, v.eye + (v.eye - v.target), &p));
}

TEST(Camera, FieldOfViewSetsTheImageHeight) {
  mr::CameraView v;
  v.eye = Eigen::Vector3d::Zero();
  v.target = Eigen::Vector3d(10.0, 0.0, 0.0);
  v.fov_y = 60.0 * kPi / 180.0;
  Eigen::Vector2d p;
  // a point at the top edge of the vertical field of view
  ASSERT_TRUE(mr::project_to_pixel(v, 200, 100, Eigen::Vector3d(10.0, 0.0, 10.0 * std::tan(v.fov_y / 2)), &p));
  EXPECT_NEAR(p.y(), 0.0, 1e-3);
  EXPECT_NEAR(p.x(), 100.0, 1e-3);
  // +y (left of a camera looking along +x) lands left of the centre
  ASSERT_TRUE(mr::project_to_pixel(v, 200, 100, Eigen::Vector3d(10.0, 1.0, 0.0), &p));
  EXPECT_LT(p.x(), 100.0);
}

TEST(Camera, ParsesModeNames) {
  mr::CameraMode m = mr::CameraMode::kFixed;
  for (const char* name : {"chase", "side", "top", "fixed"}) {
    ASSERT_TRUE(mr::parse_camera_mode(name, &m));
    EXPECT_STREQ(mr::to_string(m), name);
  }
  m = mr::CameraMode::kTop;
  EXPECT_FALSE(mr::parse_camera_mode("orbit", &m));
  EXPECT_EQ(m, mr::CameraMode::kTop);
}

TEST(Camera, ChaseSitsBehindTheHeading) {
  mr::CameraOptions o;
  o.mode = mr::CameraMode::kChase;
  mr::CameraRig rig(o);
  const mr::CameraView v = rig.update(focus_at(Eigen::Vector3d(1, 2, 0.5), kPi / 2, 0.0));  // heading +y
  EXPECT_NEAR(v.eye.x(), 1.0, 1e-9);
  EXPECT_NEAR(v.eye.y(), 2.0 - o.distance, 1e-9);
  EXPECT_NEAR(v.eye.z(), 0.5 + o.height, 1e-9);
  EXPECT_GT(v.target.y(), 2.0);
}

TEST(Camera, ChaseFollowsSmoothlyAndIndependentlyOfTheFrameRate) {
  mr::CameraOptions o;
  o.smoothing_time = 0.5;
  auto run = [&](int steps) {
    mr::CameraRig rig(o);
    rig.update(focus_at(Eigen::Vector3d::Zero(), 0.0, 0.0));
    mr::CameraView v;
    for (int i = 1; i <= steps; ++i) v = rig.update(focus_at(Eigen::Vector3d(2, 0, 0), 0.0, 1.0 * i / steps));
    return v;
  };
  const mr::CameraView coarse = run(10), fine = run(100);
  // after 1 s with tau 0.5 s the focus has covered 1 - e^-2 of the 2 m jump
  const double expected = 2.0 * (1.0 - std::exp(-2.0)) - o.distance;
  EXPECT_NEAR(coarse.eye.x(), expected, 1e-9);
  EXPECT_NEAR(fine.eye.x(), expected, 1e-9);
}

TEST(Camera, SmoothedYawTakesTheShortWayRound) {
  mr::CameraOptions o;
  o.smoothing_time = 1.0;
  mr::CameraRig rig(o);
  rig.update(focus_at(Eigen::Vector3d::Zero(), kPi - 0.1, 0.0));
  const mr::CameraView v = rig.update(focus_at(Eigen::Vector3d::Zero(), -kPi + 0.1, 0.1));
  // still heading about -x: the eye stays near +x, not swinging through 0
  EXPECT_GT(v.eye.x(), 0.9 * o.distance);
}

TEST(Camera, SideTopAndFixed) {
  mr::CameraOptions o;
  o.mode = mr::CameraMode::kSide;
  mr::CameraView v = mr::CameraRig(o).update(focus_at(Eigen::Vector3d::Zero(), 0.0, 0.0));
  EXPECT_NEAR(v.eye.y(), -o.distance, 1e-9);  // right of a rover heading +x
  o.mode = mr::CameraMode::kTop;
  v = mr::CameraRig(o).update(focus_at(Eigen::Vector3d(1, 1, 0), 0.3, 0.0));
  EXPECT_NEAR(v.eye.z(), o.top_height, 1e-9);
  Eigen::Vector2d p;
  ASSERT_TRUE(mr::project_to_pixel(v, 100, 100, Eigen::Vector3d(2, 1, 0), &p));
  EXPECT_GT(p.x(), 50.0);  // +x to the right in the top view
  o.mode = mr::CameraMode::kFixed;
  o.fixed_eye = Eigen::Vector3d(0, 0, 10);
  o.fixed_target = Eigen::Vector3d::Zero();  // straight down: up falls back to +y
  v = mr::CameraRig(o).update(focus_at(Eigen::Vector3d(5, 5, 0), 0.0, 0.0));
  EXPECT_EQ(v.eye, o.fixed_eye);
  ASSERT_TRUE(mr::project_to_pixel(v, 100, 100, Eigen::Vector3d(0, 1, 0), &p));
  EXPECT_LT(p.y(), 50.0);
}

}  // namespace
