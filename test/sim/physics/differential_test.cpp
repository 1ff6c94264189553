// The rocker differential, built with the rover in a bare ODE world (no gravity, no contacts): with the
// right rocker held in the world and a motor turning the left rocker relative to the body, the linkage
// turns the right rocker by the opposite angle relative to the body, so that the body pitches to the mean
// of the two rockers' pitch (half the left rocker's: what a bogie climbing a block does to the body).

#include "physics/differential.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../sim_test_util.hpp"
#include "physics/rover_builder.hpp"
#include "physics/terrain_builder.hpp"
#include "physics_test_util.hpp"

namespace mobmanip::sim::physics::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct BuiltRover {
  WorldDescription world = sim::test::world_from_text(sim::test::rover_line() + "<ground/>");
  RoverModel model = load_rover_model(world.rover.urdf);
  WorldHandle ode = make_ode_world();
  SceneDescription scene;
  Terrain terrain{world, ode.get(), scene, 0};
  Rover rover = build_rover(model, world.rover, terrain, ode.get(), world.path);

  dJointID rocker_joint(int side) const {
    return rover.joint_ids[static_cast<std::size_t>(model.rocker_joints[static_cast<std::size_t>(side)])];
  }
  double rocker_pitch(int side) const {  // world pitch of a rocker link
    const int link =
        model.joints[static_cast<std::size_t>(model.rocker_joints[static_cast<std::size_t>(side)])].child_link;
    return roll_pitch_yaw(rover.link_pose(link).rotation).y();
  }
  // holds the right rocker's body where it is in the world
  void hold_right_rocker() {
    const int link = model.joints[static_cast<std::size_t>(model.rocker_joints[1])].child_link;
    dJointID j = dJointCreateFixed(ode.get(), nullptr);
    dJointAttach(j, rover.bodies[static_cast<std::size_t>(rover.link_body[static_cast<std::size_t>(link)])].id,
                 nullptr);
    dJointSetFixed(j);
  }
  // drives the left rocker at `rate` (rad/s) relative to the body for `seconds`, then holds it
  void move_left_rocker(double rate, double seconds) {
    const double dt = 0.001;
    for (int k = 0; k < static_cast<int>(std::lround(2.0 * seconds / dt)); ++k) {
      dJointSetHingeParam(rocker_joint(0), dParamVel, k * dt < seconds ? rate : 0.0);
      dJointSetHingeParam(rocker_joint(0), dParamFMax, 100.0);
      dWorldStep(ode.get(), dt);
    }
  }
};

TEST(DifferentialLinkage, TheRockersTurnOppositelyAndTheBodyPitchIsTheirMean) {
  BuiltRover r;
  ASSERT_NE(r.rover.diff_bar, nullptr);
  r.hold_right_rocker();
  r.move_left_rocker(0.5, 0.2);  // about 5.7 deg relative to the body
  const double ql = dJointGetHingeAngle(r.rocker_joint(0)), qr = dJointGetHingeAngle(r.rocker_joint(1));
  const double body_pitch = roll_pitch_yaw(r.rover.link_pose(0).rotation).y();
  const double mean = 0.5 * (r.rocker_pitch(0) + r.rocker_pitch(1));
  std::printf("differential: rockers %.4f / %.4f deg, body pitch %.4f deg, mean rocker pitch %.4f deg\n", ql / kDeg,
              qr / kDeg, body_pitch / kDeg, mean / kDeg);
  // not vacuous: the rocker really turned, the right one stayed level in the world and the body pitched
  EXPECT_GT(std::fabs(ql), 4.0 * kDeg);
  EXPECT_NEAR(r.rocker_pitch(1), 0.0, 1e-3 * kDeg);
  EXPECT_GT(std::fabs(body_pitch), 4.0 * kDeg);
  // the linkage is exact to first order in the angle: at 0.1 rad its second-order terms stay within 1 %
  EXPECT_NEAR(qr, -ql, 0.01 * std::fabs(ql));
  EXPECT_NEAR(body_pitch, mean, 0.01 * std::fabs(ql));
}

}  // namespace
}  // namespace mobmanip::sim::physics::test
