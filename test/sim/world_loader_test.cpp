// World files: every shipped world loads; bad files fail with one line naming FILE:LINE.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "world_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

TEST(WorldLoader, ShippedWorldsLoad) {
  for (const char* name : {"flat", "rocks", "stairs", "terrain", "reach", "teleop", "rover_sensors"}) {
    const WorldDescription w = load_world(source_path(std::string("worlds/") + name + ".world"));
    EXPECT_EQ(w.name, name);
    EXPECT_FALSE(w.mission.empty()) << name;
    EXPECT_TRUE(std::filesystem::exists(w.rover.urdf)) << name;
  }
}

// Every world of worlds/ loads: a rover world with its rover, the wheel bench world with its bench and none.
TEST(WorldLoader, EveryShippedWorldLoads) {
  int worlds = 0, benches = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("worlds"))) {
    if (entry.path().extension() != ".world") continue;
    SCOPED_TRACE(entry.path().string());
    const WorldDescription w = load_world(entry.path().string());
    ++worlds;
    if (w.wheel_bench.enabled) {
      ++benches;
      EXPECT_TRUE(w.rover.urdf.empty());
      EXPECT_EQ(w.soils.size(), 1u);
    } else {
      EXPECT_TRUE(std::filesystem::exists(w.rover.urdf));
    }
  }
  EXPECT_GE(worlds, 16);
  EXPECT_EQ(benches, 1);  // worlds/wheel_bench.world
}

TEST(WorldLoader, ParsesEveryElement) {
  const WorldDescription w = parse_world(
      "<world name=\"all\" duration=\"5\" seed=\"3\">\n"
      "<physics dt=\"0.002\" gravity=\"0 0 -9.8\" iterations=\"12\" sor=\"1.2\" erp=\"0.3\" cfm=\"1e-6\" "
      "space=\"hash\"/>\n"
      "<contact mu=\"0.8\" mu2=\"0.7\" slip1=\"0.001\" slip2=\"0.002\" stiffness=\"1e5\" damping=\"1e3\" "
      "obstacle_mu=\"0.5\" "
      "max_per_pair=\"3\"/>\n" +
          kRover +
          "<ground height=\"0.1\"/>\n"
          "<heightfield size=\"10 8\" samples=\"11 9\" amplitude=\"0.3\" feature=\"2\" octaves=\"2\" seed=\"4\"/>\n"
          "<rocks count=\"5\" seed=\"2\" size=\"0.1 0.2\" region=\"1 -1 3 1\" density=\"2000\" shape=\"trimesh\"/>\n"
          "<stairs position=\"5 0 0\" yaw_deg=\"90\" steps=\"2\" rise=\"0.1\" run=\"0.5\" width=\"1\" landing=\"1\"/>\n"
          "<ramp position=\"-3 0 0\" yaw_deg=\"180\" length=\"2\" width=\"1\" height=\"0.2\"/>\n"
          "<box name=\"b\" position=\"0 3 0.1\" size=\"0.2 0.2 0.2\" rpy_deg=\"0 0 45\" mass=\"2\"/>\n"
          "<marker name=\"m\" position=\"1 1 1\" radius=\"0.05\" rgba=\"1 0 0 1\"/>\n"
          "<outcome tip_angle_deg=\"50\" stuck_time=\"4\" stuck_distance=\"0.02\"/>\n"
          "<telemetry rate=\"20\"/>\n"
          "<mission><drive_to position=\"1 2\"/><turn_in_place heading_deg=\"90\"/><arm_joints q_deg=\"0 10 20 30 0\"/>"
          "<arm_line to=\"0.4 0 0.1\"/><reach position=\"1 1 0.3\"/><wait duration=\"1\"/></mission>\n"
          "</world>\n",
      source_path("worlds/all.world"));
  EXPECT_DOUBLE_EQ(w.physics.dt, 0.002);
  EXPECT_EQ(w.physics.space, BroadPhase::Hash);
  EXPECT_EQ(w.contact.max_per_pair, 3);
  EXPECT_EQ(w.heightfields.size(), 1u);
  EXPECT_EQ(w.rocks[0].shape, RockShape::TriMesh);
  EXPECT_NEAR(w.stairs[0].yaw, 3.14159265358979 / 2, 1e-12);
  EXPECT_EQ(w.boxes[0].mass, 2.0);
  EXPECT_NEAR(w.outcome.tip_angle, 50.0 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_EQ(w.mission.size(), 6u);
  EXPECT_EQ(w.mission[3].type, MissionTask::Type::ArmLine);
}

// expect_set(what, parsed, expected, default): the parsed value is the one in the file, and the file's value
// is not the default (so an attribute the loader drops, or stores into another field, fails).
void expect_set(const std::string& what, double got, double want, double def) {
  EXPECT_NE(want, def) << what << ": the test value must differ from the default";
  EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::fabs(want))) << what;
}
template <int N>
void expect_set(const std::string& what, const Eigen::Matrix<double, N, 1>& got,
                const Eigen::Matrix<double, N, 1>& want, const Eigen::Matrix<double, N, 1>& def) {
  EXPECT_NE(want, def) << what << ": the test value must differ from the default";
  EXPECT_LT((got - want).norm(), 1e-12 * std::max(1.0, want.norm())) << what << ": " << got.transpose();
}
template <class T>
void expect_set(const std::string& what, const T& got, const T& want, const T& def) {
  EXPECT_NE(want, def) << what << ": the test value must differ from the default";
  EXPECT_EQ(got, want) << what;
}

// Every attribute of docs/world-format.md, each with a value that is not its default, read into its field.
TEST(WorldLoader, ParsesEveryAttribute) {
  const double deg = 3.14159265358979323846 / 180.0;
  using V2 = Eigen::Vector2d;
  using V3 = Eigen::Vector3d;
  using V4 = Eigen::Vector4d;
  using V5 = Eigen::Matrix<double, 5, 1>;
  const WorldDescription w = parse_world(
      "<world name=\"every\" duration=\"7.5\" seed=\"42\">\n"
      "<physics dt=\"0.0015\" gravity=\"0.5 -0.25 -9.5\" iterations=\"23\" sor=\"1.15\" erp=\"0.35\" cfm=\"2e-6\" "
      "space=\"quadtree\"/>\n"
      "<contact mu=\"0.85\" mu2=\"0.65\" slip1=\"0.003\" slip2=\"0.004\" stiffness=\"3e5\" damping=\"1500\" "
      "obstacle_mu=\"0.45\" max_per_pair=\"7\" surface_layer=\"0.002\" max_correcting_vel=\"0.75\"/>\n"
      "<rover urdf=\"../urdf/rover.urdf\" position=\"0.5 -0.25 0.05\" rpy_deg=\"2 -3 45\" clearance=\"0.02\" "
      "speed=\"0.35\" wheel_radius=\"0.11\" wheel_torque=\"33\" steer_gain=\"17\" arm_gain=\"26\" "
      "brake_gain=\"9\" passive_friction=\"0.55\" control_rate=\"250\"/>\n"
      "<ground height=\"0.15\"/>\n"
      "<heightfield size=\"12 9\" samples=\"61 46\" position=\"1 2 -0.1\" amplitude=\"0.35\" feature=\"3.5\" "
      "octaves=\"5\" seed=\"8\" flat_radius=\"2.25\"/>\n"
      "<heightfield png=\"../docs/img/arm_line.png\"/>\n"
      "<rocks count=\"77\" seed=\"9\" size=\"0.07 0.21\" region=\"1.5 -2.5 6.5 2.5\" density=\"2100\" "
      "dynamic=\"true\" shape=\"trimesh\" embed=\"0.45\"/>\n"
      "<stairs position=\"5 1 0\" yaw_deg=\"30\" steps=\"4\" rise=\"0.12\" run=\"0.45\" width=\"1.3\" "
      "landing=\"2.5\"/>\n"
      "<ramp position=\"-3 -1 0\" yaw_deg=\"-60\" length=\"2.5\" width=\"1.1\" height=\"0.35\"/>\n"
      "<box name=\"crate\" position=\"0 3 0.1\" size=\"0.3 0.4 0.5\" rpy_deg=\"10 20 30\" mass=\"2.5\" "
      "rgba=\"0.1 0.2 0.3 0.4\"/>\n"
      "<marker name=\"cup\" position=\"1 1 1.5\" radius=\"0.04\" rgba=\"0.5 0.6 0.7 0.8\"/>\n"
      "<camera name=\"overview\" eye=\"-5 -4 3.5\" target=\"1 0.5 0.25\" fov_deg=\"42\"/>\n"
      "<outcome tip_angle_deg=\"55\" stuck_time=\"4.5\" stuck_distance=\"0.03\" max_linear_speed=\"12\" "
      "max_angular_speed=\"250\"/>\n"
      "<telemetry rate=\"25\"/>\n"
      "<mission>\n"
      "<drive_to name=\"go\" position=\"1.5 2.5\" speed=\"0.25\" tolerance=\"0.04\" timeout=\"30\"/>\n"
      "<turn_in_place name=\"face\" heading_deg=\"80\" rate=\"0.3\" tolerance_deg=\"3\" timeout=\"20\"/>\n"
      "<arm_line name=\"line\" from=\"0.4 -0.1 0.2\" to=\"0.4 0.1 0.25\" frame=\"body\" speed=\"0.06\" "
      "tolerance=\"0.004\" timeout=\"15\"/>\n"
      "<arm_joints name=\"pose\" q_deg=\"5 10 -20 30 -40\" duration=\"2.5\"/>\n"
      "<reach name=\"grab\" position=\"1 1 0.3\" tolerance=\"0.02\" speed=\"0.07\" timeout=\"25\"/>\n"
      "<teleop name=\"joy\" duration=\"12\" speed=\"0.45\" rate=\"0.7\" device=\"none\"/>\n"
      "<wait name=\"rest\" duration=\"1.5\"/>\n"
      "</mission>\n"
      "</world>\n",
      source_path("worlds/every_attribute.world"));

  // <world>
  expect_set<std::string>("world name", w.name, "every", "every_attribute");  // default: the file stem
  const WorldDescription none{};
  expect_set("world duration", w.duration, 7.5, none.duration);
  expect_set<std::uint64_t>("world seed", w.seed, 42, none.seed);

  const PhysicsSettings p0{};
  expect_set("physics dt", w.physics.dt, 0.0015, p0.dt);
  expect_set<3>("physics gravity", w.physics.gravity, V3(0.5, -0.25, -9.5), p0.gravity);
  expect_set("physics iterations", w.physics.iterations, 23, p0.iterations);
  expect_set("physics sor", w.physics.sor, 1.15, p0.sor);
  expect_set("physics erp", w.physics.erp, 0.35, p0.erp);
  expect_set("physics cfm", w.physics.cfm, 2e-6, p0.cfm);
  expect_set<BroadPhase>("physics space", w.physics.space, BroadPhase::QuadTree, p0.space);

  const ContactSettings k0{};
  expect_set("contact mu", w.contact.mu, 0.85, k0.mu);
  expect_set("contact mu2", w.contact.mu2, 0.65, k0.mu2);
  expect_set("contact slip1", w.contact.slip1, 0.003, k0.slip1);
  expect_set("contact slip2", w.contact.slip2, 0.004, k0.slip2);
  expect_set("contact stiffness", w.contact.stiffness, 3e5, k0.stiffness);
  expect_set("contact damping", w.contact.damping, 1500.0, k0.damping);
  expect_set("contact obstacle_mu", w.contact.obstacle_mu, 0.45, k0.obstacle_mu);
  expect_set("contact max_per_pair", w.contact.max_per_pair, 7, k0.max_per_pair);
  expect_set("contact surface_layer", w.contact.surface_layer, 0.002, k0.surface_layer);
  expect_set("contact max_correcting_vel", w.contact.max_correcting_vel, 0.75, k0.max_correcting_vel);

  const RoverSpawn r0{};
  expect_set("rover urdf", w.rover.urdf, source_path("urdf/rover.urdf"), r0.urdf);
  expect_set<3>("rover position", w.rover.position, V3(0.5, -0.25, 0.05), r0.position);
  expect_set<3>("rover rpy_deg", w.rover.rpy, V3(2, -3, 45) * deg, r0.rpy);
  expect_set("rover clearance", w.rover.clearance, 0.02, r0.clearance);
  expect_set("rover speed", w.rover.speed, 0.35, r0.speed);
  expect_set("rover wheel_radius", w.rover.wheel_radius, 0.11, r0.wheel_radius);
  expect_set("rover wheel_torque", w.rover.wheel_torque, 33.0, r0.wheel_torque);
  expect_set("rover steer_gain", w.rover.steer_gain, 17.0, r0.steer_gain);
  expect_set("rover arm_gain", w.rover.arm_gain, 26.0, r0.arm_gain);
  expect_set("rover brake_gain", w.rover.brake_gain, 9.0, r0.brake_gain);
  expect_set("rover passive_friction", w.rover.passive_friction, 0.55, r0.passive_friction);
  expect_set("rover control_rate", w.rover.control_rate, 250.0, r0.control_rate);

  expect_set("ground", w.ground.enabled, true, GroundPlane{}.enabled);
  expect_set("ground height", w.ground.height, 0.15, GroundPlane{}.height);

  ASSERT_EQ(w.heightfields.size(), 2u);
  const HeightfieldSpec h0{};
  const HeightfieldSpec& h = w.heightfields[0];
  expect_set<2>("heightfield size", h.size, V2(12, 9), h0.size);
  expect_set("heightfield samples x", h.samples_x, 61, h0.samples_x);
  expect_set("heightfield samples y", h.samples_y, 46, h0.samples_y);
  expect_set<3>("heightfield position", h.position, V3(1, 2, -0.1), h0.position);
  expect_set("heightfield amplitude", h.amplitude, 0.35, h0.amplitude);
  expect_set("heightfield feature", h.feature, 3.5, h0.feature);
  expect_set("heightfield octaves", h.octaves, 5, h0.octaves);
  expect_set<std::uint64_t>("heightfield seed", h.seed, 8, h0.seed);
  expect_set("heightfield flat_radius", h.flat_radius, 2.25, h0.flat_radius);
  EXPECT_EQ(h.png, "");
  expect_set("heightfield png", w.heightfields[1].png, source_path("docs/img/arm_line.png"), h0.png);

  ASSERT_EQ(w.rocks.size(), 1u);
  const RockField k{}, &rk = w.rocks[0];
  expect_set("rocks count", rk.count, 77, k.count);
  expect_set<std::uint64_t>("rocks seed", rk.seed, 9, k.seed);
  expect_set("rocks size min", rk.size_min, 0.07, k.size_min);
  expect_set("rocks size max", rk.size_max, 0.21, k.size_max);
  expect_set<4>("rocks region", rk.region, V4(1.5, -2.5, 6.5, 2.5), k.region);
  expect_set("rocks density", rk.density, 2100.0, k.density);
  expect_set("rocks dynamic", rk.dynamic, true, k.dynamic);
  expect_set<RockShape>("rocks shape", rk.shape, RockShape::TriMesh, k.shape);
  expect_set("rocks embed", rk.embed, 0.45, k.embed);

  ASSERT_EQ(w.stairs.size(), 1u);
  const StairsSpec st0{}, &st = w.stairs[0];
  expect_set<3>("stairs position", st.position, V3(5, 1, 0), st0.position);
  expect_set("stairs yaw_deg", st.yaw, 30 * deg, st0.yaw);
  expect_set("stairs steps", st.steps, 4, st0.steps);
  expect_set("stairs rise", st.rise, 0.12, st0.rise);
  expect_set("stairs run", st.run, 0.45, st0.run);
  expect_set("stairs width", st.width, 1.3, st0.width);
  expect_set("stairs landing", st.landing, 2.5, st0.landing);

  ASSERT_EQ(w.ramps.size(), 1u);
  const RampSpec ra0{}, &ra = w.ramps[0];
  expect_set<3>("ramp position", ra.position, V3(-3, -1, 0), ra0.position);
  expect_set("ramp yaw_deg", ra.yaw, -60 * deg, ra0.yaw);
  expect_set("ramp length", ra.length, 2.5, ra0.length);
  expect_set("ramp width", ra.width, 1.1, ra0.width);
  expect_set("ramp height", ra.height, 0.35, ra0.height);

  ASSERT_EQ(w.boxes.size(), 1u);
  const BoxSpec b0{}, &b = w.boxes[0];
  expect_set<std::string>("box name", b.name, "crate", "box_1");
  expect_set<3>("box position", b.position, V3(0, 3, 0.1), b0.position);
  expect_set<3>("box size", b.size, V3(0.3, 0.4, 0.5), b0.size);
  expect_set<3>("box rpy_deg", b.rpy, V3(10, 20, 30) * deg, b0.rpy);
  expect_set("box mass", b.mass, 2.5, b0.mass);
  expect_set<Eigen::Vector4f>("box rgba", b.rgba, Eigen::Vector4f(0.1f, 0.2f, 0.3f, 0.4f), b0.rgba);

  ASSERT_EQ(w.markers.size(), 1u);
  const MarkerSpec m0{}, &m = w.markers[0];
  expect_set<std::string>("marker name", m.name, "cup", "marker_1");
  expect_set<3>("marker position", m.position, V3(1, 1, 1.5), m0.position);
  expect_set("marker radius", m.radius, 0.04, m0.radius);
  expect_set<Eigen::Vector4f>("marker rgba", m.rgba, Eigen::Vector4f(0.5f, 0.6f, 0.7f, 0.8f), m0.rgba);

  ASSERT_EQ(w.cameras.size(), 1u);
  const CameraSpec c0{}, &c = w.cameras[0];
  expect_set<std::string>("camera name", c.name, "overview", c0.name);
  expect_set<3>("camera eye", c.eye, V3(-5, -4, 3.5), c0.eye);
  expect_set<3>("camera target", c.target, V3(1, 0.5, 0.25), c0.target);
  expect_set("camera fov_deg", c.fov_deg, 42.0, c0.fov_deg);

  const OutcomeSettings o0{};
  expect_set("outcome tip_angle_deg", w.outcome.tip_angle, 55 * deg, o0.tip_angle);
  expect_set("outcome stuck_time", w.outcome.stuck_time, 4.5, o0.stuck_time);
  expect_set("outcome stuck_distance", w.outcome.stuck_distance, 0.03, o0.stuck_distance);
  expect_set("outcome max_linear_speed", w.outcome.max_linear_speed, 12.0, o0.max_linear_speed);
  expect_set("outcome max_angular_speed", w.outcome.max_angular_speed, 250.0, o0.max_angular_speed);

  expect_set("telemetry rate", w.telemetry_rate, 25.0, none.telemetry_rate);

  // <mission>: the defaults are those of docs/world-format.md ("mission") where a task has its own
  ASSERT_EQ(w.mission.size(), 7u);
  using T = MissionTask::Type;
  const MissionTask t0{};
  const MissionTask& drive = w.mission[0];
  EXPECT_EQ(drive.type, T::DriveTo);
  expect_set<std::string>("drive_to name", drive.name, "go", "drive_to_1");
  expect_set<3>("drive_to position", drive.point, V3(1.5, 2.5, 0), t0.point);
  expect_set("drive_to speed", drive.speed, 0.25, t0.speed);  // 0: the rover's
  expect_set("drive_to tolerance", drive.tolerance, 0.04, t0.tolerance);
  expect_set("drive_to timeout", drive.timeout, 30.0, t0.timeout);
  const MissionTask& turn = w.mission[1];
  EXPECT_EQ(turn.type, T::TurnInPlace);
  expect_set<std::string>("turn_in_place name", turn.name, "face", "turn_in_place_2");
  expect_set("turn_in_place heading_deg", turn.heading, 80 * deg, t0.heading);
  expect_set("turn_in_place rate", turn.rate, 0.3, t0.rate);
  expect_set("turn_in_place tolerance_deg", turn.tolerance, 3 * deg, 2 * deg);
  expect_set("turn_in_place timeout", turn.timeout, 20.0, t0.timeout);
  const MissionTask& line = w.mission[2];
  EXPECT_EQ(line.type, T::ArmLine);
  expect_set<std::string>("arm_line name", line.name, "line", "arm_line_3");
  expect_set<3>("arm_line from", line.from, V3(0.4, -0.1, 0.2), t0.from);
  expect_set("arm_line has from", line.has_from, true, t0.has_from);
  expect_set<3>("arm_line to", line.point, V3(0.4, 0.1, 0.25), t0.point);
  expect_set<TaskFrame>("arm_line frame", line.frame, TaskFrame::Body, t0.frame);
  expect_set("arm_line speed", line.speed, 0.06, 0.05);
  expect_set("arm_line tolerance", line.tolerance, 0.004, 0.005);
  expect_set("arm_line timeout", line.timeout, 15.0, t0.timeout);
  const MissionTask& joints = w.mission[3];
  EXPECT_EQ(joints.type, T::ArmJoints);
  expect_set<std::string>("arm_joints name", joints.name, "pose", "arm_joints_4");
  expect_set<5>("arm_joints q_deg", joints.q, V5(5, 10, -20, 30, -40) * deg, t0.q);
  expect_set("arm_joints duration", joints.duration, 2.5, 2.0);
  const MissionTask& reach = w.mission[4];
  EXPECT_EQ(reach.type, T::Reach);
  expect_set<std::string>("reach name", reach.name, "grab", "reach_5");
  expect_set<3>("reach position", reach.point, V3(1, 1, 0.3), t0.point);
  expect_set("reach tolerance", reach.tolerance, 0.02, 0.01);
  expect_set("reach speed", reach.speed, 0.07, 0.05);
  expect_set("reach timeout", reach.timeout, 25.0, t0.timeout);
  const MissionTask& teleop = w.mission[5];
  EXPECT_EQ(teleop.type, T::Teleop);
  expect_set<std::string>("teleop name", teleop.name, "joy", "teleop_6");
  expect_set("teleop duration", teleop.duration, 12.0, 60.0);
  expect_set("teleop speed", teleop.speed, 0.45, 0.4);
  expect_set("teleop rate", teleop.rate, 0.7, 0.6);
  expect_set<std::string>("teleop device", teleop.device, "none", t0.device);
  const MissionTask& wait = w.mission[6];
  EXPECT_EQ(wait.type, T::Wait);
  expect_set<std::string>("wait name", wait.name, "rest", "wait_7");
  expect_set("wait duration", wait.duration, 1.5, t0.duration);
}

TEST(WorldLoader, UnknownElementNamesItsLine) {
  expect_error_at("<world>\n" + kRover + "<ground/>\n<volcano/>\n</world>", 4, "unknown element <volcano>");
  expect_error_at("<world>\n" + kRover + "<ground/>\n<mission>\n<fly_to/>\n</mission></world>", 5,
                  "unknown element <fly_to>");
}

TEST(WorldLoader, UnknownAttributeNamesItsLine) {
  expect_error_at("<world>\n" + kRover + "<ground colour=\"red\"/>\n</world>", 3, "unknown attribute 'colour'");
}

TEST(WorldLoader, BadNumbersNameTheirLine) {
  expect_error_at("<world>\n" + kRover + "<ground/>\n<stairs rise=\"high\"/>\n</world>", 4, "bad number 'high'");
  expect_error_at("<world>\n" + kRover + "<ground/>\n<stairs steps=\"2.5\"/>\n</world>", 4, "not an integer");
  expect_error_at("<world>\n" + kRover + "<ground/>\n<physics dt=\"-1\"/>\n</world>", 4, "out of range");
  expect_error_at("<world>\n" + kRover + "<ground/>\n<box size=\"1 2\"/>\n</world>", 4, "expected 3 numbers");
}

TEST(WorldLoader, FixedCamerasParseAndBadOnesNameTheirLine) {
  const WorldDescription w =
      parse_world("<world>\n" + kRover +
                      "<ground/>\n<camera name=\"arm\" eye=\"1 -2 0.5\" target=\"0.25 0 0.4\" fov_deg=\"35\"/>\n"
                      "<camera name=\"far\" eye=\"-9 0 4\" target=\"0 0 0\"/>\n</world>",
                  source_path("worlds/cams.world"));
  ASSERT_EQ(w.cameras.size(), 2u);
  EXPECT_EQ(w.cameras[0].name, "arm");
  EXPECT_EQ(w.cameras[0].line, 4);
  EXPECT_DOUBLE_EQ(w.cameras[0].eye.y(), -2.0);
  EXPECT_DOUBLE_EQ(w.cameras[0].target.x(), 0.25);
  EXPECT_DOUBLE_EQ(w.cameras[0].fov_deg, 35.0);
  EXPECT_EQ(w.cameras[1].name, "far");
  EXPECT_DOUBLE_EQ(w.cameras[1].fov_deg, 50.0);  // the default

  const std::string head = "<world>\n" + kRover + "<ground/>\n";
  expect_error_at(head + "<camera name=\"a\" eye=\"1 0 1\" target=\"0 0 0\" zoom=\"2\"/>\n</world>", 4,
                  "unknown attribute 'zoom'");
  expect_error_at(head + "<camera name=\"a\" eye=\"1 x 1\" target=\"0 0 0\"/>\n</world>", 4, "bad number 'x'");
  expect_error_at(head + "<camera name=\"a\" eye=\"1 0\" target=\"0 0 0\"/>\n</world>", 4, "expected 3 numbers");
  expect_error_at(head + "<camera name=\"a\" eye=\"1 0 1\" target=\"0 0 0\" fov_deg=\"200\"/>\n</world>", 4,
                  "out of range");
  expect_error_at(head + "<camera eye=\"1 0 1\" target=\"0 0 0\"/>\n</world>", 4, "needs the attribute 'name'");
  expect_error_at(head + "<camera name=\"a\" target=\"0 0 0\"/>\n</world>", 4, "needs the attribute 'eye'");
  expect_error_at(head + "<camera name=\"a\" eye=\"0 0 0\" target=\"0 0 0\"/>\n</world>", 4, "must differ");
  expect_error_at(head + "<camera name=\"side\" eye=\"1 0 1\" target=\"0 0 0\"/>\n</world>", 4, "built-in");
  expect_error_at(head +
                      "<camera name=\"a\" eye=\"1 0 1\" target=\"0 0 0\"/>\n<camera name=\"a\" eye=\"2 0 1\" "
                      "target=\"0 0 0\"/>\n</world>",
                  5, "already used on line 4");
}

TEST(WorldLoader, NanPoseIsRejected) {
  expect_error_at("<world>\n<rover urdf=\"../urdf/rover.urdf\"\n position=\"0 nan 0\"/>\n<ground/></world>", 2,
                  "bad number 'nan'");
  expect_error_at("<world>\n<rover urdf=\"../urdf/rover.urdf\" rpy_deg=\"0 0 inf\"/>\n<ground/></world>", 2,
                  "bad number 'inf'");
}

TEST(WorldLoader, MissingUrdfNamesItsLine) {
  expect_error_at("<world>\n<ground/>\n<rover urdf=\"../urdf/nothing.urdf\"/>\n</world>", 3, "file not found");
  expect_error_at("<world>\n<ground/>\n</world>", 1, "needs a <rover>");
}

TEST(WorldLoader, MalformedXmlNamesItsLine) {
  expect_error_at("<world>\n" + kRover + "<ground>\n</world>", 3,
                  "malformed XML: an element is closed by the wrong end tag");
}

// A rejected --set value changes nothing (every field is checked before any is changed); a key whose
// element the world lacks is refused.
TEST(WorldLoader, RejectedOverrideLeavesTheWorldUnchanged) {
  WorldDescription w = parse_world(
      "<world>\n" + kRover + "<ground/>\n<rocks count=\"3\"/>\n<rocks count=\"4\" dynamic=\"true\"/>\n</world>",
      source_path("worlds/two_fields.world"));
  EXPECT_THROW(apply_world_override(w, "rocks.count", "5000"), InputError);
  EXPECT_EQ(w.rocks[0].count, 3);
  EXPECT_EQ(w.rocks[1].count, 4);
  apply_world_override(w, "rocks.count", "900");
  EXPECT_EQ(w.rocks[0].count, 900);
  EXPECT_EQ(w.rocks[1].count, 900);
  WorldDescription flat = load_world(source_path("worlds/flat.world"));
  EXPECT_THROW(apply_world_override(flat, "step_height", "0.2"), InputError);
  EXPECT_THROW(apply_world_override(flat, "terrain.amplitude", "0.2"), InputError);
}

TEST(WorldLoader, OverridesApplyAndRejectBadKeys) {
  WorldDescription w = load_world(source_path("worlds/stairs.world"));
  apply_world_override(w, "step_height", "0.2");
  EXPECT_DOUBLE_EQ(w.stairs[0].rise, 0.2);
  apply_world_override(w, "friction", "0.7");
  EXPECT_DOUBLE_EQ(w.contact.mu, 0.7);
  EXPECT_DOUBLE_EQ(w.contact.mu2, 0.7);
  apply_world_override(w, "wheel_radius", "0.12");
  EXPECT_DOUBLE_EQ(w.rover.wheel_radius, 0.12);
  EXPECT_THROW(apply_world_override(w, "warp_drive", "1"), InputError);
  EXPECT_THROW(apply_world_override(w, "speed", "fast"), InputError);
  EXPECT_THROW(apply_world_override(w, "speed", "-1"), InputError);
  try {
    apply_world_override(w, "warp_drive", "1");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("option --set: ", 0), 0u) << e.what();
  }
}

// As given, then ./worlds/, then the folder passed (run from a folder without worlds/, so that the
// lookup order is what is tested, wherever the test starts)
TEST(WorldLoader, FindsWorldsByName) {
  const std::filesystem::path start = std::filesystem::current_path();
  const std::filesystem::path empty = std::filesystem::path(temp_file("x", "")).parent_path() / "no_worlds_here";
  std::filesystem::create_directories(empty);
  std::filesystem::current_path(empty);
  EXPECT_EQ(find_world_file(source_path("worlds/flat.world"), ""), source_path("worlds/flat.world"));
  EXPECT_EQ(find_world_file("flat.world", source_path("worlds")), source_path("worlds") + "/flat.world");
  EXPECT_EQ(find_world_file("no_such.world", source_path("worlds")), "");
  EXPECT_EQ(find_world_file("flat", source_path("worlds")), source_path("worlds") + "/flat.world");  // NAME.world
  EXPECT_EQ(find_world_file("no_such", source_path("worlds")), "");
  EXPECT_EQ(find_world_file("flat.txt", source_path("worlds")), "");  // an extension is kept as given
  std::filesystem::current_path(source_path(""));                     // ./worlds/ comes before the folder passed
  EXPECT_EQ(find_world_file("flat.world", "/elsewhere"), "worlds/flat.world");
  EXPECT_EQ(find_world_file("flat", "/elsewhere"), "worlds/flat.world");
  std::filesystem::current_path(start);
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

// The example at the end of docs/world-format.md is a valid world.
TEST(WorldLoader, DocumentationExampleParses) {
  std::ifstream in(source_path("docs/world-format.md"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const auto begin = doc.find("```xml\n"), end = doc.rfind("```");
  ASSERT_NE(begin, std::string::npos);
  const WorldDescription w = parse_world(doc.substr(begin + 7, end - begin - 7), source_path("worlds/example.world"));
  EXPECT_EQ(w.mission.size(), 3u);
  EXPECT_EQ(w.stairs.size(), 1u);
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

TEST(WorldLoader, EmptyAndBinaryFilesNameLine1) {
  expect_error_at("", 1, "malformed XML: the file is empty");
  expect_error_at(std::string("\x01\x02\xff garbage <", 14), 1, "malformed XML");
  expect_error_at("<robot/>", 1, "root element must be <world>");
}

}  // namespace
}  // namespace mobmanip::sim::test

// ---- <sensors> -------------------------------------------------------------------------------------------

namespace mobmanip::sim::test {
namespace {

std::string sensors_world(const std::string& inner) {
  return "<world>\n" + kRover + "<ground/>\n<sensors>\n" + inner + "</sensors>\n</world>\n";
}

// Every sensor attribute, each not its default, read into its field; a world without <sensors> has none.
TEST(WorldLoader, ParsesEverySensor) {
  const double deg = 3.14159265358979323846 / 180.0;
  const WorldDescription none = parse_world(sensors_world(""), source_path("worlds/s.world"));
  EXPECT_FALSE(none.sensors.any());
  const WorldDescription w = parse_world(
      sensors_world("<imu link=\"arm_link_1\" rate_hz=\"250\" accel_noise_density=\"0.002\" "
                    "accel_bias_random_walk=\"0.0004\" gyro_noise_density=\"0.0003\" gyro_bias_random_walk=\"2e-5\" "
                    "accel_range=\"80\" gyro_range=\"8.5\"/>\n"
                    "<encoders rate_hz=\"50\" ticks_per_rev=\"1024\"/>\n"
                    "<steering rate_hz=\"20\" resolution_deg=\"0.1\" noise_deg=\"0.05\"/>\n"
                    "<suspension rate_hz=\"25\" resolution_deg=\"0.2\" noise_deg=\"0.02\"/>\n"
                    "<arm_encoders rate_hz=\"125\" resolution_deg=\"0.01\" noise_deg=\"0.005\"/>\n"),
      source_path("worlds/s.world"));
  const SensorsSpec& s = w.sensors;
  ASSERT_TRUE(s.imu.enabled && s.encoders.enabled && s.steering.enabled && s.suspension.enabled &&
              s.arm_encoders.enabled);
  EXPECT_EQ(s.imu.line, 5);
  EXPECT_EQ(s.arm_encoders.line, 9);
  EXPECT_EQ(s.imu.link, "arm_link_1");
  EXPECT_EQ(s.imu.rate_hz, 250.0);
  EXPECT_EQ(s.imu.accel_noise_density, 0.002);
  EXPECT_EQ(s.imu.accel_bias_random_walk, 0.0004);
  EXPECT_EQ(s.imu.gyro_noise_density, 0.0003);
  EXPECT_EQ(s.imu.gyro_bias_random_walk, 2e-5);
  EXPECT_EQ(s.imu.accel_range, 80.0);
  EXPECT_EQ(s.imu.gyro_range, 8.5);
  EXPECT_EQ(s.encoders.rate_hz, 50.0);
  EXPECT_EQ(s.encoders.ticks_per_rev, 1024.0);
  EXPECT_EQ(s.steering.rate_hz, 20.0);
  EXPECT_NEAR(s.steering.resolution, 0.1 * deg, 1e-15);
  EXPECT_NEAR(s.steering.noise, 0.05 * deg, 1e-15);
  EXPECT_EQ(s.suspension.rate_hz, 25.0);
  EXPECT_NEAR(s.suspension.resolution, 0.2 * deg, 1e-15);
  EXPECT_NEAR(s.suspension.noise, 0.02 * deg, 1e-15);
  EXPECT_EQ(s.arm_encoders.rate_hz, 125.0);
  EXPECT_NEAR(s.arm_encoders.resolution, 0.01 * deg, 1e-15);
  EXPECT_NEAR(s.arm_encoders.noise, 0.005 * deg, 1e-15);
}

TEST(WorldLoader, BadSensorsNameTheirLine) {
  // a rate above the physics rate (1 / dt = 1000 Hz by default, 500 Hz here), wherever <physics> is
  expect_error_at(sensors_world("<imu rate_hz=\"1001\"/>\n"), 5,
                  "attribute 'rate_hz' of <imu>: 1001 Hz is above the physics rate of 1000 Hz");
  expect_error_at("<world>\n" + kRover + "<ground/>\n<sensors>\n<encoders rate_hz=\"600\"/>\n</sensors>\n" +
                      "<physics dt=\"0.002\"/>\n</world>\n",
                  5, "attribute 'rate_hz' of <encoders>: 600 Hz is above the physics rate of 500 Hz");
  expect_error_at(sensors_world("<imu/>\n<steering rate_hz=\"1000.5\"/>\n"), 6, "<steering>: 1000.5 Hz is above");
  // negative noise
  expect_error_at(sensors_world("<imu gyro_noise_density=\"-0.001\"/>\n"), 5,
                  "attribute 'gyro_noise_density' of <imu>: -0.001 is out of range [0, 1]");
  expect_error_at(sensors_world("\n<arm_encoders noise_deg=\"-1\"/>\n"), 6,
                  "attribute 'noise_deg' of <arm_encoders>: -1 is out of range [0, 90]");
  // unknown attributes and elements, repeats, children
  expect_error_at(sensors_world("<imu bias_instability=\"1\"/>\n"), 5, "unknown attribute 'bias_instability' of <imu>");
  expect_error_at(sensors_world("<encoders link=\"base_link\"/>\n"), 5, "unknown attribute 'link' of <encoders>");
  expect_error_at("<world>\n" + kRover + "<ground/>\n<sensors rate_hz=\"5\"/>\n</world>\n", 4,
                  "unknown attribute 'rate_hz' of <sensors>");
  expect_error_at(sensors_world("<gps/>\n"), 5, "unknown element <gps> in <sensors>");
  expect_error_at(sensors_world("<imu/>\n<imu/>\n"), 6, "<imu> may appear only once (first on line 5)");
  expect_error_at(sensors_world("<imu><x/></imu>\n"), 5, "unknown element <x> inside <imu>");
  expect_error_at(sensors_world("<imu link=\"\"/>\n"), 5, "attribute 'link' of <imu> is empty");
  expect_error_at(sensors_world("<encoders ticks_per_rev=\"100.5\"/>\n"), 5, "is not an integer");
  expect_error_at("<world>\n" + kRover + "<ground/>\n<sensors/>\n<sensors/>\n</world>\n", 5,
                  "<sensors> may appear only once");
}

}  // namespace
}  // namespace mobmanip::sim::test
