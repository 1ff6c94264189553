// The loads (physics/loads.cpp): joint reactions, motor torques, wheel contact forces and slip, checked
// against statics and the work-energy balance: a standing rover's wheels carry its weight, each arm joint
// carries the weight of the links beyond it and that weight's moment, the drive motors of a rover climbing a
// slope at constant speed supply m g sin(slope) r, and wheels spinning on ice slip.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mobmanip/constants.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/link_tree.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

const RoverModel& model() {
  static const RoverModel m = load_rover_model(source_path("urdf/rover.urdf"));
  return m;
}

WorldDescription ground_world(double slope_deg = 0.0, double mu = 1.0) {
  WorldDescription w =
      world_from_text("<physics dt=\"0.001\" iterations=\"10\"/>\n<contact mu=\"" + std::to_string(mu) + "\" mu2=\"" +
                          std::to_string(0.9 * mu) + "\"/>\n" + rover_line() + "\n<ground/>",
                      "loads.world");
  apply_world_override(w, "slope_deg", std::to_string(slope_deg));
  return w;
}

// the mean of f(state) over `seconds` of running `controller` after `settle` seconds
template <class F>
double mean_over(Simulation& sim, Controller& controller, double settle, double seconds, F f) {
  run_steps(sim, controller, settle, [](const RoverState&) {});
  double sum = 0.0;
  long n = 0;
  run_steps(sim, controller, seconds, [&](const RoverState& s) {
    sum += f(s);
    ++n;
  });
  return sum / static_cast<double>(n);
}

FixedCommand standing(const Simulation& sim) {
  FixedCommand c;
  c.command.arm_q = sim.state().arm_q;
  return c;
}

double total_mass() {
  return LinkTree(model()).total_mass();
}

TEST(Loads, TheWheelsOfAStandingRoverCarryItsWeight) {
  Simulation sim(ground_world(), model());
  FixedCommand stand = standing(sim);
  double left = 0.0, right = 0.0;
  const double sum = mean_over(sim, stand, 1.0, 1.0, [&](const RoverState& s) {
    double n = 0.0;
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      n += s.wheel_normal_force[i];
      EXPECT_NEAR(s.wheel_normal_force[i], s.wheel_contact_force[i].z(), 0.05 * s.wheel_normal_force[i] + 0.5);
    }
    left += s.wheel_normal_force[0] + s.wheel_normal_force[1] + s.wheel_normal_force[2];
    right += s.wheel_normal_force[3] + s.wheel_normal_force[4] + s.wheel_normal_force[5];
    return n;
  });
  const double weight = total_mass() * 9.81;
  EXPECT_NEAR(sum, weight, 0.01 * weight);          // Newton: the ground holds the rover up
  EXPECT_NEAR(left, right, 0.05 * (left + right));  // the rover is symmetric but for the arm's small offset
}

TEST(Loads, EachArmJointCarriesTheWeightBeyondIt) {
  Simulation sim(ground_world(), model());
  FixedCommand stand = standing(sim);
  run_steps(sim, stand, 2.0, [](const RoverState&) {});
  // the loads averaged over a second (the arm stands still: the pose at the end is the pose throughout)
  std::array<JointLoad, kLoadJointCount> mean{};
  long n = 0;
  run_steps(sim, stand, 1.0, [&](const RoverState& st) {
    for (std::size_t k = 0; k < mean.size(); ++k) {
      mean[k].present = st.joint_loads[k].present;
      mean[k].force += st.joint_loads[k].force;
      mean[k].torque += st.joint_loads[k].torque;
    }
    ++n;
  });
  const LinkTree tree(model());
  std::vector<Frame> pose(model().links.size());
  for (std::size_t l = 0; l < pose.size(); ++l) pose[l] = sim.link_pose(static_cast<int>(l));
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  ASSERT_EQ(model().arm_dof(), 5);
  for (int k = 0; k < model().arm_dof(); ++k) {
    JointLoad load = mean[static_cast<std::size_t>(static_cast<int>(LoadJoint::Arm1) + k)];
    load.force /= static_cast<double>(n);
    load.torque /= static_cast<double>(n);
    ASSERT_TRUE(load.present);
    const int child =
        model().joints[static_cast<std::size_t>(model().arm_joints[static_cast<std::size_t>(k)])].child_link;
    const CompositeInertial beyond = composite_inertial(tree, pose, tree.subtree(child));
    const Frame& at = pose[static_cast<std::size_t>(child)];  // the joint frame is the child's frame
    const Eigen::Vector3d force = at.rotation.transpose() * (-beyond.mass * g);
    const Eigen::Vector3d torque = at.rotation.transpose() * (beyond.com - at.translation).cross(-beyond.mass * g);
    SCOPED_TRACE("arm joint " + std::to_string(k + 1));
    EXPECT_LT((load.force - force).norm(), 0.02 * force.norm())
        << load.force.transpose() << " vs " << force.transpose();
    EXPECT_LT((load.torque - torque).norm(), 0.02 * torque.norm() + 0.01)
        << load.torque.transpose() << " vs " << torque.transpose();
  }
}

TEST(Loads, ClimbingMotorsSupplyTheSlopesPull) {
  // uphill along +x at constant speed: the motors' torques sum to m g sin(slope) r (rolling on rigid
  // ground loses nothing, the speed does not change)
  const double slope = 10.0 * kPi / 180.0, r = model().geometry.wheel_radius[1], v = 0.1;
  Simulation sim(ground_world(10.0), model());
  FixedCommand drive = standing(sim);
  drive.command.wheel_rate.fill(v / r);
  const double torque = mean_over(sim, drive, 3.0, 3.0, [](const RoverState& s) {
    double t = 0.0;
    for (double m : s.wheel_motor_torque) t += m;
    return t;
  });
  const double expected = total_mass() * 9.81 * std::sin(slope) * r;
  EXPECT_NEAR(torque, expected, 0.05 * expected);
}

TEST(Loads, RollingWheelsDoNotSlipAndSpinningOnesDo) {
  const double r = model().geometry.wheel_radius[1];
  for (const double mu : {1.0, 0.05}) {
    Simulation sim(ground_world(mu < 0.5 ? 15.0 : 0.0, mu), model());
    FixedCommand drive = standing(sim);
    drive.command.wheel_rate.fill(0.2 / r);
    const double slip = mean_over(sim, drive, 2.0, 2.0, [](const RoverState& s) { return s.wheel_slip[1]; });
    SCOPED_TRACE("mu " + std::to_string(mu));
    if (mu > 0.5)
      EXPECT_LT(std::fabs(slip), 0.02);
    else
      EXPECT_GT(slip, 0.5);  // on ice up a slope the wheels turn but the rover slides back
  }
}

TEST(Loads, AWheelInTheAirCarriesNothing) {
  Simulation sim(ground_world(), model());
  // the first state, before the rover lands: no contact, no load on any wheel
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    EXPECT_EQ(sim.state().wheel_normal_force[i], 0.0);
    EXPECT_EQ(sim.state().wheel_slip[i], 0.0);
  }
}

// The drive motors' torque-speed line (rover.no_load_speed, wheel_torque = the stall torque): commanded
// faster than they can go, all six wheels turn at the one rate w where the line's torque stall (1 - w / w0)
// times six balances the slope's pull m g sin(slope) r (rigid ground: no rolling loss), so
//   w = w0 (1 - m g sin(slope) r / (6 stall)),
// whatever the load on each wheel; on flat ground w0 itself. Without the line the wheels reach the command.
TEST(DriveMotorLine, WheelsSettleWhereTheLinesTorqueBalancesTheSlope) {
  const double r = model().geometry.wheel_radius[1], stall = 5.0, w0 = 6.0;
  for (const double slope_deg : {0.0, 15.0}) {
    WorldDescription w = ground_world(slope_deg);
    apply_world_override(w, "wheel_torque", std::to_string(stall));
    apply_world_override(w, "rover.no_load_speed", std::to_string(w0));
    Simulation sim(w, model());
    FixedCommand drive = standing(sim);
    drive.command.wheel_rate.fill(10.0);
    double torque = 0.0;
    const double rate = mean_over(sim, drive, 3.0, 1.0, [&](const RoverState& s) {
      double sum = 0.0;
      for (std::size_t i = 0; i < kWheelCount; ++i) {
        sum += s.wheel_rate[i];
        torque += s.wheel_motor_torque[i] / kWheelCount;
      }
      return sum / kWheelCount;
    });
    torque /= 1000.0;  // the mean over the 1000 steps of the second
    const double pull = total_mass() * 9.81 * std::sin(slope_deg * kPi / 180.0) * r;
    const double expected = w0 * (1.0 - pull / (6.0 * stall));
    SCOPED_TRACE("slope " + std::to_string(slope_deg) + " deg");
    EXPECT_NEAR(rate, expected, 0.03 * w0);
    // the motors give what the line allows at that rate (on flat ground, once at w0, nothing: the rover
    // coasts, its suspension's settling leaves the wheels up to 3 % above w0 without a torque to stop them)
    EXPECT_NEAR(torque, stall * std::max(0.0, 1.0 - rate / w0), 0.02 * stall);
  }
  Simulation free(ground_world(), model());  // no line: the 10 rad/s command is reached
  FixedCommand drive = standing(free);
  drive.command.wheel_rate.fill(10.0);
  const double rate = mean_over(free, drive, 3.0, 0.5, [](const RoverState& s) { return s.wheel_rate[1]; });
  EXPECT_NEAR(rate, 10.0, 0.1);
}

// a standing rover with force sensors (the <sensors> lines given)
WorldDescription sensor_world(const std::string& sensors) {
  return world_from_text("<physics dt=\"0.001\" iterations=\"10\"/>\n" + rover_line() + "\n<ground/>\n<sensors>\n" +
                             sensors + "\n</sensors>",
                         "forces.world");
}

TEST(ForceSensors, WithoutNoiseTheyReadTheLoads) {
  Simulation sim(sensor_world("<wheel_forces rate_hz=\"1000\"/>\n<force_torque rate_hz=\"1000\"/>"), model());
  FixedCommand stand = standing(sim);
  double weight_in_body_z = 0.0;
  long n = 0;
  run_steps(sim, stand, 1.5, [&](const RoverState& s) {
    const SensorReadings& r = *s.sensors;
    const JointLoad& wrist = s.joint_loads[static_cast<std::size_t>(static_cast<int>(LoadJoint::Arm1) + 4)];
    EXPECT_EQ(r.ft_force, wrist.force);  // the arm's last joint by default, exact without noise
    EXPECT_EQ(r.ft_torque, wrist.torque);
    for (std::size_t i = 0; i < kWheelCount; ++i)
      EXPECT_LT((s.body.rotation * r.wheel_force[i] - s.wheel_contact_force[i]).norm(), 1e-9);
    if (s.time >= 0.5) {
      for (const auto& f : r.wheel_force) weight_in_body_z += f.z();
      ++n;
    }
  });
  EXPECT_EQ(sim.sensors().wheel_force_sample.samples, 1501);
  const double weight = total_mass() * 9.81;
  EXPECT_NEAR(weight_in_body_z / static_cast<double>(n), weight, 0.01 * weight);  // the body stands level
}

TEST(ForceSensors, NoiseHasTheGivenSpreadAndTheSameSeedRepeatsIt) {
  const auto errors = [](const std::string& seed) {
    WorldDescription w =
        sensor_world("<force_torque joint=\"bogie_left\" rate_hz=\"100\" force_noise=\"2\" torque_noise=\"0.5\"/>");
    w.seed = std::stoull(seed);
    Simulation sim(w, model());
    FixedCommand stand = standing(sim);
    std::vector<double> e;
    run_steps(sim, stand, 2.0, [&](const RoverState& s) {
      const JointLoad& l = s.joint_loads[static_cast<std::size_t>(LoadJoint::BogieLeft)];
      if (s.sensors->force_torque_sample.time != s.time) return;  // a sample step
      for (int a = 0; a < 3; ++a) {
        e.push_back(s.sensors->ft_force[a] - l.force[a]);
        e.push_back((s.sensors->ft_torque[a] - l.torque[a]) * 4.0);  // scaled to the force's sigma
      }
    });
    return e;
  };
  const std::vector<double> a = errors("3"), b = errors("3"), c = errors("4");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double sum = 0.0, sq = 0.0;
  for (double x : a) {
    sum += x;
    sq += x * x;
  }
  const double n = static_cast<double>(a.size()), mean = sum / n;
  ASSERT_GT(n, 1000.0);                                     // 201 samples x 6 axes
  EXPECT_NEAR(std::sqrt(sq / n - mean * mean), 2.0, 0.15);  // sigma 2 N (and 0.5 N m x 4)
  EXPECT_NEAR(mean, 0.0, 0.2);
}

TEST(ForceSensors, AJointThatIsNotALoadJointIsAnErrorAtItsLine) {
  try {
    Simulation sim(sensor_world("<force_torque joint=\"arm_9\"/>"), model());
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("forces.world:6: attribute 'joint' of <force_torque>: 'arm_9' is not a load joint"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("arm_5"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace mobmanip::sim::test
