// Physics validation of the simulated rover against the kinematic models of libmobmanip and against
// geometry: flat-ground twist (inverse wheel model), ICR circle, rocker differential, stairs, rocks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "mobmanip/icr.hpp"
#include "mobmanip/rocker_bogie.hpp"
#include "mobmanip/sim/error.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

// Flat ground: the wheel commands of the inverse model for (vx, omega) give the body that twist, at the
// default step and at the largest step the world files accept (kMaxDt), where the body stays level too.
class FlatTwist : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(FlatTwist, MeasuredTwistMatchesInverseWheelModelWithin3Percent) {
  const auto [vx, omega, dt] = GetParam();
  const WorldDescription world =
      world_from_text("<physics dt=\"" + std::to_string(dt) + "\"/>" + rover_line() + "<ground/>");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  const RockerBogieModel wheels(sim.model().geometry);
  const WheelCommand w = wheel_commands_from_twist(wheels, Eigen::Vector3d(vx, 0.0, omega));
  ASSERT_TRUE(w.ok()) << to_string(w.status);
  FixedCommand ctl;
  ctl.command.arm_q = sim.state().arm_q;
  for (int i = 0; i < kWheelCount; ++i)
    ctl.command.steer[static_cast<std::size_t>(i)] = w.steering[static_cast<std::size_t>(i)];
  run_steps(sim, ctl, 1.0, [](const RoverState&) {});  // steer first, wheels still
  for (int i = 0; i < kWheelCount; ++i)
    ctl.command.wheel_rate[static_cast<std::size_t>(i)] = w.rate[static_cast<std::size_t>(i)];
  run_steps(sim, ctl, 1.5, [](const RoverState&) {});  // accelerate to steady state
  // average the body twist over 2 s: displacement in the body frame at the start, heading change
  const RoverState s0 = sim.state();
  const double t0 = s0.time;
  double forward = 0.0, lateral = 0.0, yaw_change = 0.0, prev_yaw = s0.yaw;
  Eigen::Vector2d prev = s0.body.translation.head<2>();
  double max_tilt = 0.0;
  run_steps(sim, ctl, 2.0, [&](const RoverState& s) {
    max_tilt = std::max({max_tilt, std::fabs(s.roll), std::fabs(s.pitch)});
    const Eigen::Vector2d d = s.body.translation.head<2>() - prev;
    const double h = 0.5 * (s.yaw + prev_yaw);
    forward += std::cos(h) * d.x() + std::sin(h) * d.y();
    lateral += -std::sin(h) * d.x() + std::cos(h) * d.y();
    yaw_change += wrap(s.yaw - prev_yaw);
    prev = s.body.translation.head<2>();
    prev_yaw = s.yaw;
  });
  const double T = sim.state().time - t0;
  const double vx_meas = forward / T, vy_meas = lateral / T, omega_meas = yaw_change / T;
  if (vx != 0.0)
    EXPECT_NEAR(vx_meas, vx, 0.03 * std::fabs(vx)) << "vx";
  else
    EXPECT_NEAR(vx_meas, 0.0, 0.005);
  if (omega != 0.0)
    EXPECT_NEAR(omega_meas, omega, 0.03 * std::fabs(omega)) << "omega";
  else
    EXPECT_NEAR(omega_meas, 0.0, 0.005);
  EXPECT_NEAR(vy_meas, 0.0, 0.03 * (std::fabs(vx) + 0.5 * std::fabs(omega)));
  EXPECT_LT(max_tilt, 0.5 * kDeg) << "flat ground, dt " << dt;
  std::printf("twist (%.2f, %.2f) at dt %.4f s: measured vx %.4f m/s, vy %.4f m/s, omega %.4f rad/s, tilt %.3f deg\n",
              vx, omega, dt, vx_meas, vy_meas, omega_meas, max_tilt / kDeg);
}

INSTANTIATE_TEST_SUITE_P(Twists, FlatTwist,
                         ::testing::Values(std::make_tuple(0.3, 0.0, 0.001), std::make_tuple(0.25, 0.3, 0.001),
                                           std::make_tuple(0.3, -0.3, 0.001), std::make_tuple(0.0, 0.5, 0.001),
                                           std::make_tuple(0.3, 0.0, kMaxDt), std::make_tuple(0.25, 0.3, kMaxDt),
                                           std::make_tuple(0.0, 0.5, kMaxDt)));

// ICR: driving to a goal point stays on the circle solve_icr plans from the start pose, and arrives.
TEST(Icr, DriveToGoalStaysOnPlannedCircleAndArrives) {
  const Eigen::Vector2d goal(2.2, 1.2);
  const WorldDescription world = world_from_text(
      rover_line("speed=\"0.25\"") + "<ground/><mission><drive_to position=\"2.2 1.2\" tolerance=\"0.02\"/></mission>");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  MissionController ctl;
  ctl.start(sim.model(), sim.world());
  const RoverState& s0 = sim.state();
  const IcrSolution plan = solve_icr(Eigen::Vector3d(s0.body.translation.x(), s0.body.translation.y(), s0.yaw), goal);
  ASSERT_EQ(plan.status, IcrStatus::Arc);
  const double R = std::fabs(plan.radius);
  double worst = 0.0;
  run_steps(sim, ctl, 25.0, [&](const RoverState& s) {
    worst = std::max(worst, std::fabs((s.body.translation.head<2>() - plan.centre).norm() - R));
  });
  ASSERT_TRUE(ctl.finished());
  EXPECT_LT(worst, 0.02 * R) << "radius " << R;
  std::printf("icr: radius %.3f m, largest deviation %.4f m (%.2f %%), arrival error %.4f m\n", R, worst,
              100.0 * worst / R, (sim.state().body.translation.head<2>() - goal).norm());
  EXPECT_LT((sim.state().body.translation.head<2>() - goal).norm(), 0.05);
  ASSERT_EQ(ctl.goals().size(), 1u);
  EXPECT_TRUE(ctl.goals()[0].reached);
}

// The differential: with the left bogie's wheels on a 10 cm block and the rear wheel on the ground, the left
// rocker turns; the body pitch is the mean of the two rockers' pitch angles (the URDF mimic, -1).
TEST(Differential, BodyPitchIsMeanRockerPitchWithLeftBogieOnBlock) {
  // brakes off: the wheels roll as the suspension settles onto the block (a braked rover dropped there can
  // keep a wheel in the air, its wheels held where they landed)
  const WorldDescription world = world_from_text(rover_line("position=\"0 0 0.12\" brake_gain=\"0\"") +
                                                 "<ground/><box position=\"0.25 0.35 0.05\" size=\"0.6 0.3 0.1\"/>");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  FixedCommand ctl;
  ctl.command.arm_q = sim.state().arm_q;
  const RoverModel& m = sim.model();
  const int left = m.joints[static_cast<std::size_t>(m.rocker_joints[0])].child_link;
  const int right = m.joints[static_cast<std::size_t>(m.rocker_joints[1])].child_link;
  double worst = 0.0;
  run_steps(sim, ctl, 3.0, [&](const RoverState& s) {
    if (s.time < 1.0) return;  // dropped onto the block: let it settle
    const double pl = roll_pitch_yaw(sim.link_pose(left).rotation).y();
    const double pr = roll_pitch_yaw(sim.link_pose(right).rotation).y();
    worst = std::max(worst, std::fabs(s.pitch - 0.5 * (pl + pr)));
  });
  const RoverState& s = sim.state();
  // not vacuous: the rockers really turned, oppositely, and the body pitched
  EXPECT_GT(std::fabs(s.rocker[0]), 3.0 * kDeg);
  EXPECT_NEAR(s.rocker[0], -s.rocker[1], 0.5 * kDeg);
  EXPECT_GT(std::fabs(s.pitch), 1.5 * kDeg);
  EXPECT_LT(worst, 0.5 * kDeg);
  std::printf("differential: rockers %.3f / %.3f deg, body pitch %.3f deg, largest |pitch - mean| %.4f deg\n",
              s.rocker[0] / kDeg, s.rocker[1] / kDeg, s.pitch / kDeg, worst / kDeg);
  EXPECT_TRUE(s.wheel_contact[0] && s.wheel_contact[1] && s.wheel_contact[2]);
}

// The same while driving the left wheels over the block.
TEST(Differential, HoldsWhileDrivingOneSideOverABlock) {
  RunOptions o;
  o.world_path =
      temp_file("block.world", "<world name=\"block\" duration=\"16\"><rover urdf=\"" + source_path("urdf/rover.urdf") +
                                   "\"/><ground/><box position=\"1.5 0.35 0.05\" size=\"0.6 0.3 0.1\"/>"
                                   "<mission><drive_to position=\"3.5 0\" tolerance=\"0.05\"/></mission></world>");
  const RunSummary s = run_simulation(o);
  EXPECT_EQ(s.outcome, Outcome::Completed);
  EXPECT_GT(s.max_roll_deg, 3.0);  // the block was really under the left wheels
  EXPECT_LT(s.max_differential_error_deg, 0.5);
  std::printf("differential while driving: max roll %.2f deg, largest |pitch - mean| %.4f deg\n", s.max_roll_deg,
              s.max_differential_error_deg);
}

// runs a shipped world whose mission has one goal; the mission must complete and reach it
RunSummary run_shipped_world(const std::string& name) {
  RunOptions o;
  o.world_path = source_path("worlds/" + name + ".world");
  const RunSummary s = run_simulation(o);
  EXPECT_EQ(s.outcome, Outcome::Completed) << name;
  EXPECT_EQ(s.goals.size(), 1u) << name;
  EXPECT_TRUE(!s.goals.empty() && s.goals[0].reached) << name;
  std::printf("%s: max roll %.2f deg, max pitch %.2f deg, min force angle %.3f rad, rtf %.1f\n", name.c_str(),
              s.max_roll_deg, s.max_pitch_deg, s.min_stability_margin, s.real_time_factor);
  return s;
}

// stairs.world: steps of at least 0.75 wheel diameters are climbed without tipping.
TEST(Worlds, StairsAreClimbed) {
  const WorldDescription world = load_world(source_path("worlds/stairs.world"));
  ASSERT_EQ(world.stairs.size(), 1u);
  const RoverModel model = load_rover_model(world.rover.urdf);
  EXPECT_GE(world.stairs[0].rise, 0.75 * 2.0 * model.geometry.wheel_radius[0]);
  const RunSummary s = run_shipped_world("stairs");
  // on the landing: the body is as high above it as it stood above the ground at the start
  const double top = world.stairs[0].steps * world.stairs[0].rise;
  const RoverState start = Simulation(world, model).state();
  EXPECT_NEAR(s.final_z - top, start.body.translation.z() - world.rover.clearance, 0.02);
  EXPECT_GT(s.max_pitch_deg, 5.0);  // it did climb
  EXPECT_LT(s.max_pitch_deg, world.outcome.tip_angle / kDeg);
  EXPECT_GT(s.min_stability_margin, 0.0);
}

// rocks.world (Fig. 11): the rock field is crossed.
TEST(Worlds, RockFieldIsTraversed) {
  const RunSummary s = run_shipped_world("rocks");
  EXPECT_GT(s.final_x, 9.9);
  EXPECT_GT(s.max_roll_deg + s.max_pitch_deg, 1.0);  // the rocks were felt
  EXPECT_LT(s.max_differential_error_deg, 0.5);
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

// Determinism in one process: a second run of the same world follows the first exactly.
TEST(Determinism, SameWorldTwiceInOneProcessGivesTheSameState) {
  WorldDescription world = load_world(source_path("worlds/rocks.world"));
  const RoverModel model = load_rover_model(world.rover.urdf);
  auto run = [&]() {
    Simulation sim(world, model);
    MissionController ctl;
    ctl.start(sim.model(), sim.world());
    run_steps(sim, ctl, 4.0, [](const RoverState&) {});
    return sim.state();
  };
  const RoverState a = run(), b = run();
  EXPECT_EQ(a.body.translation, b.body.translation);
  EXPECT_EQ(a.body.rotation, b.body.rotation);
  EXPECT_EQ(a.arm_q, b.arm_q);
}

// Two Simulations stepped in turn (as vectorised environments do) each follow their solo run exactly,
// although quickstep draws from ODE's one process-wide random generator.
TEST(Determinism, SimulationsSteppedInTurnEachFollowTheirSoloRun) {
  const WorldDescription first = load_world(source_path("worlds/rocks.world"));
  WorldDescription second = first;
  second.seed = first.seed + 1;
  const RoverModel model = load_rover_model(first.rover.urdf);
  auto solo = [&](const WorldDescription& world) {
    Simulation sim(world, model);
    MissionController ctl;
    ctl.start(sim.model(), sim.world());
    run_steps(sim, ctl, 3.0, [](const RoverState&) {});
    return sim.state();
  };
  const RoverState a = solo(first), b = solo(second);
  Simulation sa(first, model), sb(second, model);
  MissionController ca, cb;
  ca.start(sa.model(), sa.world());
  cb.start(sb.model(), sb.world());
  ControlLoop la(sa, ca), lb(sb, cb);
  while (sa.state().time < a.time - 1e-9) {
    la.step();
    lb.step();
  }
  EXPECT_EQ(sa.state().body.translation, a.body.translation);
  EXPECT_EQ(sb.state().body.translation, b.body.translation);
  EXPECT_NE(a.body.translation, b.body.translation);
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

RunSummary run_text_world(const std::string& name, const std::string& body) {
  RunOptions o;
  o.world_path = temp_file(name, "<world name=\"" + name + "\" duration=\"20\"><rover urdf=\"" +
                                     source_path("urdf/rover.urdf") + "\"" + body + "</world>");
  return run_simulation(o);
}

// Outcomes: a rover spawned on its side has tipped over; one driving into a wall is stuck.
TEST(Outcomes, RoverOnItsSideHasTippedOver) {
  const RunSummary s = run_text_world("side.world",
                                      " position=\"0 0 0.3\" rpy_deg=\"85 0 0\"/><ground/>"
                                      "<mission><drive_to position=\"3 0\"/></mission>");
  EXPECT_EQ(s.outcome, Outcome::TippedOver);
  EXPECT_GT(s.max_roll_deg, 60.0);
}

TEST(Outcomes, RoverDrivingIntoAWallIsStuck) {
  const RunSummary s = run_text_world("wall.world",
                                      "/><ground/><box position=\"1.2 0 0.5\" size=\"0.3 3 1\"/>"
                                      "<outcome stuck_time=\"3\"/><mission><drive_to position=\"4 0\"/></mission>");
  EXPECT_EQ(s.outcome, Outcome::Stuck);
  EXPECT_LT(s.final_x, 1.0);
  EXPECT_LT(s.sim_time_s, 15.0);
}

// Outcomes at their thresholds. Each run is a world file from text with a test controller and a duration.
RunSummary run_with(const std::string& name, const std::string& body, double duration, Controller& controller) {
  RunOptions o;
  o.world_path = temp_file(
      name, "<world name=\"" + name + "\"><rover urdf=\"" + source_path("urdf/rover.urdf") + "\"" + body + "</world>");
  o.duration = duration;
  o.controller = &controller;
  return run_simulation(o);
}

// Holds the rover still (wheels stopped, steering straight, the arm where it spawned); with a target for
// arm joint 1 the servo turns that joint towards it. Never finishes, never drives.
class HoldStill : public Controller {
 public:
  explicit HoldStill(double q1_target = std::numeric_limits<double>::quiet_NaN()) : q1_target_(q1_target) {}
  void update(const RoverState& s, RoverCommand& c) override {
    if (!started_) {
      c = RoverCommand{};
      c.arm_q = s.arm_q;
      if (std::isfinite(q1_target_)) c.arm_q[0] = q1_target_;
      started_ = true;
    }
  }

 private:
  double q1_target_;
  bool started_ = false;
};

// tipped_over just beyond tip_angle and not just below, for roll and pitch of either sign, at the default
// angle (60 deg) and at one from the file. Spawned 1 m above the ground the rover falls freely for the
// 0.2 s of the run, and in free fall no torque turns it: its attitude stays the spawn's.
TEST(Outcomes, TippedOverJustBeyondTheTipAngleAndNotJustBelow) {
  for (const auto& [outcome, tip_deg] :
       {std::pair<std::string, double>{"", 60.0}, {"<outcome tip_angle_deg=\"35\"/>", 35.0}}) {
    for (const int axis : {0, 1}) {
      for (const double angle : {tip_deg - 3.0, tip_deg + 3.0, -(tip_deg - 3.0), -(tip_deg + 3.0)}) {
        const std::string a = std::to_string(angle);
        const std::string rpy = axis == 0 ? a + " 0 0" : "0 " + a + " 0";
        HoldStill ctl;
        const RunSummary s =
            run_with("tip.world", " position=\"0 0 1\" rpy_deg=\"" + rpy + "\"/><ground/>" + outcome, 0.2, ctl);
        const double felt = axis == 0 ? s.max_roll_deg : s.max_pitch_deg;
        if (std::fabs(angle) > tip_deg) {
          EXPECT_EQ(s.outcome, Outcome::TippedOver) << rpy << ", tip " << tip_deg;
          EXPECT_EQ(s.steps, 1) << "the spawn attitude is beyond the limit: the first step ends the run";
        } else {
          EXPECT_EQ(s.outcome, Outcome::Completed) << rpy << ", tip " << tip_deg;  // no mission: the duration ran out
          EXPECT_EQ(s.steps, 200);
          EXPECT_NEAR(felt, std::fabs(angle), 0.1) << rpy << ": the rover stayed just below the limit";
        }
      }
    }
  }
}

// Drives straight ahead at 0.3 m/s (the inverse wheel model) and records the body position at every
// control step.
class DriveAndRecord : public Controller {
 public:
  std::vector<std::pair<double, Eigen::Vector2d>> track;
  void start(const RoverModel& model, const WorldDescription&) override {
    wheels_ = wheel_commands_from_twist(RockerBogieModel(model.geometry), Eigen::Vector3d(0.3, 0.0, 0.0));
  }
  void update(const RoverState& s, RoverCommand& c) override {
    if (track.empty()) c.arm_q = s.arm_q;
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      c.wheel_rate[i] = wheels_.rate[i];
      c.steer[i] = wheels_.steering[i];
    }
    track.emplace_back(s.time, s.body.translation.head<2>());
  }
  bool driving() const override { return true; }

 private:
  WheelCommand wheels_;
};

// stuck: declared stuck_time after the rover last made progress (moved more than stuck_distance), not
// before and not much later. Progress stopped at the last time the body was more than stuck_distance from
// where it ends; the detector restarts its clock whenever the body has moved stuck_distance, and at
// 0.3 m/s the last such restart is within stuck_distance / 0.3 m/s of that moment.
TEST(Outcomes, StuckDeclaredStuckTimeAfterProgressStopped) {
  const double stuck_time = 3.0, stuck_distance = 0.02;
  DriveAndRecord ctl;
  const RunSummary s =
      run_with("wall.world",
               "/><ground/><box position=\"3.2 0 0.5\" size=\"0.3 3 1\"/><outcome stuck_time=\"" +
                   std::to_string(stuck_time) + "\" stuck_distance=\"" + std::to_string(stuck_distance) + "\"/>",
               20.0, ctl);
  ASSERT_EQ(s.outcome, Outcome::Stuck);
  ASSERT_FALSE(ctl.track.empty());
  const Eigen::Vector2d end = ctl.track.back().second;
  double stopped = 0.0;
  for (const auto& [t, p] : ctl.track)
    if ((p - end).norm() > stuck_distance) stopped = t;
  std::printf("stuck: progress stopped at %.3f s at x = %.3f m, declared at %.3f s (stuck_time %.1f s)\n", stopped,
              end.x(), s.sim_time_s, stuck_time);
  EXPECT_GT(stopped, 5.0);  // it drove 2 m before it met the wall
  EXPECT_GT(end.x(), 1.5);
  const double control_period = 0.01;  // the track's resolution
  EXPECT_GE(s.sim_time_s - stopped, stuck_time - control_period);
  EXPECT_LE(s.sim_time_s - stopped, stuck_time + stuck_distance / 0.3 + 2 * control_period);
}

// diverged: a body faster than max_linear_speed. In free fall from 2 m above the ground every body falls at
// g t, so a limit L is passed at t = L / g: a limit 3 % below the speed reached at the end of the run ends
// it there, one 3 % above lets it run to its end.
TEST(Outcomes, DivergedJustAboveTheLinearSpeedLimitAndNotBelow) {
  const double g = 9.81, duration = 0.4, dt = 0.001;
  for (const double f : {0.97, 1.03}) {
    const double limit = f * g * duration;
    HoldStill ctl;
    const RunSummary s = run_with(
        "fall.world", " position=\"0 0 2\"/><ground/><outcome max_linear_speed=\"" + std::to_string(limit) + "\"/>",
        duration, ctl);
    if (f < 1.0) {
      EXPECT_EQ(s.outcome, Outcome::Diverged) << "limit " << limit << " m/s";
      EXPECT_NEAR(s.sim_time_s, limit / g, 2 * dt);
    } else {
      EXPECT_EQ(s.outcome, Outcome::Completed) << "limit " << limit << " m/s";  // no mission: the duration ran out
      EXPECT_NEAR(s.sim_time_s, duration, 1e-9);
    }
  }
}

// diverged: a body (not a wheel) turning faster than max_angular_speed. In free fall the rover is at rest
// but for arm joint 1, servoed towards a target 2.5 rad away (and the chassis turning back against it).
// The second method: the same run stepped here through the run's control loop, its bodies' fastest
// turn read from the simulation after every step. A limit 3 % below that peak ends the run at the first
// step beyond it; one 3 % above lets it run to its end.
TEST(Outcomes, DivergedJustAboveTheAngularSpeedLimitAndNotBelow) {
  const double duration = 0.5;
  const std::string body = " position=\"0 0 2\"/><ground/>";
  std::vector<double> fastest;  // rad/s after each step
  {
    const WorldDescription world =
        parse_world("<world><rover urdf=\"" + source_path("urdf/rover.urdf") + "\"" + body + "</world>",
                    source_path("worlds/spin.world"));
    Simulation sim(world, load_rover_model(world.rover.urdf));
    HoldStill ctl(2.5);
    ctl.start(sim.model(), sim.world());
    run_steps(sim, ctl, duration, [&](const RoverState&) {
      double lin = 0.0, ang = 0.0;
      sim.max_speeds(lin, ang);
      fastest.push_back(ang);
    });
  }
  ASSERT_EQ(fastest.size(), 500u);
  const double peak = *std::max_element(fastest.begin(), fastest.end());
  ASSERT_GT(peak, 1.0);  // the arm turns (its joint limit is 1.5 rad/s)
  for (const double f : {0.97, 1.03}) {
    const double limit = f * peak;
    HoldStill ctl(2.5);
    const RunSummary s =
        run_with("spin.world", body + "<outcome max_angular_speed=\"" + std::to_string(limit) + "\"/>", duration, ctl);
    if (f < 1.0) {
      const auto first = std::find_if(fastest.begin(), fastest.end(), [&](double w) { return w > limit; });
      EXPECT_EQ(s.outcome, Outcome::Diverged) << "limit " << limit << " rad/s";
      EXPECT_EQ(s.steps, first - fastest.begin() + 1) << "limit " << limit << " rad/s";
    } else {
      EXPECT_EQ(s.outcome, Outcome::Completed) << "limit " << limit << " rad/s";  // no mission: the duration ran out
      EXPECT_EQ(s.steps, 500);
    }
  }
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

// the angle (rad) of a link relative to the chassis, from the link poses (not the joint read-out)
double relative_angle(const Simulation& sim, int link) {
  const Eigen::Matrix3d r = sim.link_pose(0).rotation.transpose() * sim.link_pose(link).rotation;
  return Eigen::AngleAxisd(r).angle();
}

// --set suspension.locked=1: over rocks.world the rockers and bogies stay at their spawn angles (the free
// rover's rockers turn by degrees on the same rocks).
TEST(SetKeys, LockedSuspensionHoldsTheRockersOnRocks) {
  double free_worst = 0.0, locked_worst = 0.0, locked_felt = 0.0, locked_x = 0.0;
  for (const bool locked : {false, true}) {
    WorldDescription world = load_world(source_path("worlds/rocks.world"));
    apply_world_override(world, "suspension.locked", locked ? "1" : "0");
    Simulation sim(world, load_rover_model(world.rover.urdf));
    const RoverModel& m = sim.model();
    std::vector<int> links;
    for (int j : {m.rocker_joints[0], m.rocker_joints[1], m.bogie_joints[0], m.bogie_joints[1]})
      links.push_back(m.joints[static_cast<std::size_t>(j)].child_link);
    MissionController ctl;
    ctl.start(sim.model(), sim.world());
    double worst = 0.0, felt = 0.0;
    run_steps(sim, ctl, 14.0, [&](const RoverState& s) {
      for (std::size_t k = 0; k < 2; ++k) worst = std::max(worst, relative_angle(sim, links[k]));
      for (std::size_t k = 2; k < 4; ++k) worst = std::max(worst, relative_angle(sim, links[k]));
      felt = std::max(felt, std::max(std::fabs(s.roll), std::fabs(s.pitch)));
    });
    (locked ? locked_worst : free_worst) = worst;
    if (locked) {
      locked_felt = felt;
      locked_x = sim.state().body.translation.x();
      EXPECT_DOUBLE_EQ(sim.state().rocker[0], 0.0);
    }
  }
  std::printf("suspension: largest rocker/bogie angle %.3f deg free, %.4f deg locked; locked body tilt %.2f deg\n",
              free_worst / kDeg, locked_worst / kDeg, locked_felt / kDeg);
  EXPECT_GT(free_worst, 2.0 * kDeg);    // not vacuous: the free suspension works on these rocks
  EXPECT_LT(locked_worst, 0.2 * kDeg);  // the locked one does not move
  EXPECT_GT(locked_felt, 1.0 * kDeg);   // the locked rover met the rocks (its body tilts instead)
  EXPECT_GT(locked_x, 2.5);
  WorldDescription w = load_world(source_path("worlds/rocks.world"));
  EXPECT_THROW(apply_world_override(w, "suspension.locked", "0.5"), InputError);
  EXPECT_THROW(apply_world_override(w, "suspension.locked", "2"), InputError);
}

// --set slope_deg=10: a rover standing on flat ground with gravity tilted by 10 deg reports the attitude
// it would have on a 10 deg slope: facing uphill its nose is up by 10 deg (pitch -10 deg: positive pitch
// turns the nose down), across the slope its left side is up (roll +10 deg), and it does not slide
// (mu = 1 > tan 10 deg).
TEST(SetKeys, SlopeTiltsGravityAndTheReportedAttitude) {
  struct Case {
    const char* dir;
    double roll_deg, pitch_deg;
  };
  for (const Case& c : {Case{"0", 0.0, -10.0}, Case{"90", 10.0, 0.0}, Case{"180", 0.0, 10.0}}) {
    WorldDescription world = world_from_text(rover_line() + "<ground/>");
    apply_world_override(world, "slope_deg", "10");
    apply_world_override(world, "slope_dir_deg", c.dir);
    Simulation sim(world, load_rover_model(world.rover.urdf));
    FixedCommand ctl;
    ctl.command.arm_q = sim.state().arm_q;
    run_steps(sim, ctl, 0.5, [](const RoverState&) {});
    const Eigen::Vector3d p0 = sim.state().body.translation;
    run_steps(sim, ctl, 1.5, [](const RoverState&) {});
    const RoverState& s = sim.state();
    EXPECT_NEAR(s.pitch / kDeg, c.pitch_deg, 0.3) << "slope_dir_deg " << c.dir;
    EXPECT_NEAR(s.roll / kDeg, c.roll_deg, 0.3) << "slope_dir_deg " << c.dir;
    EXPECT_NEAR(s.yaw, 0.0, 0.01);                      // the heading on the ground barely changes
    EXPECT_LT((s.body.translation - p0).norm(), 0.01);  // standing, not sliding
    std::printf("slope 10 deg towards %s deg: roll %.3f pitch %.3f deg\n", c.dir, s.roll / kDeg, s.pitch / kDeg);
  }
  // the tilted gravity keeps its magnitude and points downhill
  WorldDescription w = world_from_text(rover_line() + "<ground/>");
  apply_world_override(w, "slope_deg", "10");
  const Eigen::Vector3d g = effective_gravity(w.physics);
  EXPECT_NEAR(g.norm(), 9.81, 1e-12);
  EXPECT_NEAR(g.x(), -9.81 * std::sin(10.0 * kDeg), 1e-9);
  EXPECT_NEAR(g.z(), -9.81 * std::cos(10.0 * kDeg), 1e-9);
  EXPECT_THROW(apply_world_override(w, "slope_deg", "95"), InputError);
}

}  // namespace
}  // namespace mobmanip::sim::test
