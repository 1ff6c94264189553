// The live viewer's controls (viewer_input.hpp): events in, camera, clock, toggles and teleop keys out.

#include "mobmanip/viewer/viewer_input.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "mobmanip/sim/teleop.hpp"

namespace mobmanip::viewer {
namespace {

using Ev = InputEvent;

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-9) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

InputContext follow_context() {
  InputContext ctx;
  ctx.focus = Eigen::Vector3d(2.0, 1.0, 0.3);
  return ctx;
}

void drag(ViewerControls& c, const InputContext& ctx, int button, int dx, int dy, bool shift = false) {
  handle_event(Ev::button_press(button, 100, 100, shift), ctx, c);
  handle_event(Ev::motion(100 + dx, 100 + dy), ctx, c);
  handle_event(Ev::button_release(button, 100 + dx, 100 + dy), ctx, c);
}

TEST(OrbitCamera, EyeOnTheSphereAroundTheCentre) {
  OrbitCamera o;
  o.centre = Eigen::Vector3d(1.0, 2.0, 0.0);
  o.yaw = 0.5 * kPi;  // the eye on +y of the centre
  o.pitch = 0.0;
  o.distance = 5.0;
  const render::CameraView v = o.view(Eigen::Vector3d(10.0, 0.0, 0.0));
  expect_near(v.target, Eigen::Vector3d(11.0, 2.0, 0.0));
  expect_near(v.eye, Eigen::Vector3d(11.0, 7.0, 0.0));
}

TEST(OrbitCamera, FromViewReproducesTheView) {
  render::CameraView v;
  v.eye = Eigen::Vector3d(3.0, 4.0, 5.0);
  v.target = Eigen::Vector3d(0.5, -1.0, 1.0);
  const Eigen::Vector3d base(0.2, 0.1, 0.0);
  const render::CameraView back = OrbitCamera::from_view(v, base).view(base);
  expect_near(back.eye, v.eye);
  expect_near(back.target, v.target);
}

TEST(ViewerInput, LeftDragOrbitsAboutTheCentre) {
  ViewerControls c;
  c.camera = kCameraFollow;
  const InputContext ctx = follow_context();
  const render::CameraView before = c.orbit.view(ctx.focus);
  drag(c, ctx, kButtonLeft, 100, 0);
  const render::CameraView after = c.orbit.view(ctx.focus);
  // 100 px right: the eye turns 0.8 rad clockwise (seen from above) about the vertical through the target
  const Eigen::Vector3d expected =
      before.target + Eigen::AngleAxisd(-0.8, Eigen::Vector3d::UnitZ()) * (before.eye - before.target);
  expect_near(after.eye, expected, 1e-9);
  expect_near(after.target, before.target);
  EXPECT_TRUE(c.view_changed);
  // dragging down raises the eye; the pitch stops short of straight down
  drag(c, ctx, kButtonLeft, 0, 5000);
  EXPECT_GT(c.orbit.view(ctx.focus).eye.z(), after.eye.z());
  EXPECT_LT(c.orbit.pitch, 0.5 * kPi);
}

TEST(ViewerInput, MotionWithoutAButtonDoesNothing) {
  ViewerControls c;
  c.camera = kCameraFollow;
  const OrbitCamera before = c.orbit;
  handle_event(Ev::motion(300, 40), follow_context(), c);
  EXPECT_EQ(c.orbit.yaw, before.yaw);
  EXPECT_FALSE(c.view_changed);
}

TEST(ViewerInput, WheelZoomsTowardsAndAwayFromTheCentre) {
  ViewerControls c;
  c.camera = kCameraFollow;
  const double d = c.orbit.distance;
  handle_event(Ev::button_press(kWheelUp, 0, 0), follow_context(), c);
  EXPECT_NEAR(c.orbit.distance, 0.88 * d, 1e-12);
  handle_event(Ev::button_press(kWheelDown, 0, 0), follow_context(), c);
  EXPECT_NEAR(c.orbit.distance, d, 1e-12);
  for (int i = 0; i < 200; ++i) handle_event(Ev::button_press(kWheelUp, 0, 0), follow_context(), c);
  EXPECT_GT(c.orbit.distance, 0.0);  // never through the centre
}

TEST(ViewerInput, PanGrabsTheGround) {
  ViewerControls c;
  c.camera = kCameraFollow;
  const InputContext ctx = follow_context();
  const render::CameraView before = c.orbit.view(ctx.focus);
  const Eigen::Vector3d forward = (before.target - before.eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  drag(c, ctx, kButtonMiddle, 50, 0);
  const Eigen::Vector3d moved = c.orbit.view(ctx.focus).target - before.target;
  EXPECT_LT(moved.dot(right), -1e-3);  // the pointer goes right, the ground with it: the view looks further left
  EXPECT_NEAR(moved.z(), 0.0, 1e-12);
  EXPECT_NEAR(moved.dot(forward), 0.0, 1e-9);
  const Eigen::Vector3d target2 = c.orbit.view(ctx.focus).target;
  drag(c, ctx, kButtonLeft, 0, 40, true);  // shift + left pans too: down pulls the ground closer
  const Eigen::Vector3d ahead = (c.orbit.view(ctx.focus).target - target2);
  EXPECT_GT(ahead.dot(Eigen::Vector3d(forward.x(), forward.y(), 0.0)), 1e-3);
}

TEST(ViewerInput, DragInAFollowingCameraTakesItsView) {
  ViewerControls c;  // chase by default
  InputContext ctx = follow_context();
  ctx.view.eye = Eigen::Vector3d(-1.0, 1.0, 1.7);
  ctx.view.target = Eigen::Vector3d(2.6, 1.0, 0.3);
  handle_event(Ev::button_press(kButtonLeft, 10, 10), ctx, c);
  handle_event(Ev::motion(10, 10), ctx, c);  // no movement: nothing changes yet
  EXPECT_EQ(c.camera, kCameraChase);
  handle_event(Ev::motion(11, 10), ctx, c);
  EXPECT_EQ(c.camera, kCameraFollow);
  const render::CameraView v = c.orbit.view(ctx.focus);
  expect_near(v.target, ctx.view.target);
  EXPECT_NEAR((v.eye - v.target).norm(), (ctx.view.eye - ctx.view.target).norm(), 1e-9);
  // in a world camera, the free camera (about a fixed point) takes over
  ViewerControls w;
  w.camera = kCameraWorld + 1;
  ctx.world_cameras = 2;
  handle_event(Ev::button_press(kWheelDown, 0, 0), ctx, w);
  EXPECT_EQ(w.camera, kCameraFree);
  expect_near(w.orbit.view(Eigen::Vector3d::Zero()).target, ctx.view.target);
}

TEST(ViewerInput, PauseAndStep) {
  ViewerControls c;
  const InputContext ctx;
  handle_event(Ev::key_press('p'), ctx, c);
  EXPECT_TRUE(c.paused);
  EXPECT_TRUE(c.clock_changed);
  handle_event(Ev::key_press('n'), ctx, c);
  handle_event(Ev::key_press('n'), ctx, c);
  EXPECT_EQ(c.steps, 2);
  handle_event(Ev::key_press('p'), ctx, c);
  EXPECT_FALSE(c.paused);
  EXPECT_EQ(c.steps, 0);
  handle_event(Ev::key_press('n'), ctx, c);  // running: the step key pauses first
  EXPECT_TRUE(c.paused);
  EXPECT_EQ(c.steps, 0);
}

TEST(ViewerInput, TimeScaleHalvesAndDoublesWithinItsRange) {
  ViewerControls c;
  const InputContext ctx;
  handle_event(Ev::key_press('-'), ctx, c);
  EXPECT_DOUBLE_EQ(c.time_scale, 0.5);
  for (int i = 0; i < 10; ++i) handle_event(Ev::key_press('-'), ctx, c);
  EXPECT_DOUBLE_EQ(c.time_scale, 1.0 / 16.0);
  for (int i = 0; i < 10; ++i) handle_event(Ev::key_press('='), ctx, c);
  EXPECT_DOUBLE_EQ(c.time_scale, 8.0);
  handle_event(Ev::key_press('f'), ctx, c);
  EXPECT_FALSE(c.real_time);
  handle_event(Ev::key_press('f'), ctx, c);
  EXPECT_TRUE(c.real_time);
}

TEST(ViewerInput, CameraKeyCyclesThroughEveryCamera) {
  ViewerControls c;
  c.camera = kCameraFollow;
  InputContext ctx = follow_context();
  ctx.world_cameras = 2;
  const render::CameraView follow = c.orbit.view(ctx.focus);
  handle_event(Ev::key_press('c'), ctx, c);
  ASSERT_EQ(c.camera, kCameraFree);
  const render::CameraView free = c.orbit.view(Eigen::Vector3d::Zero());  // the same view, now fixed
  expect_near(free.eye, follow.eye);
  expect_near(free.target, follow.target);
  const int order[] = {kCameraChase, kCameraSide, kCameraTop, kCameraWorld, kCameraWorld + 1, kCameraFollow};
  for (int expected : order) {
    handle_event(Ev::key_press('c'), ctx, c);
    EXPECT_EQ(c.camera, expected);
  }
  EXPECT_STREQ(camera_slot_name(kCameraWorld + 1), "world");
}

TEST(ViewerInput, TogglesScreenshotAndQuit) {
  ViewerControls c;
  const InputContext ctx;
  handle_event(Ev::key_press('1'), ctx, c);
  EXPECT_FALSE(c.overlays);
  handle_event(Ev::key_press('1'), ctx, c);
  EXPECT_TRUE(c.overlays);
  EXPECT_FALSE(c.support.contacts || c.support.support || c.support.com);  // off at first
  handle_event(Ev::key_press('2'), ctx, c);
  EXPECT_TRUE(c.support.contacts);
  handle_event(Ev::key_press('3'), ctx, c);
  EXPECT_TRUE(c.support.support);
  handle_event(Ev::key_press('4'), ctx, c);
  EXPECT_TRUE(c.support.com);
  handle_event(Ev::key_press('3'), ctx, c);
  EXPECT_FALSE(c.support.support);
  EXPECT_TRUE(c.support.contacts && c.support.com);
  handle_event(Ev::key_press(kKeyF12), ctx, c);
  EXPECT_TRUE(c.screenshot);
  EXPECT_FALSE(c.quit);
  handle_event(Ev::key_press(kKeyEscape), ctx, c);
  EXPECT_TRUE(c.quit);
  ViewerControls d;
  handle_event(Ev::close(), ctx, d);
  EXPECT_TRUE(d.quit);
}

TEST(ViewerInput, TeleopKeysGoToTheTaskOnlyWhenOneListens) {
  ViewerControls c;
  InputContext ctx;
  handle_event(Ev::key_press('w'), ctx, c);
  EXPECT_TRUE(c.teleop_keys.empty());
  ctx.teleop = true;
  const int keys[] = {'w', 'w', kKeyLeft, 'i', 'p', 'C', 'u'};
  for (int key : keys) handle_event(Ev::key_press(key), ctx, c);
  EXPECT_TRUE(c.paused);              // p stays the viewer's
  EXPECT_EQ(c.teleop_keys, "wwDiu");  // capital C would be the right arrow: not passed
  sim::TeleopInput in;
  for (char k : c.teleop_keys) sim::apply_teleop_key(k, in);
  EXPECT_NEAR(in.forward, 0.2, 1e-12);
  EXPECT_NEAR(in.turn, 0.1, 1e-12);  // left arrow: turn left
  expect_near(in.tool_step, Eigen::Vector3d(0.01, 0.0, 0.01), 1e-12);
  c.teleop_keys.clear();
  const int more[] = {kKeyUp, kKeyDown, kKeyRight, ' ', 'm', 'q'};
  for (int key : more) handle_event(Ev::key_press(key), ctx, c);
  EXPECT_EQ(c.teleop_keys, "ABC mq");  // m: the arm's joint mode
}

}  // namespace
}  // namespace mobmanip::viewer
