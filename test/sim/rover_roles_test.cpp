// Tests of the rover's roles (<mobmanip_rover>, docs/robot.md "Roles"): free names give the same rover as
// the conventional ones, a rover without an arm simulates, and every bad role is one line naming its line.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/telemetry.hpp"
#include "sim_test_util.hpp"
#include "urdf_test_util.hpp"

namespace mobmanip::sim {
namespace {

using RoverRoles = test::UrdfFileTest;

/// Every link and joint of urdf/rover.urdf given a new name (quoted, so "wheel_1" and "wheel_1_joint" stay
/// apart).
const std::vector<std::pair<std::string, std::string>>& new_names() {
  static const std::vector<std::pair<std::string, std::string>> names = [] {
    std::vector<std::pair<std::string, std::string>> n = {
        {"base_link", "chassis"},     {"rocker_left", "rl"},      {"rocker_right", "rr"},
        {"bogie_left", "bl"},         {"bogie_right", "br"},      {"arm_base", "shoulder"},
        {"tool", "gripper"},          {"tool_joint", "grip"},     {"rocker_left_joint", "dl"},
        {"rocker_right_joint", "dr"}, {"bogie_left_joint", "pl"}, {"bogie_right_joint", "pr"},
        {"arm_mount_joint", "mount"}};
    for (int i = 1; i <= 6; ++i) {
      const std::string k = std::to_string(i);
      n.emplace_back("wheel_" + k, "w" + k);
      n.emplace_back("wheel_" + k + "_joint", "drive" + k);
      n.emplace_back("steer_" + k, "s" + k);
      n.emplace_back("steer_" + k + "_joint", "turn" + k);
    }
    for (int i = 1; i <= 5; ++i) {
      n.emplace_back("arm_link_" + std::to_string(i), "seg" + std::to_string(i));
      n.emplace_back("arm_joint_" + std::to_string(i), "axis" + std::to_string(i));
    }
    return n;
  }();
  return names;
}

/// The roles of the renamed rover; `arm` false leaves the <arm> out, `extra` goes inside the element.
std::string renamed_roles(bool arm = true, const std::string& extra = "") {
  std::string r = "<mobmanip_rover version=\"1\">\n";
  for (int i = 1; i <= 6; ++i) {
    const std::string k = std::to_string(i);
    const bool corner = i != 2 && i != 5;
    r += "  <wheel number=\"" + k + "\" joint=\"drive" + k + "\"" + (corner ? " steer=\"turn" + k + "\"" : "") + "/>\n";
  }
  r += "  <rocker side=\"left\" joint=\"dl\"/>\n  <rocker side=\"right\" joint=\"dr\"/>\n";
  r += "  <bogie side=\"left\" joint=\"pl\"/>\n  <bogie side=\"right\" joint=\"pr\"/>\n";
  r += "  <differential joint=\"dr\"/>\n";
  if (arm) {
    r += "  <arm base=\"shoulder\" tool=\"gripper\">\n";
    for (int i = 1; i <= 5; ++i) r += "    <joint name=\"axis" + std::to_string(i) + "\"/>\n";
    r += "  </arm>\n";
  }
  return r + extra + "</mobmanip_rover>\n";
}

/// `urdf` with the roles element `roles` before </robot>.
std::string with_roles(const std::string& urdf, const std::string& roles) {
  const std::size_t end = urdf.rfind("</robot>");
  return urdf.substr(0, end) + roles + urdf.substr(end);
}

/// `urdf` without its <mobmanip_rover> element: the conventional names apply.
std::string without_roles(const std::string& urdf) {
  static const std::regex roles(R"re(<mobmanip_rover[\s\S]*?</mobmanip_rover>\n?)re");
  return std::regex_replace(urdf, roles, "");
}

/// `urdf` (without roles) with every link and joint renamed.
std::string renamed(std::string urdf) {
  urdf = without_roles(urdf);
  for (const auto& [from, to] : new_names())
    urdf = test::UrdfFileTest::replace_all(urdf, "\"" + from + "\"", "\"" + to + "\"");
  return urdf;
}

/// urdf/rover.urdf without its arm: the links and joints from arm_base to the tool removed.
std::string without_arm(const std::string& urdf) {
  static const std::regex arm_link(R"re(<link name="(arm_base|arm_link_\d|tool)">[\s\S]*?</link>)re");
  static const std::regex arm_joint(R"re(<joint name="(arm_mount_joint|arm_joint_\d|tool_joint)"[\s\S]*?</joint>)re");
  return std::regex_replace(std::regex_replace(urdf, arm_link, ""), arm_joint, "");
}

const RoverModel& conventional() {
  static const RoverModel m = load_rover_model(test::kUrdfSourceDir + "/urdf/rover.urdf");
  return m;
}

void expect_same_rover(const RoverModel& m) {
  const RoverModel& c = conventional();
  ASSERT_EQ(m.joints.size(), c.joints.size());
  for (int w = 0; w < kWheelCount; ++w) {
    const auto k = static_cast<std::size_t>(w);
    EXPECT_EQ(m.joints[static_cast<std::size_t>(m.wheel_joints[k])].name, "drive" + std::to_string(w + 1));
    EXPECT_EQ(m.wheel_joints[k], c.wheel_joints[k]);
    EXPECT_EQ(m.steer_joints[k], c.steer_joints[k]);
    EXPECT_EQ(m.geometry.wheel_radius[k], c.geometry.wheel_radius[k]);
  }
  EXPECT_EQ(m.rocker_joints, c.rocker_joints);
  EXPECT_EQ(m.bogie_joints, c.bogie_joints);
  EXPECT_EQ(m.differential_joint, c.differential_joint);
  EXPECT_EQ(m.arm_joints, c.arm_joints);
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.tool_link)].name, "gripper");
  EXPECT_EQ(m.geometry.a, c.geometry.a);
  EXPECT_EQ(m.geometry.b, c.geometry.b);
  EXPECT_EQ(m.geometry.c, c.geometry.c);
  EXPECT_EQ(m.total_mass, c.total_mass);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(m.arm.joint(i).a, c.arm.joint(i).a);
    EXPECT_EQ(m.arm.joint(i).d, c.arm.joint(i).d);
    EXPECT_EQ(m.arm.joint(i).alpha, c.arm.joint(i).alpha);
  }
  EXPECT_TRUE(m.arm_base.translation == c.arm_base.translation);
}

TEST_F(RoverRoles, TheShippedRolesAreTheConventionalNames) {
  ASSERT_NE(absolute_.find("<mobmanip_rover"), std::string::npos);
  ASSERT_EQ(load_error(without_roles(absolute_), "plain.urdf"), "");
  const RoverModel plain = load_rover_model(path_);
  const RoverModel& c = conventional();
  EXPECT_EQ(plain.wheel_joints, c.wheel_joints);
  EXPECT_EQ(plain.steer_joints, c.steer_joints);
  EXPECT_EQ(plain.rocker_joints, c.rocker_joints);
  EXPECT_EQ(plain.bogie_joints, c.bogie_joints);
  EXPECT_EQ(plain.differential_joint, c.differential_joint);
  EXPECT_EQ(plain.arm_joints, c.arm_joints);
  EXPECT_EQ(plain.tool_link, c.tool_link);
  EXPECT_EQ(c.arm_dof(), 5);
  EXPECT_EQ(c.joints[static_cast<std::size_t>(c.differential_joint)].name, "rocker_right_joint");
  EXPECT_EQ(c.joints[static_cast<std::size_t>(c.arm_joints[4])].name, "arm_joint_5");
  EXPECT_EQ(c.links[static_cast<std::size_t>(c.tool_link)].name, "tool");
}

TEST_F(RoverRoles, FreeNamesGiveTheSameRover) {
  const std::string urdf = with_roles(renamed(absolute_), renamed_roles());
  ASSERT_EQ(load_error(urdf, "renamed.urdf"), "");
  const RoverModel m = load_rover_model(path_);
  EXPECT_EQ(m.links[0].name, "chassis");
  expect_same_rover(m);
}

TEST_F(RoverRoles, EitherRockerMayCarryTheDifferential) {
  // the mimic moved to the left rocker: dl = -dr
  std::string urdf = renamed(absolute_);
  const std::string mimic = "<mimic joint=\"dl\" multiplier=\"-1\" offset=\"0\"/>";
  urdf = replace_once(urdf, mimic, "");
  urdf = replace_once(urdf, "<joint name=\"dl\" type=\"revolute\">",
                      "<joint name=\"dl\" type=\"revolute\">\n    <mimic joint=\"dr\" multiplier=\"-1\"/>");
  std::string roles = replace_once(renamed_roles(), "<differential joint=\"dr\"/>", "<differential joint=\"dl\"/>");
  ASSERT_EQ(load_error(with_roles(urdf, roles), "left.urdf"), "");
  const RoverModel m = load_rover_model(path_);
  EXPECT_EQ(m.joints[static_cast<std::size_t>(m.differential_joint)].name, "dl");
  // the same roles with the mimic still on the right: the left one carries none
  const std::string wrong = with_roles(renamed(absolute_), roles);
  expect_error(load_error(wrong), line_of(wrong, "<joint name=\"dl\""),
               {"joint 'dl'", "<mimic joint=\"dr\"", "differential"});
}

TEST_F(RoverRoles, ARoverWithoutAnArmLoadsAndDrives) {
  const std::string urdf = with_roles(renamed(without_arm(absolute_)), renamed_roles(false));
  ASSERT_EQ(load_error(urdf, "no_arm.urdf"), "");
  const RoverModel m = load_rover_model(path_);
  EXPECT_FALSE(m.has_arm());
  EXPECT_EQ(m.tool_link, -1);
  EXPECT_EQ(m.geometry.a, conventional().geometry.a);
  EXPECT_LT(m.total_mass, conventional().total_mass);
  // the simulator: no arm values anywhere, one telemetry column per arm joint (none)
  WorldDescription w = test::world_from_text("<rover urdf=\"" + path_ + "\"/>\n<ground/>");
  Simulation sim(w, m);
  EXPECT_EQ(sim.state().arm_q.size(), 0);
  RoverCommand c;
  c.wheel_rate.fill(2.0);  // rad/s: 0.2 m/s on 0.1 m wheels
  sim.set_command(c);
  for (int i = 0; i < 1000; ++i) sim.step();
  EXPECT_EQ(sim.state().arm_q.size(), 0);
  const double t = sim.state().time;
  EXPECT_NEAR(sim.state().body.translation.x(), 0.2 * (t - 0.3), 0.1) << "t " << t;  // after settling and spin-up
  EXPECT_EQ(telemetry_header(m.arm_dof()).find("arm_q"), std::string::npos);
  // an arm command on a rover without an arm is refused
  c.arm_q = ArmVector::Zero(5);
  EXPECT_THROW(sim.set_command(c), std::invalid_argument);
}

TEST_F(RoverRoles, AnArmTaskOnARoverWithoutAnArmIsAnErrorAtItsLine) {
  const std::string urdf = with_roles(renamed(without_arm(absolute_)), renamed_roles(false));
  ASSERT_EQ(load_error(urdf, "no_arm.urdf"), "");
  const RoverModel m = load_rover_model(path_);
  const WorldDescription w = test::world_from_text("<rover urdf=\"" + path_ +
                                                   "\"/>\n<ground/>\n<mission>\n<wait duration=\"1\"/>\n"
                                                   "<arm_joints q_deg=\"0 0 0 0 0\"/>\n</mission>");
  MissionController mission;
  try {
    mission.start(m, w);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(w.path + ":6: <arm_joints>", 0), 0u) << msg;
    EXPECT_NE(msg.find("has none"), std::string::npos) << msg;
  }
}

TEST_F(RoverRoles, CommandSizesAreChecked) {
  const WorldDescription w = test::world_from_text(test::rover_line() + "\n<ground/>");
  Simulation sim(w, conventional());
  RoverCommand c;
  c.arm_q = ArmVector::Zero(5);
  EXPECT_NO_THROW(sim.set_command(c));  // no feed-forward: allowed
  c.arm_qd = ArmVector::Zero(5);
  EXPECT_NO_THROW(sim.set_command(c));
  c.arm_qd = ArmVector::Zero(4);
  EXPECT_THROW(sim.set_command(c), std::invalid_argument);
  c.arm_q = ArmVector::Zero(4);
  c.arm_qd.resize(0);
  EXPECT_THROW(sim.set_command(c), std::invalid_argument);
  // no arm targets: the arm holds the ones it had (here 0.4 rad on joint 1), the wheels follow the command
  RoverCommand arm;
  arm.arm_q = ArmVector::Zero(5);
  arm.arm_q[0] = 0.4;
  sim.set_command(arm);
  for (int i = 0; i < 1500; ++i) sim.step();
  RoverCommand wheels;
  wheels.wheel_rate.fill(1.0);
  sim.set_command(wheels);
  for (int i = 0; i < 1000; ++i) sim.step();
  EXPECT_NEAR(sim.state().arm_q[0], 0.4, 0.01);
  EXPECT_NEAR(sim.state().wheel_rate[1], 1.0, 0.1);
}

// ---- bad roles: one line naming the line of the role ---------------------------------------------------------

struct BadRoles {
  const char* what;
  std::string from, to;  // in renamed_roles()
  const char* at;        // the line the error names contains this ("" : the <mobmanip_rover> line)
  std::vector<std::string> mentions;
};

TEST_F(RoverRoles, BadRolesNameTheirLine) {
  const std::string kDiff = "<differential joint=\"dr\"/>";
  const std::vector<BadRoles> cases = {
      {"no version", "version=\"1\"", "", "", {"version=\"1\""}},
      {"version 2", "version=\"1\"", "version=\"2\"", "", {"version", "\"2\""}},
      {"unknown element",
       "<differential",
       "<turret joint=\"x\"/>\n  <differential",
       "<turret",
       {"unknown element <turret>"}},
      {"unknown attribute",
       "<wheel number=\"2\"",
       "<wheel colour=\"red\" number=\"2\"",
       "colour",
       {"unknown attribute colour"}},
      {"wheel 7", "number=\"2\"", "number=\"7\"", "number=\"7\"", {"number must be 1 .. 6"}},
      {"wheel twice", "number=\"5\"", "number=\"2\"", "joint=\"drive5\"", {"given twice", "line"}},
      {"steer on a middle wheel",
       "joint=\"drive2\"",
       "joint=\"drive2\" steer=\"turn2\"",
       "joint=\"drive2\"",
       {"middle wheel"}},
      {"corner wheel without steer", " steer=\"turn4\"", "", "joint=\"drive4\"", {"corner wheel", "steer"}},
      {"side top", "side=\"left\" joint=\"pl\"", "side=\"top\" joint=\"pl\"", "side=\"top\"", {"left or right", "top"}},
      {"missing bogie", "  <bogie side=\"right\" joint=\"pr\"/>\n", "", "", {"no <bogie side=\"right\">"}},
      {"differential on a bogie",
       "<differential joint=\"dr\"/>",
       "<differential joint=\"pr\"/>",
       "<differential",
       {"'pr'", "one of the two rocker joints"}},
      {"joint in two roles",
       "<bogie side=\"right\" joint=\"pr\"/>",
       "<bogie side=\"right\" joint=\"drive1\"/>",
       "<bogie side=\"right\"",
       {"'drive1'", "two roles"}},
      {"missing joint", "joint=\"drive3\"", "joint=\"drive33\"", "drive33", {"missing joint 'drive33'", "wheel drive"}},
      {"wrong type",
       "joint=\"drive3\"",
       "joint=\"mount\"",
       "<joint name=\"mount\"",
       {"'mount'", "must be continuous, is fixed"}},
      {"missing tool link", "tool=\"gripper\"", "tool=\"hand\"", "tool=\"hand\"", {"missing link 'hand'"}},
      {"arm of 4 joints", "    <joint name=\"axis5\"/>\n", "", "", {"4 joints", "none or 5"}},
      {"arm of 8 joints",
       "    <joint name=\"axis5\"/>\n",
       "    <joint name=\"axis5\"/>\n    <joint name=\"a6\"/>\n    <joint name=\"a7\"/>\n    <joint name=\"a8\"/>\n",
       "a8",
       {"more than 7 joints"}},
      {"arm joints not a chain",
       "<joint name=\"axis2\"/>\n    <joint name=\"axis3\"/>",
       "<joint name=\"axis3\"/>\n    <joint name=\"axis2\"/>",
       "<joint name=\"axis3\" type",
       {"'axis3'", "one serial chain"}},
      {"drive speed negative", kDiff, kDiff + "\n  <drive no_load_speed=\"-1\"/>", "<drive", {"positive", "\"-1\""}},
      {"drive speed not a number", kDiff, kDiff + "\n  <drive no_load_speed=\"6x\"/>", "<drive", {"\"6x\""}},
      {"drive speed missing", kDiff, kDiff + "\n  <drive/>", "<drive", {"needs a no_load_speed"}},
      {"drive attribute", kDiff, kDiff + "\n  <drive no_load_speed=\"6\" volts=\"12\"/>", "<drive", {"volts"}},
      {"drive twice",
       kDiff,
       kDiff + "\n  <drive no_load_speed=\"6\"/>\n  <drive no_load_speed=\"7\"/>",
       "<drive no_load_speed=\"7\"",
       {"<drive> given twice"}},
  };
  const std::string urdf = renamed(absolute_);
  for (const BadRoles& b : cases) {
    SCOPED_TRACE(b.what);
    const std::string roles = replace_once(renamed_roles(), b.from, b.to);
    const std::string text = with_roles(urdf, roles);
    const std::string message = load_error(text);
    const int line = line_of(text, *b.at ? b.at : "<mobmanip_rover");
    expect_error(message, line, b.mentions);
  }
}

// <drive no_load_speed> gives the drive motors' torque-speed line; without it the limit is constant (0)
TEST_F(RoverRoles, DriveGivesTheMotorsNoLoadSpeed) {
  const std::string urdf = renamed(absolute_);
  ASSERT_EQ(load_error(with_roles(urdf, renamed_roles(true, "  <drive no_load_speed=\"6.5\"/>\n")), "line.urdf"), "");
  EXPECT_EQ(load_rover_model(path_).wheel_no_load_speed, 6.5);
  ASSERT_EQ(load_error(with_roles(urdf, renamed_roles()), "constant.urdf"), "");
  EXPECT_EQ(load_rover_model(path_).wheel_no_load_speed, 0.0);
  EXPECT_EQ(conventional().wheel_no_load_speed, 0.0);
}

TEST_F(RoverRoles, ASecondElementIsAnError) {
  const std::string text =
      with_roles(with_roles(renamed(absolute_), renamed_roles()), "<mobmanip_rover version=\"1\"/>\n");
  const std::string message = load_error(text);
  const std::size_t first = text.find("<mobmanip_rover");
  const int second_line = line_of(text.substr(first + 1), "<mobmanip_rover") + line_of(text, "<mobmanip_rover") - 1;
  expect_error(message, second_line, {"a second <mobmanip_rover>"});
}

TEST_F(RoverRoles, TheConventionalRootNameIsRequiredOnlyWithoutTheElement) {
  const std::string urdf = renamed(absolute_);  // root 'chassis', no roles
  expect_error(load_error(urdf), line_of(urdf, "<link name=\"chassis\""), {"'chassis'", "'base_link'"});
}

}  // namespace
}  // namespace mobmanip::sim

// ---- <sensors> in <mobmanip_rover> ---------------------------------------------------------------------

namespace mobmanip::sim {
namespace {

using RoverSensors = test::UrdfFileTest;

const std::string kRoverSensors =
    "  <sensors>\n"
    "    <imu rate_hz=\"250\" gyro_noise_density=\"0.0003\"/>\n"
    "    <encoders ticks_per_rev=\"1024\"/>\n"
    "    <lidar name=\"front\" link=\"chassis\" xyz=\"0.3 0 0.2\" beams=\"90\" range_max=\"12\"/>\n"
    "    <camera name=\"mast\" width=\"64\" height=\"48\" fov_deg=\"70\"/>\n"
    "  </sensors>\n";

// The element reads as a world's <sensors> does (the same reader), each spec marked with the URDF.
TEST_F(RoverSensors, AreReadAsTheWorldsAre) {
  const std::string text = with_roles(renamed(absolute_), renamed_roles(true, kRoverSensors));
  ASSERT_EQ(load_error(text, "sensors.urdf"), "");
  const SensorsSpec s = load_rover_model(path_).sensors;
  const WorldDescription w =
      test::world_from_text(test::rover_line() + "\n<ground/>\n" + kRoverSensors.substr(2), "same.world");
  ASSERT_TRUE(s.imu.enabled && s.encoders.enabled);
  EXPECT_FALSE(s.steering.enabled || s.suspension.enabled || s.arm_encoders.enabled || s.wheel_forces.enabled ||
               s.force_torque.enabled);
  EXPECT_EQ(s.imu.line, line_of(text, "<imu"));
  EXPECT_EQ(s.imu.file, path_);
  EXPECT_EQ(s.imu.rate_hz, 250.0);
  EXPECT_EQ(s.imu.rate_hz, w.sensors.imu.rate_hz);
  EXPECT_EQ(s.imu.gyro_noise_density, w.sensors.imu.gyro_noise_density);
  EXPECT_EQ(s.encoders.ticks_per_rev, 1024.0);
  EXPECT_EQ(s.encoders.file, path_);
  ASSERT_EQ(s.lidars.size(), 1u);
  ASSERT_EQ(w.sensors.lidars.size(), 1u);
  EXPECT_EQ(s.lidars[0].name, "front");
  EXPECT_EQ(s.lidars[0].link, "chassis");
  EXPECT_EQ(s.lidars[0].line, line_of(text, "<lidar"));
  EXPECT_EQ(s.lidars[0].file, path_);
  EXPECT_EQ(s.lidars[0].beams, 90);
  EXPECT_EQ(s.lidars[0].range_max, w.sensors.lidars[0].range_max);
  EXPECT_TRUE(s.lidars[0].xyz == w.sensors.lidars[0].xyz);
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].name, "mast");
  EXPECT_EQ(s.cameras[0].width, 64);
  EXPECT_EQ(s.cameras[0].fov_y, w.sensors.cameras[0].fov_y);
  EXPECT_EQ(s.cameras[0].file, path_);
  // the world's own sensors name no file: messages about them name the world
  EXPECT_EQ(w.sensors.imu.file, "");
  // the shipped rover declares none (its worlds' telemetry is the world's sensors' alone)
  EXPECT_FALSE(conventional().sensors.any());
}

// Every bad sensor is the world file's error, one line naming the URDF and the line.
TEST_F(RoverSensors, BadSensorsNameTheUrdfAndTheirLine) {
  struct Bad {
    const char* what;
    std::string sensors;  // inside <sensors>
    const char* at;       // the line the error names contains this
    std::vector<std::string> mentions;
  };
  const std::vector<Bad> cases = {
      {"unknown attribute", "<imu bias_instability=\"1\"/>", "<imu", {"unknown attribute 'bias_instability' of <imu>"}},
      {"out of range",
       "<encoders/>\n<imu gyro_noise_density=\"-0.001\"/>",
       "<imu",
       {"attribute 'gyro_noise_density' of <imu>: -0.001 is out of range [0, 1]"}},
      {"not a number",
       "<encoders rate_hz=\"fast\"/>",
       "<encoders",
       {"attribute 'rate_hz' of <encoders>: bad number 'fast'"}},
      {"not an integer", "<lidar beams=\"10.5\"/>", "<lidar", {"attribute 'beams' of <lidar>", "not an integer"}},
      {"unknown element", "<gps/>", "<gps", {"unknown element <gps> in <sensors>"}},
      {"twice", "<imu/>\n<imu rate_hz=\"5\"/>", "<imu rate_hz", {"<imu> may appear only once"}},
      {"lidar ranges",
       "<lidar name=\"l\" range_min=\"5\" range_max=\"2\"/>",
       "<lidar",
       {"<lidar> 'l': range_min 5 m is not below range_max 2 m"}},
      {"camera field of view", "<camera name=\"c\" fov_deg=\"190\"/>", "<camera", {"<camera> 'c': fov_deg 190"}},
      {"a lidar name twice",
       "<lidar name=\"l\"/>\n<lidar name=\"l\"/>",
       "<lidar name=\"l\"/>\n<lidar",
       {"<lidar> name 'l' is already used"}},
  };
  const std::string urdf = renamed(absolute_);
  for (const Bad& b : cases) {
    SCOPED_TRACE(b.what);
    const std::string text = with_roles(urdf, renamed_roles(true, "  <sensors>\n" + b.sensors + "\n  </sensors>\n"));
    int line = line_of(text, b.at);
    if (std::string(b.at).find('\n') != std::string::npos) ++line;  // the second of the two
    expect_error(load_error(text), line, b.mentions);
  }
  const std::string twice = with_roles(urdf, renamed_roles(true, "  <sensors/>\n  <sensors/>\n"));
  expect_error(load_error(twice), line_of(twice, "<sensors/>") + 1, {"<sensors> given twice"});
}

// What the URDF cannot check, the simulation does against the world, naming the URDF: a rate above the
// world's physics rate, a link the rover lacks.
TEST_F(RoverSensors, TheSimulationChecksThemAgainstTheWorld) {
  const std::string text = with_roles(
      renamed(absolute_), renamed_roles(true, "  <sensors>\n    <encoders rate_hz=\"800\"/>\n  </sensors>\n"));
  ASSERT_EQ(load_error(text, "fast.urdf"), "");
  const RoverModel fast = load_rover_model(path_);
  const WorldDescription slow =
      test::world_from_text("<rover urdf=\"" + path_ + "\"/>\n<ground/>\n<physics dt=\"0.002\"/>");
  try {
    Simulation sim(slow, fast);
    FAIL() << "no error";
  } catch (const InputError& e) {
    expect_error(e.what(), line_of(text, "<encoders"),
                 {"attribute 'rate_hz' of <encoders>: 800 Hz is above the "
                  "physics rate of 500 Hz"});
  }
  // the world's <encoders> replaces the rover's: then the rate is the world's
  const WorldDescription overridden = test::world_from_text("<rover urdf=\"" + path_ +
                                                            "\"/>\n<ground/>\n<physics dt=\"0.002\"/>\n"
                                                            "<sensors><encoders rate_hz=\"100\"/></sensors>");
  Simulation sim(overridden, fast);
  EXPECT_EQ(sim.world().sensors.encoders.rate_hz, 100.0);

  const std::string mast =
      with_roles(renamed(absolute_), renamed_roles(true, "  <sensors><imu link=\"mast\"/></sensors>\n"));
  ASSERT_EQ(load_error(mast, "mast.urdf"), "");
  try {
    Simulation sim2(test::world_from_text("<rover urdf=\"" + path_ + "\"/>\n<ground/>"), load_rover_model(path_));
    FAIL() << "no error";
  } catch (const InputError& e) {
    expect_error(e.what(), line_of(mast, "<imu"), {"attribute 'link' of <imu>: the rover has no link 'mast'"});
  }
}

// The same sensors declared by the rover or by the world: byte-identical telemetry (noise-free IMU,
// encoders, suspension) and lidar scans.
TEST_F(RoverSensors, ReadAsTheSameSensorsDeclaredInTheWorld) {
  const std::string sensors =
      "<imu rate_hz=\"200\"/><encoders rate_hz=\"100\"/><suspension rate_hz=\"50\" resolution_deg=\"0.05\"/>"
      "<lidar name=\"front\" xyz=\"0.3 0 0.2\" beams=\"90\" rate_hz=\"20\"/>";
  const std::string carrier_text =
      replace_once(absolute_, "  </mobmanip_rover>", "    <sensors>" + sensors + "</sensors>\n  </mobmanip_rover>");
  ASSERT_EQ(load_error(carrier_text, "carrier.urdf"), "");
  const std::string carrier = path_;
  const auto run = [&](const std::string& urdf, const std::string& world_sensors, const std::string& name) {
    const std::string world = (dir_ / (name + ".world")).string();
    test::write_text_file(world, "<world name=\"" + name + "\" duration=\"1.5\" seed=\"4\">\n<rover urdf=\"" + urdf +
                                     "\"/>\n<ground/>\n<box position=\"2 0 0.3\" size=\"0.2 2 0.6\"/>\n<mission>"
                                     "<drive_to position=\"1 0\"/></mission>\n" +
                                     world_sensors + "</world>\n");
    RunOptions opt;
    opt.world_path = world;
    opt.telemetry_path = (dir_ / (name + ".csv")).string();
    opt.sensors_out_dir = (dir_ / name).string();
    run_simulation(opt);
    return std::make_pair(test::read_text_file(opt.telemetry_path),
                          test::read_text_file((dir_ / name / "front.scan").string()));
  };
  const auto [rover_csv, rover_scan] = run(carrier, "", "from_rover");
  const auto [world_csv, world_scan] =
      run(test::kUrdfSourceDir + "/urdf/rover.urdf", "<sensors>" + sensors + "</sensors>\n", "from_world");
  EXPECT_NE(rover_csv.find("imu_az_m_s2"), std::string::npos);
  EXPECT_GT(rover_scan.size(), 1000u);
  EXPECT_TRUE(rover_csv == world_csv) << "the telemetry differs";
  EXPECT_TRUE(rover_scan == world_scan) << "the scans differ";
}

}  // namespace
}  // namespace mobmanip::sim
