// The rover's parts by role: the <mobmanip_rover> element of a URDF, checked, or the conventional names.
#include "rover_roles.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "mobmanip/sim/world.hpp"
#include "sensors_reader.hpp"

namespace mobmanip::sim::urdf_detail {
namespace {

constexpr const char* kElement = "mobmanip_rover";
const char* const kSides[2] = {"left", "right"};

/// Every spec of `s` marked as declared in `file` (its messages then name the URDF, not the world).
void declared_in(SensorsSpec& s, const std::string& file) {
  for_each_single_sensor([&](const char*, auto member) { (s.*member).file = file; });
  for (LidarSpec& l : s.lidars) l.file = file;
  for (CameraSensorSpec& c : s.cameras) c.file = file;
}

/// Reads one <mobmanip_rover>; one object so that every step reaches the source and what was read.
class RolesReader {
 public:
  RolesReader(const Source& src, const tinyxml2::XMLElement* root) : src_(src), root_(root) {
    roles_.line = root->GetLineNum();
    roles_.has_arm = false;
  }

  RoverRoles read() {
    check_attributes(root_, {"version"});
    const char* version = root_->Attribute("version");
    if (version == nullptr || std::strcmp(version, "1") != 0)
      fail(root_, std::string("<") + kElement + "> needs version=\"1\"" +
                      (version ? std::string(", has \"") + version + "\"" : std::string()));
    for (const auto* e = root_->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) read_child(e);
    check_complete();
    check_distinct();
    return roles_;
  }

 private:
  [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& message) const {
    src_.fail(e->GetLineNum(), message);
  }

  void check_attributes(const tinyxml2::XMLElement* e, std::initializer_list<const char*> allowed) const {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      bool known = false;
      for (const char* name : allowed) known = known || std::strcmp(name, a->Name()) == 0;
      if (!known) fail(e, std::string("<") + e->Name() + "> has an unknown attribute " + a->Name());
    }
  }

  /// The attribute `name` of `e` as a role, which must be present and not empty.
  Role role(const tinyxml2::XMLElement* e, const char* name) const {
    const char* v = e->Attribute(name);
    if (v == nullptr || *v == '\0') fail(e, std::string("<") + e->Name() + "> needs a " + name + " attribute");
    return Role{v, e->GetLineNum()};
  }

  void read_child(const tinyxml2::XMLElement* e) {
    const std::string kind = e->Name();
    if (kind == "wheel") {
      read_wheel(e);
    } else if (kind == "rocker" || kind == "bogie") {
      check_attributes(e, {"side", "joint"});
      std::array<Role, 2>& slot = kind == "rocker" ? roles_.rocker : roles_.bogie;
      const int s = side(e);
      if (!slot[static_cast<std::size_t>(s)].name.empty())
        fail(e, "<" + kind + " side=\"" + kSides[s] + "\"> given twice (first at line " +
                    std::to_string(slot[static_cast<std::size_t>(s)].line) + ")");
      slot[static_cast<std::size_t>(s)] = role(e, "joint");
    } else if (kind == "differential") {
      check_attributes(e, {"joint"});
      if (!roles_.differential.name.empty()) fail(e, "<differential> given twice");
      roles_.differential = role(e, "joint");
    } else if (kind == "arm") {
      read_arm(e);
    } else if (kind == "drive") {
      read_drive(e);
    } else if (kind == "sensors") {
      read_sensors(e);
    } else {
      fail(e, "unknown element <" + kind + "> in <" + kElement +
                  "> (allowed: wheel, rocker, bogie, differential, arm, drive, sensors)");
    }
  }

  int side(const tinyxml2::XMLElement* e) const {
    const char* v = e->Attribute("side");
    for (int s = 0; s < 2; ++s)
      if (v != nullptr && std::strcmp(v, kSides[s]) == 0) return s;
    fail(e, std::string("<") + e->Name() + "> side must be left or right" +
                (v ? std::string(", is \"") + v + "\"" : std::string()));
  }

  void read_wheel(const tinyxml2::XMLElement* e) {
    check_attributes(e, {"number", "joint", "steer"});
    int number = 0;
    if (e->QueryIntAttribute("number", &number) != tinyxml2::XML_SUCCESS || number < 1 || number > kWheelCount)
      fail(e, "<wheel> number must be 1 .. 6 (Table 2: 1 front left .. 3 rear left, 4 rear right .. 6 front right)");
    const auto w = static_cast<std::size_t>(number - 1);
    if (!roles_.wheel[w].name.empty())
      fail(e, "<wheel number=\"" + std::to_string(number) + "\"> given twice (first at line " +
                  std::to_string(roles_.wheel[w].line) + ")");
    roles_.wheel[w] = role(e, "joint");
    const RockerBogieGeometry table2;
    const bool has_steer = e->Attribute("steer") != nullptr;
    if (table2.steerable[w] && !has_steer)
      fail(e, "<wheel number=\"" + std::to_string(number) + "\"> is a corner wheel: it needs a steer joint");
    if (!table2.steerable[w] && has_steer)
      fail(e, "<wheel number=\"" + std::to_string(number) + "\"> is a middle wheel: it does not steer");
    if (has_steer) roles_.steer[w] = role(e, "steer");
  }

  // <drive no_load_speed="rad/s">: the drive motors' torque-speed line
  void read_drive(const tinyxml2::XMLElement* e) {
    check_attributes(e, {"no_load_speed"});
    if (roles_.drive_line != 0)
      fail(e, "<drive> given twice (first at line " + std::to_string(roles_.drive_line) + ")");
    roles_.drive_line = e->GetLineNum();
    const char* text = e->Attribute("no_load_speed");
    if (text == nullptr) fail(e, "<drive> needs a no_load_speed attribute (rad/s)");
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(v) || v <= 0.0)
      fail(e, std::string("<drive> no_load_speed must be a positive number of rad/s, is \"") + text + "\"");
    roles_.no_load_speed = v;
  }

  // <sensors>: the world file's element (one reader for both); the rates wait for the world's physics dt
  void read_sensors(const tinyxml2::XMLElement* e) {
    if (roles_.sensors_line != 0)
      fail(e, "<sensors> given twice (first at line " + std::to_string(roles_.sensors_line) + ")");
    roles_.sensors_line = e->GetLineNum();
    roles_.sensors = detail::read_sensors_element(e, src_.file);
    declared_in(roles_.sensors, src_.file);
    check_sensors(roles_.sensors, kMinDt, src_.file);
  }

  void read_arm(const tinyxml2::XMLElement* e) {
    check_attributes(e, {"base", "tool"});
    if (roles_.has_arm) fail(e, "<arm> given twice");
    roles_.has_arm = true;
    roles_.arm_base = role(e, "base");
    roles_.tool = role(e, "tool");
    for (const auto* j = e->FirstChildElement(); j != nullptr; j = j->NextSiblingElement()) {
      if (std::strcmp(j->Name(), "joint") != 0)
        fail(j, std::string("unknown element <") + j->Name() + "> in <arm> (allowed: joint)");
      check_attributes(j, {"name"});
      if (roles_.arm_joints.size() == static_cast<std::size_t>(kMaxArmRoleJoints))
        fail(j, "<arm> has more than " + std::to_string(kMaxArmRoleJoints) + " joints");
      roles_.arm_joints.push_back(role(j, "name"));
    }
  }

  void check_complete() const {
    const std::string where = std::string("<") + kElement + ">";
    for (int w = 0; w < kWheelCount; ++w)
      if (roles_.wheel[static_cast<std::size_t>(w)].name.empty())
        fail(root_, where + " has no <wheel number=\"" + std::to_string(w + 1) + "\">");
    for (int s = 0; s < 2; ++s) {
      if (roles_.rocker[static_cast<std::size_t>(s)].name.empty())
        fail(root_, where + " has no <rocker side=\"" + kSides[s] + "\">");
      if (roles_.bogie[static_cast<std::size_t>(s)].name.empty())
        fail(root_, where + " has no <bogie side=\"" + kSides[s] + "\">");
    }
    if (roles_.differential.name.empty()) fail(root_, where + " has no <differential>");
    if (roles_.differential.name != roles_.rocker[0].name && roles_.differential.name != roles_.rocker[1].name)
      src_.fail(roles_.differential.line, "<differential> joint " + in_quotes(roles_.differential.name) +
                                              " must be one of the two rocker joints");
  }

  /// No joint plays two parts (the differential is a rocker by definition).
  void check_distinct() const {
    std::map<std::string, int> seen;
    const auto add = [&](const Role& r) {
      if (r.name.empty()) return;
      const auto [it, fresh] = seen.emplace(r.name, r.line);
      if (!fresh)
        src_.fail(r.line,
                  "joint " + in_quotes(r.name) + " has two roles (also at line " + std::to_string(it->second) + ")");
    };
    for (const Role& r : roles_.wheel) add(r);
    for (const Role& r : roles_.steer) add(r);
    for (const Role& r : roles_.rocker) add(r);
    for (const Role& r : roles_.bogie) add(r);
    for (const Role& r : roles_.arm_joints) add(r);
  }

  const Source& src_;
  const tinyxml2::XMLElement* root_;
  RoverRoles roles_;
};

}  // namespace

RoverRoles conventional_roles() {
  RoverRoles r;
  const RockerBogieGeometry table2;
  for (int w = 0; w < kWheelCount; ++w) {
    const std::string n = std::to_string(w + 1);
    r.wheel[static_cast<std::size_t>(w)].name = "wheel_" + n + "_joint";
    if (table2.steerable[static_cast<std::size_t>(w)])
      r.steer[static_cast<std::size_t>(w)].name = "steer_" + n + "_joint";
  }
  for (int s = 0; s < 2; ++s) {
    r.rocker[static_cast<std::size_t>(s)].name = std::string("rocker_") + kSides[s] + "_joint";
    r.bogie[static_cast<std::size_t>(s)].name = std::string("bogie_") + kSides[s] + "_joint";
  }
  r.differential.name = r.rocker[1].name;
  r.arm_base.name = "arm_base";
  r.tool.name = "tool";
  for (int i = 0; i < 5; ++i) r.arm_joints.push_back(Role{"arm_joint_" + std::to_string(i + 1), 0});
  return r;
}

RoverRoles read_rover_roles(const Source& src, const tinyxml2::XMLElement* robot) {
  const tinyxml2::XMLElement* e = robot->FirstChildElement(kElement);
  if (e == nullptr) return conventional_roles();
  if (const auto* second = e->NextSiblingElement(kElement))
    src.fail(second->GetLineNum(),
             std::string("a second <") + kElement + "> (the first is at line " + std::to_string(e->GetLineNum()) + ")");
  return RolesReader(src, e).read();
}

}  // namespace mobmanip::sim::urdf_detail
