// World file reader (tinyxml2): every element and attribute of docs/world-format.md, strictly.

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/package_path.hpp"
#include "mobmanip/sim/world.hpp"
#include "sensors_reader.hpp"
#include "text.hpp"
#include "world_element.hpp"
#include "world_schema.hpp"

namespace mobmanip::sim {
namespace {

namespace fs = std::filesystem;
using detail::Element;
using detail::format_number;
using detail::quote;

void check_no_children(const tinyxml2::XMLElement* e, const std::string& file) {
  if (const tinyxml2::XMLElement* c = e->FirstChildElement())
    throw InputError(file + ":" + std::to_string(c->GetLineNum()) + ": unknown element <" + c->Name() + "> inside <" +
                     e->Name() + "> (it takes no child elements)");
}

// tinyxml2's error in words, without its internal names (XML_ERROR_..., ErrorID=)
std::string xml_error_text(const tinyxml2::XMLDocument& doc) {
  using namespace tinyxml2;
  std::string what;
  switch (doc.ErrorID()) {
    case XML_ERROR_PARSING_ELEMENT: what = "an element cannot be read"; break;
    case XML_ERROR_PARSING_ATTRIBUTE: what = "an attribute cannot be read (a missing quote or '=')"; break;
    case XML_ERROR_PARSING_TEXT: what = "text cannot be read"; break;
    case XML_ERROR_PARSING_CDATA: what = "a CDATA section cannot be read"; break;
    case XML_ERROR_PARSING_COMMENT: what = "a comment is not closed"; break;
    case XML_ERROR_PARSING_DECLARATION: what = "the <?xml ...?> declaration cannot be read"; break;
    case XML_ERROR_PARSING_UNKNOWN: what = "an unknown <!...> construct"; break;
    case XML_ERROR_EMPTY_DOCUMENT: what = "the file is empty (no <world> element)"; break;
    case XML_ERROR_MISMATCHED_ELEMENT: what = "an element is closed by the wrong end tag"; break;
    case XML_ELEMENT_DEPTH_EXCEEDED: what = "elements nested too deeply"; break;
    default: what = "the file is not well-formed XML"; break;
  }
  // tinyxml2 ends its message with the element concerned ("...: XMLElement name=rover")
  const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
  const auto at = full.find("name=");
  if (at != std::string::npos) what += " (near <" + full.substr(at + 5, 40) + ">)";
  return what;
}

// names of one kind must differ (a second "w" in the summary's goals could not be told apart)
void unique_name(const std::string& file, int line, const std::string& kind, const std::string& name,
                 std::map<std::string, int>& seen) {
  const std::string where = file + ":" + std::to_string(line) + ": ";
  if (name.empty()) throw InputError(where + "attribute 'name' of <" + kind + "> is empty");
  const auto [it, fresh] = seen.emplace(name, line);
  if (!fresh)
    throw InputError(where + "<" + kind + "> name " + quote(name) + " is already used on line " +
                     std::to_string(it->second));
}

// The attributes <element> takes: the schema's (world_parameters.cpp) and `others`.
std::set<std::string> attributes(const std::string& element, std::initializer_list<const char*> others) {
  std::set<std::string> out(others.begin(), others.end());
  for (const auto& row : detail::schema_rows())
    if (row.info.element == element) out.insert(row.info.attribute);
  return out;
}

// Every schema attribute of <element> that `e` has, range-checked as its row says, into element `index`
// of its kind in the world (0 for a one-off element).
void read_schema_attributes(const Element& e, const std::string& element, WorldDescription& w, std::size_t index = 0) {
  for (const auto& row : detail::schema_rows()) {
    if (row.info.element != element) continue;
    double value = row.get(w, index);
    const double hi = row.element_max ? std::min(row.info.max, row.element_max(w, index, nullptr)) : row.info.max;
    e.scalar(row.info.attribute.c_str(), value, row.info.min, hi, row.info.type == ParameterType::Integer);
    row.set(w, index, value);
  }
}

// The schema rows' defaults of <element> into element `index` of its kind (a task takes its kind's).
void set_schema_defaults(const std::string& element, WorldDescription& w, std::size_t index) {
  for (const auto& row : detail::schema_rows())
    if (row.info.element == element) row.set(w, index, row.info.default_value);
}

struct TaskKind {
  const char* element;
  MissionTask::Type type;
  std::array<const char*, 4> others;  // the attributes besides the schema's numbers (null: none)
};

const TaskKind kTaskKinds[] = {
    {"drive_to", MissionTask::Type::DriveTo, {"name", "position"}},
    {"turn_in_place", MissionTask::Type::TurnInPlace, {"name"}},
    {"arm_line", MissionTask::Type::ArmLine, {"name", "from", "to", "frame"}},
    {"arm_joints", MissionTask::Type::ArmJoints, {"name", "q_deg"}},
    {"reach", MissionTask::Type::Reach, {"name", "position"}},
    {"wait", MissionTask::Type::Wait, {"name"}},
    {"teleop", MissionTask::Type::Teleop, {"name", "device"}},
};

// what a task has besides its numbers: the required attributes, points, joints and choices
void read_task_shape(const Element& e, MissionTask& task) {
  switch (task.type) {
    case MissionTask::Type::DriveTo: {
      e.require("position");
      const auto p = e.numbers("position", 2);
      task.point = Eigen::Vector3d(p[0], p[1], 0.0);
      break;
    }
    case MissionTask::Type::TurnInPlace: e.require("heading_deg"); break;
    case MissionTask::Type::ArmLine:
      e.require("to");
      e.vec3("to", task.point);
      task.has_from = e.has("from");
      e.vec3("from", task.from);
      e.choice("frame", task.frame, {{"arm", TaskFrame::Arm}, {"body", TaskFrame::Body}, {"world", TaskFrame::World}});
      break;
    case MissionTask::Type::ArmJoints: {
      e.require("q_deg");
      const auto q = e.numbers("q_deg", 5);
      for (int i = 0; i < 5; ++i) task.q[i] = q[static_cast<std::size_t>(i)] * kDegToRad;
      break;
    }
    case MissionTask::Type::Reach:
      e.require("position");
      e.vec3("position", task.point);
      break;
    case MissionTask::Type::Teleop:
      e.choice("device", task.device,
               {std::pair<const char*, std::string>{"auto", "auto"},
                {"joystick", "joystick"},
                {"keyboard", "keyboard"},
                {"none", "none"}});
      break;
    case MissionTask::Type::Wait: e.require("duration"); break;
  }
}

void read_mission(const tinyxml2::XMLElement* m, const std::string& file, WorldDescription& w) {
  Element(m, file, {});
  int index = 0;
  std::map<std::string, int> task_names;  // the tasks are the summary's goals: one name each
  for (const tinyxml2::XMLElement* t = m->FirstChildElement(); t; t = t->NextSiblingElement(), ++index) {
    check_no_children(t, file);
    const std::string kind = t->Name();
    const TaskKind* k = std::find_if(std::begin(kTaskKinds), std::end(kTaskKinds),
                                     [&](const TaskKind& c) { return kind == c.element; });
    if (k == std::end(kTaskKinds)) {
      std::string allowed;
      for (const TaskKind& c : kTaskKinds) allowed += std::string(allowed.empty() ? "" : ", ") + c.element;
      throw InputError(file + ":" + std::to_string(t->GetLineNum()) + ": unknown element <" + kind +
                       "> in <mission> (allowed: " + allowed + ")");
    }
    std::set<std::string> names = attributes(kind, {});
    for (const char* a : k->others)
      if (a) names.insert(a);
    const Element e(t, file, names);
    MissionTask task;
    task.line = t->GetLineNum();
    task.type = k->type;
    task.name = kind + "_" + std::to_string(index + 1);
    w.mission.push_back(task);
    const std::size_t at = w.mission.size() - 1;
    set_schema_defaults(kind, w, at);
    read_task_shape(e, w.mission[at]);
    read_schema_attributes(e, kind, w, at);
    MissionTask& read = w.mission[at];
    read.name = e.text("name", read.name);
    unique_name(file, read.line, kind, read.name, task_names);
  }
}

// What reading one world file keeps between its elements.
struct WorldReader {
  const std::string& path;  // as given, for messages
  std::string dir;          // the folder relative paths start from
  WorldDescription& w;
  std::map<std::string, int> box_names, marker_names;
};

void read_physics(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("physics", {"gravity", "space"}));
  auto& p = wr.w.physics;
  read_schema_attributes(e, "physics", wr.w);
  e.vec3("gravity", p.gravity, kMaxGravity);
  e.choice("space", p.space,
           {{"grid", BroadPhase::Grid}, {"quadtree", BroadPhase::QuadTree}, {"hash", BroadPhase::Hash}});
}

void read_contact(const tinyxml2::XMLElement* c, WorldReader& wr) {
  read_schema_attributes(Element(c, wr.path, attributes("contact", {})), "contact", wr.w);
}

void read_rover(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("rover", {"urdf", "preset", "position", "rpy_deg"}));
  if (e.has("urdf") == e.has("preset"))
    e.fail("<rover> needs either urdf (a URDF file) or preset (a rover preset name)");
  auto& r = wr.w.rover;
  e.path("urdf", r.urdf, wr.dir);
  if (e.has("preset")) {
    try {
      r.urdf = find_rover_urdf(e.text("preset"), "preset");
    } catch (const InputError& err) {
      e.fail(err.what());
    }
  }
  e.vec3("position", r.position);
  e.angles3("rpy_deg", r.rpy);
  read_schema_attributes(e, "rover", wr.w);
}

void read_ground(const tinyxml2::XMLElement* c, WorldReader& wr) {
  wr.w.ground.enabled = true;
  read_schema_attributes(Element(c, wr.path, attributes("ground", {})), "ground", wr.w);
}

void read_heightfield(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("heightfield", {"png", "size", "samples", "position"}));
  HeightfieldSpec h;
  h.line = e.line();
  e.path("png", h.png, wr.dir);
  if (e.has("size")) {
    const auto s = e.numbers("size", 2);
    if (s[0] < 0.1 || s[1] < 0.1 || s[0] > kMaxExtent || s[1] > kMaxExtent)
      e.fail(e.attr("size") + ": extents are in [0.1, " + format_number(kMaxExtent) + "] m");
    h.size = Eigen::Vector2d(s[0], s[1]);
  }
  if (e.has("samples")) {
    if (!h.png.empty())
      e.fail("attribute 'samples' of <heightfield>: a PNG heightfield takes its samples from the image");
    const auto s = e.numbers("samples", 2);
    for (double v : s)
      if (v != std::floor(v) || v < 2 || v > 4096)
        e.fail("attribute 'samples' of <heightfield>: integers in [2, 4096]");
    h.samples_x = static_cast<int>(s[0]);
    h.samples_y = static_cast<int>(s[1]);
  }
  if (h.png.empty() &&
      (h.size.x() / (h.samples_x - 1) < kMinHeightfieldCell || h.size.y() / (h.samples_y - 1) < kMinHeightfieldCell))
    e.fail("<heightfield>: cells of " + format_number(h.size.x() / (h.samples_x - 1)) + " x " +
           format_number(h.size.y() / (h.samples_y - 1)) + " m are smaller than " + format_number(kMinHeightfieldCell) +
           " m (fewer samples or a larger size)");
  e.vec3("position", h.position);
  wr.w.heightfields.push_back(h);
  read_schema_attributes(e, "heightfield", wr.w, wr.w.heightfields.size() - 1);
}

void read_rocks(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("rocks", {"size", "region", "dynamic", "shape"}));
  RockField r;
  r.line = e.line();
  e.boolean("dynamic", r.dynamic);
  if (e.has("size")) {
    const auto s = e.numbers("size", 2);
    if (s[0] < kMinExtent || s[1] < s[0] || s[1] > 10.0)
      e.fail(e.attr("size") + ": expected " + format_number(kMinExtent) + " <= min <= max <= 10 (m)");
    r.size_min = s[0];
    r.size_max = s[1];
  }
  if (e.has("region")) {
    const auto g = e.numbers("region", 4, kMaxCoordinate);
    if (g[2] <= g[0] || g[3] <= g[1])
      e.fail("attribute 'region' of <rocks>: expected x_min y_min x_max y_max with max > min");
    r.region = Eigen::Vector4d(g[0], g[1], g[2], g[3]);
  }
  e.choice("shape", r.shape, {{"convex", RockShape::Convex}, {"trimesh", RockShape::TriMesh}});
  wr.w.rocks.push_back(r);
  read_schema_attributes(e, "rocks", wr.w, wr.w.rocks.size() - 1);
}

void read_stairs(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("stairs", {"position"}));
  StairsSpec s;
  s.line = e.line();
  e.vec3("position", s.position);
  wr.w.stairs.push_back(s);
  read_schema_attributes(e, "stairs", wr.w, wr.w.stairs.size() - 1);
}

void read_ramp(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("ramp", {"position"}));
  RampSpec r;
  r.line = e.line();
  e.vec3("position", r.position);
  wr.w.ramps.push_back(r);
  read_schema_attributes(e, "ramp", wr.w, wr.w.ramps.size() - 1);
}

void read_box(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("box", {"name", "position", "size", "rpy_deg", "rgba"}));
  BoxSpec b;
  b.line = e.line();
  b.name = e.text("name", "box_" + std::to_string(wr.w.boxes.size() + 1));
  unique_name(wr.path, e.line(), "box", b.name, wr.box_names);
  e.vec3("position", b.position);
  e.vec3("size", b.size, HUGE_VAL);
  if ((b.size.array() < kMinExtent).any() || (b.size.array() > kMaxExtent).any())
    e.fail(e.attr("size") + ": extents are in [" + format_number(kMinExtent) + ", " + format_number(kMaxExtent) +
           "] m");
  e.angles3("rpy_deg", b.rpy);
  e.rgba("rgba", b.rgba);
  wr.w.boxes.push_back(b);
  read_schema_attributes(e, "box", wr.w, wr.w.boxes.size() - 1);
}

void read_marker(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("marker", {"name", "position", "rgba"}));
  MarkerSpec m;
  m.name = e.text("name", "marker_" + std::to_string(wr.w.markers.size() + 1));
  unique_name(wr.path, e.line(), "marker", m.name, wr.marker_names);
  if (static_cast<int>(wr.w.markers.size()) >= kMaxMarkers)
    e.fail("more than " + std::to_string(kMaxMarkers) + " markers (docs/world-format.md, limits)");
  e.vec3("position", m.position);
  e.rgba("rgba", m.rgba);
  wr.w.markers.push_back(m);
  read_schema_attributes(e, "marker", wr.w, wr.w.markers.size() - 1);
}

void read_camera(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, attributes("camera", {"name", "eye", "target"}));
  e.require("name");
  e.require("eye");
  e.require("target");
  CameraSpec cam;
  cam.line = e.line();
  cam.name = e.text("name");
  if (cam.name.empty()) e.fail("attribute 'name' of <camera> is empty");
  if (cam.name == "chase" || cam.name == "side" || cam.name == "top" || cam.name == "fixed")
    e.fail("attribute 'name' of <camera>: '" + cam.name + "' is a built-in camera (chase, side, top, fixed)");
  for (const auto& other : wr.w.cameras)
    if (other.name == cam.name)
      e.fail("attribute 'name' of <camera>: '" + cam.name + "' is already used on line " + std::to_string(other.line));
  e.vec3("eye", cam.eye);
  e.vec3("target", cam.target);
  if ((cam.target - cam.eye).norm() < 1e-6) e.fail("<camera>: 'eye' and 'target' must differ");
  wr.w.cameras.push_back(cam);
  read_schema_attributes(e, "camera", wr.w, wr.w.cameras.size() - 1);
}

void read_outcome(const tinyxml2::XMLElement* c, WorldReader& wr) {
  read_schema_attributes(Element(c, wr.path, attributes("outcome", {})), "outcome", wr.w);
}

void read_telemetry(const tinyxml2::XMLElement* c, WorldReader& wr) {
  const Element e(c, wr.path, attributes("telemetry", {"loads"}));
  read_schema_attributes(e, "telemetry", wr.w);
  e.boolean("loads", wr.w.telemetry_loads);
}

// <sensors> (a world's, or a rover URDF's through read_sensors_element()): each sensor at most once, none
// with children.

// The name, link, mount and rate of a sensor element (<lidar>, <camera>): `count` of its kind so far,
// `names` theirs; the name names a file or folder (`names_what`), so it holds only [A-Za-z0-9_-].
template <class Spec>
void read_mount(const Element& e, const std::string& file, const std::string& kind, std::map<std::string, int>& names,
                std::size_t count, const char* names_what, Spec& spec) {
  spec.name = e.text("name", kind + "_" + std::to_string(count + 1));
  spec.named = e.has("name");
  unique_name(file, e.line(), kind, spec.name, names);
  const auto file_char = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'; };
  if (!std::all_of(spec.name.begin(), spec.name.end(), file_char))
    e.fail("attribute 'name' of <" + kind + ">: " + quote(spec.name) +
           " may hold only letters, digits, '_' and '-' (it names " + names_what + ")");
  spec.link = e.text("link", spec.link);
  if (e.has("link") && spec.link.empty()) e.fail("attribute 'link' of <" + kind + "> is empty");
  e.vec3("xyz", spec.xyz, 100.0);
  e.angles3("rpy_deg", spec.rpy);
  e.number("rate_hz", spec.rate_hz, 0.1, 1.0 / kMinDt);
}

// a <lidar> of <sensors>: mount, rays, ranges, noise (the cross checks are check_sensors()'s)
void read_lidar(const tinyxml2::XMLElement* t, const std::string& file, SensorsSpec& s,
                std::map<std::string, int>& names) {
  Element e(t, file,
            {"name", "link", "xyz", "rpy_deg", "rate_hz", "beams", "channels", "azimuth_min_deg", "azimuth_max_deg",
             "elevation_min_deg", "elevation_max_deg", "range_min", "range_max", "noise"});
  LidarSpec l;
  l.line = e.line();
  read_mount(e, file, "lidar", names, s.lidars.size(), "the scan file NAME.scan", l);
  double beams = l.beams, channels = l.channels;
  e.scalar("beams", beams, 1.0, 65536.0, true);
  e.scalar("channels", channels, 1.0, 1024.0, true);
  l.beams = static_cast<int>(beams);
  l.channels = static_cast<int>(channels);
  e.angle("azimuth_min_deg", l.azimuth_min, -360.0, 360.0);
  e.angle("azimuth_max_deg", l.azimuth_max, -360.0, 360.0);
  e.angle("elevation_min_deg", l.elevation_min, -90.0, 90.0);
  e.angle("elevation_max_deg", l.elevation_max, -90.0, 90.0);
  e.number("range_min", l.range_min, 0.0, 1e4);
  e.number("range_max", l.range_max, 1e-3, 1e4);
  e.number("noise", l.noise, 0.0, 10.0);
  s.lidars.push_back(l);
}

// a <camera> of <sensors>: mount, image size, intrinsics, depth (the cross checks are check_sensors()'s)
void read_camera(const tinyxml2::XMLElement* t, const std::string& file, SensorsSpec& s,
                 std::map<std::string, int>& names) {
  Element e(t, file,
            {"name", "link", "xyz", "rpy_deg", "rate_hz", "width", "height", "fov_deg", "near", "far", "depth",
             "depth_noise"});
  CameraSensorSpec c;
  c.line = e.line();
  read_mount(e, file, "camera", names, s.cameras.size(), "the image folder DIR/NAME/", c);
  double width = c.width, height = c.height;
  e.scalar("width", width, 1.0, kMaxCameraSide, true);
  e.scalar("height", height, 1.0, kMaxCameraSide, true);
  c.width = static_cast<int>(width);
  c.height = static_cast<int>(height);
  e.angle("fov_deg", c.fov_y, -360.0, 360.0);  // (0, 180): check_sensors(), with near < far
  e.number("near", c.near_clip, 1e-3, 1e4);
  e.number("far", c.far_clip, 1e-3, 1e4);
  e.boolean("depth", c.depth);
  e.number("depth_noise", c.depth_noise, 0.0, 10.0);
  s.cameras.push_back(c);
}

// <sensors> of `file` into w.sensors (the schema's rows, which read the sensors' numbers, address a world)
void read_sensors_into(const tinyxml2::XMLElement* c, const std::string& file, WorldDescription& w) {
  Element(c, file, {});
  std::map<std::string, int> lidar_names, camera_names;
  SensorsSpec& s = w.sensors;
  for (const tinyxml2::XMLElement* t = c->FirstChildElement(); t; t = t->NextSiblingElement()) {
    check_no_children(t, file);
    const std::string kind = t->Name();
    if (kind == "lidar") {
      read_lidar(t, file, s, lidar_names);
      continue;
    }
    if (kind == "camera") {
      read_camera(t, file, s, camera_names);
      continue;
    }
    bool* enabled = nullptr;  // the kind's
    int* line = nullptr;
    for_each_single_sensor([&](const char* element, auto member) {
      if (kind != element) return;
      enabled = &(s.*member).enabled;
      line = &(s.*member).line;
    });
    const std::string where = file + ":" + std::to_string(t->GetLineNum()) + ": ";
    if (!enabled) {
      std::string allowed;
      for_each_single_sensor([&](const char* element, auto) { allowed += std::string(element) + ", "; });
      throw InputError(where + "unknown element <" + kind + "> in <sensors> (allowed: " + allowed + "lidar, camera)");
    }
    if (*enabled)
      throw InputError(where + "<" + kind + "> may appear only once (first on line " + std::to_string(*line) + ")");
    const char* text_attribute = kind == "imu" ? "link" : kind == "force_torque" ? "joint" : nullptr;
    Element e(t, file, text_attribute ? attributes(kind, {text_attribute}) : attributes(kind, {}));
    *enabled = true;
    *line = e.line();
    if (text_attribute) {
      std::string& value = kind == "imu" ? s.imu.link : s.force_torque.joint;
      value = e.text(text_attribute, value);
      if (e.has(text_attribute) && value.empty())
        e.fail("attribute '" + std::string(text_attribute) + "' of <" + kind + "> is empty");
    }
    read_schema_attributes(e, kind, w);
  }
}

void read_sensors(const tinyxml2::XMLElement* c, WorldReader& wr) {
  read_sensors_into(c, wr.path, wr.w);
}

// <soil>: a preset (or "custom") with any of its parameters overridden, a region and the rut grid
void read_soil(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path,
            {"type", "region", "cell", "damping", "rebound", "deform", "points", "v_min", "n", "k_c", "k_phi",
             "cohesion", "friction_deg", "shear_modulus", "lateral_shear_modulus", "a0", "a1", "exit_ratio"});
  e.require("type");
  SoilSpec soil;
  soil.line = e.line();
  soil.type = e.text("type");
  if (soil.type == "custom") {
    for (const char* key : {"n", "k_c", "k_phi", "cohesion", "friction_deg", "shear_modulus"})
      if (!e.has(key)) e.fail("<soil type=\"custom\"> needs attribute '" + std::string(key) + "'");
  } else if (!soil_preset(soil.type, soil.params)) {
    e.fail("attribute 'type' of <soil>: unknown soil '" + soil.type + "' (known: " + std::string(kSoilPresetNames) +
           ", custom)");
  }
  SoilParameters& p = soil.params;
  if (soil.type == "custom") p.lateral_shear_modulus = -1.0;  // then K_y = K unless given
  e.number("n", p.n, 1e-3, 3.0);
  e.number("k_c", p.k_c, 0.0, 1e9);
  e.number("k_phi", p.k_phi, 1e-3, 1e10);
  e.number("cohesion", p.cohesion, 0.0, 1e7);
  e.angle("friction_deg", p.friction_angle, 0.0, 80.0);
  e.number("shear_modulus", p.shear_modulus, 1e-5, 1.0);
  if (p.lateral_shear_modulus < 0.0) p.lateral_shear_modulus = p.shear_modulus;
  e.number("lateral_shear_modulus", p.lateral_shear_modulus, 1e-5, 1.0);
  e.number("a0", p.max_stress_a0, 0.0, 0.99);
  e.number("a1", p.max_stress_a1, -0.99, 0.99);
  e.number("exit_ratio", p.exit_angle_ratio, 0.0, 0.99);
  const std::string why = soil_error(p);
  if (!why.empty()) e.fail("<soil>: " + why);
  if (e.has("region")) {
    const auto g = e.numbers("region", 4, kMaxCoordinate);
    if (!(g[2] > g[0] && g[3] > g[1]))
      e.fail("attribute 'region' of <soil>: expected x_min y_min x_max y_max with max > min");
    soil.region = Eigen::Vector4d(g[0], g[1], g[2], g[3]);
  }
  e.number("cell", soil.cell, 1e-3, 1.0);
  const double nodes = (std::floor((soil.region[2] - soil.region[0]) / soil.cell) + 2.0) *
                       (std::floor((soil.region[3] - soil.region[1]) / soil.cell) + 2.0);
  if (nodes > kMaxSoilNodes)
    e.fail("<soil>: the region holds " + format_number(nodes) + " rut-grid nodes of " + format_number(soil.cell) +
           " m, more than " + format_number(kMaxSoilNodes) + " (a larger cell or a smaller region)");
  e.number("damping", soil.damping, 0.0, 1e7);
  e.number("rebound", soil.rebound, 0.0, 1.0);
  e.boolean("deform", soil.deform);
  double points = soil.points;
  e.scalar("points", points, 2.0, 32.0, true);
  soil.points = static_cast<int>(points);
  e.number("v_min", soil.v_min, 1e-4, 1.0);
  wr.w.soils.push_back(soil);
}

// The elements of <world> (but <mission>): each read by its own function; `once` elements may appear once.
struct ElementKind {
  const char* name;
  bool once;
  bool nested;  // it has child elements of its own
  void (*read)(const tinyxml2::XMLElement*, WorldReader&);
};
const ElementKind kWorldElements[] = {
    {"physics", true, false, read_physics},
    {"contact", true, false, read_contact},
    {"rover", true, false, read_rover},
    {"ground", true, false, read_ground},
    {"heightfield", false, false, read_heightfield},
    {"rocks", false, false, read_rocks},
    {"stairs", false, false, read_stairs},
    {"ramp", false, false, read_ramp},
    {"box", false, false, read_box},
    {"soil", false, false, read_soil},
    {"marker", false, false, read_marker},
    {"camera", false, false, read_camera},
    {"outcome", true, false, read_outcome},
    {"telemetry", true, false, read_telemetry},
    {"sensors", true, true, read_sensors},
};

}  // namespace

namespace detail {

SensorsSpec read_sensors_element(const tinyxml2::XMLElement* sensors, const std::string& file) {
  WorldDescription holder;
  read_sensors_into(sensors, file, holder);
  return std::move(holder.sensors);
}

}  // namespace detail

WorldDescription parse_world(const std::string& xml, const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(path + ":" + std::to_string(std::max(1, doc.ErrorLineNum())) +
                     ": malformed XML: " + xml_error_text(doc));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "world")
    throw InputError(path + ":" + std::to_string(root ? root->GetLineNum() : 1) + ": the root element must be <world>");

  WorldDescription w;
  std::error_code ec;
  w.path = fs::absolute(fs::path(path), ec).lexically_normal().string();
  const std::string dir = fs::path(w.path).parent_path().string();
  w.name = fs::path(path).stem().string();
  {
    Element e(root, path, attributes("world", {"name"}));
    w.name = e.text("name", w.name);
    read_schema_attributes(e, "world", w);
  }

  WorldReader reader{path, dir, w, {}, {}};
  std::set<std::string> seen;
  for (const tinyxml2::XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string kind = c->Name();
    const std::string where = path + ":" + std::to_string(c->GetLineNum()) + ": ";
    const bool repeated = !seen.insert(kind).second;
    if (kind == "mission") {
      if (repeated) throw InputError(where + "<mission> may appear only once");
      read_mission(c, path, w);
      continue;
    }
    const ElementKind* k = nullptr;
    for (const auto& candidate : kWorldElements)
      if (kind == candidate.name) k = &candidate;
    if (!k) {
      std::string list;
      for (const auto& candidate : kWorldElements) list += std::string(candidate.name) + ", ";
      throw InputError(where + "unknown element <" + kind + "> in <world> (allowed: " + list + "mission)");
    }
    if (k->once && repeated) throw InputError(where + "<" + kind + "> may appear only once");
    if (!k->nested) check_no_children(c, path);
    k->read(c, reader);
  }
  if (!seen.count("rover"))
    throw InputError(path + ":" + std::to_string(root->GetLineNum()) + ": <world> needs a <rover> element");
  if (!w.ground.enabled && w.heightfields.empty())
    throw InputError(path + ":" + std::to_string(root->GetLineNum()) + ": <world> needs a <ground> or a <heightfield>");
  check_sensors(w.sensors, w.physics.dt, path);
  return w;
}

WorldDescription load_world(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec)) throw InputError(path + ": cannot open the world file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_world(text.str(), path);
}

const char* to_string(BroadPhase value) {
  switch (value) {
    case BroadPhase::Grid: return "grid";
    case BroadPhase::QuadTree: return "quadtree";
    case BroadPhase::Hash: return "hash";
  }
  return "grid";
}

const char* to_string(RockShape value) {
  return value == RockShape::TriMesh ? "trimesh" : "convex";
}

const char* to_string(TaskFrame value) {
  switch (value) {
    case TaskFrame::Arm: return "arm";
    case TaskFrame::Body: return "body";
    case TaskFrame::World: return "world";
  }
  return "arm";
}

Eigen::Matrix3d slope_rotation(const PhysicsSettings& p) {
  if (p.slope == 0.0) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(p.slope_dir, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return rz * Eigen::AngleAxisd(-p.slope, Eigen::Vector3d::UnitY()).toRotationMatrix() * rz.transpose();
}

Eigen::Vector3d effective_gravity(const PhysicsSettings& p) {
  if (p.slope == 0.0) return p.gravity;
  return slope_rotation(p).transpose() * p.gravity;
}

std::string find_world_file(const std::string& name, const std::string& installed_dir) {
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return name;
  const fs::path p(name);
  if (!p.is_relative()) return {};
  // a name without an extension is also tried as NAME.world (--world stairs)
  std::vector<fs::path> names{p};
  if (!p.has_extension()) names.push_back(fs::path(name + ".world"));
  for (const fs::path& n : names) {
    if (n != p && fs::is_regular_file(n, ec)) return n.string();
    const fs::path local = fs::path("worlds") / n;
    if (fs::is_regular_file(local, ec)) return local.string();
    if (!installed_dir.empty()) {
      const fs::path inst = fs::path(installed_dir) / n;
      if (fs::is_regular_file(inst, ec)) return inst.string();
    }
  }
  return {};
}

std::string find_world(const std::string& name, const std::string& what) {
  std::string found = find_world_file(name, "");
  std::string searched = "as given, in ./worlds/";
  for (const auto& dir : data_directories()) {
    if (!found.empty()) break;
    const std::string worlds = (fs::path(dir) / "worlds").string();
    found = find_world_file(name, worlds);
    searched += ", in " + worlds;
  }
  if (found.empty()) throw InputError(what + ": no world file '" + name + "' (looked " + searched + ")");
  return found;
}

}  // namespace mobmanip::sim
