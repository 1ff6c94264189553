// The parameter schema (src/sim/world_parameters.cpp): one row gives a world-file attribute and its --set
// key the same range, the same field and the same messages, and every row is documented.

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

// ---- the parameter schema: one row gives an attribute and its --set key the same checks ---------------

namespace mobmanip::sim::test {
namespace {

// `v` as text that reads back as the same double
std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// A world whose <p.element> has p.attribute = value; its line in world_line().
// a mission task's required attributes other than `attribute`
std::string task_required(const std::string& kind, const std::string& attribute) {
  const std::map<std::string, std::pair<std::string, std::string>> required = {
      {"drive_to", {"position", "1 0"}},  {"turn_in_place", {"heading_deg", "90"}},
      {"arm_line", {"to", "0.4 0 0.3"}},  {"arm_joints", {"q_deg", "0 0 0 0 0"}},
      {"reach", {"position", "1 0 0.2"}}, {"wait", {"duration", "1"}}};
  const auto it = required.find(kind);
  if (it == required.end() || it->second.first == attribute) return "";
  return " " + it->second.first + "=\"" + it->second.second + "\"";
}

std::string world_with(const ParameterInfo& p, const std::string& value) {
  const std::string a = " " + p.attribute + "=\"" + value + "\"";
  if (p.element == "world") return "<world" + a + ">\n" + kRover + "<ground/>\n</world>\n";
  if (p.element == "ground") return "<world>\n" + kRover + "<ground" + a + "/>\n</world>\n";
  if (p.element == "camera")
    return "<world>\n" + kRover + "<ground/>\n<camera name=\"c\" eye=\"1 1 1\" target=\"0 0 0\"" + a + "/>\n</world>\n";
  for (const char* kind : {"drive_to", "turn_in_place", "arm_line", "arm_joints", "reach", "wait", "teleop"})
    if (p.element == kind)
      return "<world>\n" + kRover + "<ground/>\n<mission><" + p.element + task_required(kind, p.attribute) + a +
             "/></mission>\n</world>\n";
  if (p.element == "rover") return "<world>\n  <rover urdf=\"../urdf/rover.urdf\"" + a + "/>\n<ground/>\n</world>\n";
  // a soil needs its type and a region small enough for the finest rut grid; a0 +- a1 stays in [0, 1) at
  // either end of each one's range
  if (p.element == "soil") {
    const std::string partner = p.attribute == "a0" ? " a1=\"0\"" : p.attribute == "a1" ? " a0=\"0.5\"" : "";
    return "<world>\n" + kRover + "<ground/>\n<soil type=\"dry_sand\" region=\"0 0 1 1\"" + a + partner +
           "/>\n</world>\n";
  }
  // a bench world has no rover; the load stays above the wheel's weight at either end of their ranges
  if (p.element == "wheel_bench") {
    const std::map<std::string, std::string> partner = {{"load", " wheel_mass=\"0.01\""},
                                                        {"wheel_mass", " load=\"1e5\""},
                                                        {"slip_min", " slip_max=\"0.95\""},
                                                        {"slip_max", " slip_min=\"0\""}};
    const auto it = partner.find(p.attribute);
    return "<world>\n<soil type=\"dry_sand\"/>\n\n<wheel_bench" + a + (it == partner.end() ? "" : it->second) +
           "/>\n</world>\n";
  }
  // a sensor sits in <sensors>; the physics step of 1e-5 s lets every rate of the rows' range through
  for (const char* sensor :
       {"imu", "encoders", "steering", "suspension", "arm_encoders", "wheel_forces", "force_torque"})
    if (p.element == sensor)
      return "<world>\n" + kRover + "<ground/><physics dt=\"0.00001\"/>\n<sensors><" + p.element + a +
             "/></sensors>\n</world>\n";
  return "<world>\n" + kRover + "<ground/>\n<" + p.element + a + "/>\n</world>\n";
}
int world_line(const ParameterInfo& p) {
  return p.element == "world" ? 1 : p.element == "rover" ? 2 : p.element == "ground" ? 3 : 4;
}

// "[lo, hi]", what follows "out of range " in a message
std::string range_of(const std::string& message) {
  const std::size_t at = message.find("out of range ");
  return at == std::string::npos ? "" : message.substr(at + 13);
}

// the InputError message of `--set key=value` on `w`, or ""
std::string set_error(WorldDescription w, const std::string& key, const std::string& value) {
  try {
    apply_world_override(w, key, value);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Every number of a world's one-off elements and of its repeated elements, in a fixed order (listed here
// by hand, apart from the schema): two worlds with the same list agree in every field a row can set.
std::vector<double> numbers_of(const WorldDescription& w) {
  const PhysicsSettings& p = w.physics;
  const ContactSettings& c = w.contact;
  const RoverSpawn& r = w.rover;
  const OutcomeSettings& o = w.outcome;
  std::vector<double> v = {w.duration,
                           static_cast<double>(w.seed),
                           w.telemetry_rate,
                           p.dt,
                           static_cast<double>(p.iterations),
                           p.sor,
                           p.erp,
                           p.cfm,
                           p.slope,
                           p.slope_dir,
                           c.mu,
                           c.mu2,
                           c.slip1,
                           c.slip2,
                           c.stiffness,
                           c.damping,
                           c.obstacle_mu,
                           static_cast<double>(c.max_per_pair),
                           c.surface_layer,
                           c.max_correcting_vel,
                           r.clearance,
                           r.speed,
                           r.wheel_radius,
                           r.wheel_torque,
                           r.no_load_speed,
                           r.steer_gain,
                           r.arm_gain,
                           r.brake_gain,
                           r.passive_friction,
                           r.control_rate,
                           o.tip_angle,
                           o.stuck_time,
                           o.stuck_distance,
                           o.max_linear_speed,
                           o.max_angular_speed};
  for (const auto& h : w.heightfields)
    v.insert(v.end(),
             {h.amplitude, h.feature, static_cast<double>(h.octaves), static_cast<double>(h.seed), h.flat_radius});
  for (const auto& k : w.rocks)
    v.insert(v.end(),
             {static_cast<double>(k.count), static_cast<double>(k.seed), k.density, k.embed, k.size_min, k.size_max});
  for (const auto& s : w.stairs)
    v.insert(v.end(), {s.yaw, static_cast<double>(s.steps), s.rise, s.run, s.width, s.landing});
  for (const auto& m : w.ramps) v.insert(v.end(), {m.yaw, m.length, m.width, m.height});
  v.push_back(w.ground.height);
  for (const auto& b : w.boxes) v.push_back(b.mass);
  for (const auto& m : w.markers) v.push_back(m.radius);
  for (const auto& cam : w.cameras) v.push_back(cam.fov_deg);
  for (const auto& t : w.mission) v.insert(v.end(), {t.speed, t.rate, t.heading, t.tolerance, t.duration, t.timeout});
  for (const SoilSpec& soil : w.soils) {
    const SoilParameters& q = soil.params;
    v.insert(v.end(), {q.n, q.k_c, q.k_phi, q.cohesion, q.friction_angle, q.shear_modulus, q.lateral_shear_modulus,
                       q.max_stress_a0, q.max_stress_a1, q.exit_angle_ratio, soil.cell, soil.damping, soil.rebound,
                       static_cast<double>(soil.points), soil.v_min});
  }
  const WheelBenchElement& b = w.wheel_bench;
  v.insert(v.end(), {b.wheel.radius, b.wheel.width, b.wheel_mass, b.load, b.speed, b.settle, b.measure, b.slip_min,
                     b.slip_max, b.slip_step});
  const ImuSpec& i = w.sensors.imu;
  v.insert(v.end(),
           {i.rate_hz, i.accel_noise_density, i.accel_bias_random_walk, i.gyro_noise_density, i.gyro_bias_random_walk,
            i.accel_range, i.gyro_range, w.sensors.encoders.rate_hz, w.sensors.encoders.ticks_per_rev});
  for (const AngleSensorSpec* a : {&w.sensors.steering, &w.sensors.suspension, &w.sensors.arm_encoders})
    v.insert(v.end(), {a->rate_hz, a->resolution, a->noise});
  const ForceTorqueSpec& f = w.sensors.force_torque;
  v.insert(v.end(),
           {w.sensors.wheel_forces.rate_hz, w.sensors.wheel_forces.noise, f.rate_hz, f.force_noise, f.torque_noise});
  return v;
}

// One case per row of the schema: a value just outside the row's range, below and above, is an error at
// the attribute's line naming it, and the same error range for its --set key; the ends of the range are
// accepted by both.
TEST(WorldSchema, EveryRowChecksTheFileAttributeAndItsKeyAlike) {
  ASSERT_GT(world_file_parameters().size(), 40u);
  for (const ParameterInfo& p : world_file_parameters()) {
    SCOPED_TRACE("<" + p.element + " " + p.attribute + "> " + p.key);
    const std::string base = world_with(p, exact(p.min));
    for (const double bad : {p.min - std::max(1.0, std::fabs(p.min)), p.max + std::max(1.0, std::fabs(p.max))}) {
      const std::string in_file = parse_error(world_with(p, exact(bad)));
      EXPECT_EQ(in_file.rfind(source_path("worlds/bad.world") + ":" + std::to_string(world_line(p)) + ": attribute '" +
                                  p.attribute + "' of <" + p.element + ">: ",
                              0),
                0u)
          << in_file;
      const std::string range = range_of(in_file);
      EXPECT_EQ(range.front(), '[') << in_file;
      if (p.key.empty()) continue;
      const std::string on_line = set_error(parse_world(base, source_path("worlds/schema.world")), p.key, exact(bad));
      EXPECT_EQ(on_line.rfind("option --set: " + p.key + "=", 0), 0u) << on_line;
      EXPECT_EQ(range_of(on_line), range) << on_line;
    }
    for (const double good : {p.min, p.max}) {
      EXPECT_EQ(parse_error(world_with(p, exact(good))), "");
      if (!p.key.empty()) {
        EXPECT_EQ(set_error(parse_world(base, source_path("worlds/schema.world")), p.key, exact(good)), "");
      }
    }
  }
}

// Every row's attribute sets a number of the world, and a key that names an attribute sets the same one:
// the world read with attribute = v equals the world read with it at its minimum and given --set key=v.
TEST(WorldSchema, AnAttributeAndItsKeySetTheSameValue) {
  int keyed = 0;
  for (const ParameterInfo& p : world_file_parameters()) {
    SCOPED_TRACE("<" + p.element + " " + p.attribute + "> " + p.key);
    const double v = p.type == ParameterType::Integer ? std::floor(0.5 * (p.min + p.max)) : 0.3 * p.min + 0.7 * p.max;
    const WorldDescription at_min = parse_world(world_with(p, exact(p.min)), source_path("worlds/schema.world"));
    const WorldDescription from_file = parse_world(world_with(p, exact(v)), source_path("worlds/schema.world"));
    EXPECT_NE(numbers_of(from_file), numbers_of(at_min));
    if (p.key.empty()) continue;
    ++keyed;
    const auto row = std::find_if(world_parameters().begin(), world_parameters().end(),
                                  [&](const ParameterInfo& q) { return q.key == p.key; });
    ASSERT_NE(row, world_parameters().end());
    EXPECT_EQ(row->element, p.element);
    EXPECT_EQ(row->attribute, p.attribute);
    WorldDescription from_key = at_min;
    apply_world_override(from_key, p.key, exact(v));
    EXPECT_EQ(numbers_of(from_key), numbers_of(from_file));
  }
  EXPECT_GE(keyed, 15);
}

// Every attribute of the schema is documented in its element's section of docs/world-format.md (a
// mission task's in its row of the <mission> table).
TEST(WorldSchema, EveryAttributeIsDocumented) {
  std::ifstream in(source_path("docs/world-format.md"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::size_t mission = doc.find("## `<mission>`");
  ASSERT_NE(mission, std::string::npos);
  for (const ParameterInfo& p : world_file_parameters()) {
    const std::size_t task = doc.find("| `<" + p.element + ">` |", mission);
    if (task != std::string::npos && task < doc.find("\n## ", mission + 1)) {
      const std::string row = doc.substr(task, doc.find('\n', task) - task);
      EXPECT_NE(row.find("`" + p.attribute + "`"), std::string::npos) << "<" << p.element << " " << p.attribute << ">";
      continue;
    }
    const std::size_t section = doc.find("# `<" + p.element + ">`");  // its "##" or "###" heading
    ASSERT_NE(section, std::string::npos) << p.element;
    const std::size_t next = doc.find("\n#", section);
    EXPECT_NE(doc.substr(section, next - section).find("| `" + p.attribute + "` |"), std::string::npos)
        << "<" << p.element << " " << p.attribute << ">";
  }
}

// A dynamic rock field's own limit: in the file, the range it states; on the command line, the field.
TEST(WorldSchema, ADynamicRockFieldTakesAtMostItsLimit) {
  expect_error_at("<world>\n" + kRover + "<ground/>\n<rocks dynamic=\"true\" count=\"1001\"/>\n</world>", 4,
                  "attribute 'count' of <rocks>: 1001 is out of range [0, 1000]");
  const WorldDescription w = parse_world("<world>\n" + kRover + "<ground/>\n<rocks dynamic=\"true\"/>\n</world>",
                                         source_path("worlds/r.world"));
  EXPECT_EQ(set_error(w, "rocks.count", "1001"),
            "option --set: rocks.count=1001: the dynamic rock field of line 4 takes at most 1000");
}

}  // namespace
}  // namespace mobmanip::sim::test
