// Wheels that hold (physics/actuators.cpp brakes, physics/contacts.cpp hold): a rover standing with its
// wheels commanded to zero does not creep on a 20 deg slope or on flat ground, while a slope steeper than
// its friction allows (tan(slope) > mu) still makes it slide; with the brakes off it creeps as before.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

const RoverModel& model() {
  static const RoverModel m = load_rover_model(source_path("urdf/rover.urdf"));
  return m;
}

// how far (m) the body moves between `from` and `to` seconds of standing with the wheels at 0 rad/s
double creep(double slope_deg, double brake_gain, double mu = 1.0, double from = 2.0, double to = 32.0) {
  WorldDescription w =
      world_from_text("<physics dt=\"0.001\" iterations=\"10\"/>\n<contact mu=\"" + std::to_string(mu) + "\" mu2=\"" +
                          std::to_string(0.9 * mu) + "\"/>\n" + rover_line() + "\n<ground/>",
                      "hold.world");
  apply_world_override(w, "slope_deg", std::to_string(slope_deg));
  apply_world_override(w, "rover.brake_gain", std::to_string(brake_gain));
  Simulation sim(w, model());
  FixedCommand stand;
  stand.command.arm_q = sim.state().arm_q;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  run_steps(sim, stand, from, [](const RoverState&) {});
  start = sim.state().body.translation;
  run_steps(sim, stand, to - from, [](const RoverState&) {});
  return (sim.state().body.translation - start).norm();
}

TEST(Brakes, HoldTheRoverOnATwentyDegreeSlope) {
  EXPECT_LT(creep(20.0, 20.0), 1e-3);  // < 1 mm in 30 s
}

TEST(Brakes, HoldTheRoverOnFlatGround) {
  EXPECT_LT(creep(0.0, 20.0), 1e-4);
}

TEST(Brakes, OffTheRoverCreeps) {
  // the plain zero-velocity motors: the iterative solver's residual integrates into a drift
  EXPECT_GT(creep(20.0, 0.0), 0.02);
}

TEST(Brakes, CannotHoldBeyondTheFrictionCone) {
  // 35 deg with mu = 0.5: tan 35 = 0.70 > 0.5, friction cannot hold what the brakes hold
  EXPECT_GT(creep(35.0, 20.0, 0.5, 1.0, 4.0), 0.1);
}

}  // namespace
}  // namespace mobmanip::sim::test
