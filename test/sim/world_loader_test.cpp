// World files: every shipped world loads; bad files fail with one line naming FILE:LINE.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mobmanip/sim/error.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

// the InputError message of parsing `xml`, or "" when it parsed
std::string parse_error(const std::string& xml) {
  try {
    parse_world(xml, source_path("worlds/bad.world"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kRover = "  <rover urdf=\"../urdf/rover.urdf\"/>\n";

void expect_error_at(const std::string& xml, int line, const std::string& needle) {
  const std::string msg = parse_error(xml);
  ASSERT_FALSE(msg.empty()) << "no error for:\n" << xml;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_NE(msg.find("bad.world:" + std::to_string(line) + ": "), std::string::npos) << msg;
  EXPECT_NE(msg.find(needle), std::string::npos) << msg;
}

TEST(WorldLoader, ShippedWorldsLoad) {
  for (const char* name : {"flat", "rocks", "stairs", "terrain", "reach", "teleop"}) {
    const WorldDescription w = load_world(source_path(std::string("worlds/") + name + ".world"));
    EXPECT_EQ(w.name, name);
    EXPECT_FALSE(w.mission.empty()) << name;
    EXPECT_TRUE(std::filesystem::exists(w.rover.urdf)) << name;
  }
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
  EXPECT_EQ(w.physics.space, "hash");
  EXPECT_EQ(w.contact.max_per_pair, 3);
  EXPECT_EQ(w.heightfields.size(), 1u);
  EXPECT_EQ(w.rocks[0].shape, "trimesh");
  EXPECT_NEAR(w.stairs[0].yaw, 3.14159265358979 / 2, 1e-12);
  EXPECT_EQ(w.boxes[0].mass, 2.0);
  EXPECT_NEAR(w.outcome.tip_angle, 50.0 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_EQ(w.mission.size(), 6u);
  EXPECT_EQ(w.mission[3].type, MissionTask::Type::ArmLine);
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

TEST(WorldLoader, FindsWorldsByName) {
  EXPECT_EQ(find_world_file(source_path("worlds/flat.world"), ""), source_path("worlds/flat.world"));
  EXPECT_EQ(find_world_file("flat.world", source_path("worlds")), source_path("worlds") + "/flat.world");
  EXPECT_EQ(find_world_file("no_such.world", source_path("worlds")), "");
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
