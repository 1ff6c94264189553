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
#include "mobmanip/sim/wheel_bench.hpp"
#include "mobmanip/sim/world.hpp"
#include "sensors_reader.hpp"
#include "soil_reader.hpp"
#include "text.hpp"
#include "world_element.hpp"
#include "world_schema.hpp"

namespace mobmanip::sim {
namespace {

namespace fs = std::filesystem;
using detail::attributes;
using detail::check_no_children;
using detail::Element;
using detail::format_number;
using detail::quote;
using detail::read_schema_attributes;
using detail::set_schema_defaults;
using detail::unique_name;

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

void read_sensors(const tinyxml2::XMLElement* c, WorldReader& wr) {
  detail::read_sensors_into(c, wr.path, wr.w);
}

void read_soil(const tinyxml2::XMLElement* c, WorldReader& wr) {
  detail::read_soil(c, wr.path, wr.w);
}

void read_wheel_bench(const tinyxml2::XMLElement* c, WorldReader& wr) {
  detail::read_wheel_bench(c, wr.path, wr.w);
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
    {"wheel_bench", true, false, read_wheel_bench},
};

// The children of <world>, each read in turn; the line of the first element of each kind.
std::map<std::string, int> read_children(const tinyxml2::XMLElement* root, WorldReader& reader) {
  const std::string& path = reader.path;
  std::map<std::string, int> first_line;
  for (const tinyxml2::XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string kind = c->Name();
    const std::string where = path + ":" + std::to_string(c->GetLineNum()) + ": ";
    const bool repeated = !first_line.emplace(kind, c->GetLineNum()).second;
    if (kind == "mission") {
      if (repeated) throw InputError(where + "<mission> may appear only once");
      read_mission(c, path, reader.w);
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
  return first_line;
}

// A single-wheel bench world (<wheel_bench>): one <soil> and <physics>, nothing that needs a rover, and a
// bench that wheel_bench_spec() accepts.
void check_bench_world(const WorldDescription& w, const tinyxml2::XMLElement* root,
                       const std::map<std::string, int>& first_line, const std::string& path) {
  const std::string bench = "<wheel_bench> (line " + std::to_string(w.wheel_bench.line) + ")";
  const std::pair<const std::string, int>* extra = nullptr;  // the first element a bench has no use for
  for (const auto& kind : first_line)
    if (kind.first != "physics" && kind.first != "soil" && kind.first != "wheel_bench" &&
        (!extra || kind.second < extra->second))
      extra = &kind;
  if (extra)
    throw InputError(path + ":" + std::to_string(extra->second) + ": <" + extra->first +
                     "> has no place in a wheel bench world: " + bench + " takes only <physics> and one <soil>");
  if (root->Attribute("duration"))
    throw InputError(path + ":" + std::to_string(root->GetLineNum()) +
                     ": attribute 'duration' of <world>: a wheel bench world runs until its last slip point " +
                     "(rover_sim --duration cuts it short)");
  if (w.soils.empty())
    throw InputError(path + ":" + std::to_string(w.wheel_bench.line) + ": <wheel_bench> needs a <soil> to run on");
  if (w.soils.size() > 1)
    throw InputError(path + ":" + std::to_string(w.soils[1].line) + ": a wheel bench world takes one <soil> (" + bench +
                     " runs on the first, line " + std::to_string(w.soils[0].line) + ")");
  wheel_bench_spec(w, path);
}

// What a world must hold: a rover world a <rover> and a ground to put it on; a bench world check_bench_world()'s.
void check_world_kind(const WorldDescription& w, const tinyxml2::XMLElement* root,
                      const std::map<std::string, int>& first_line, const std::string& path) {
  if (w.wheel_bench.enabled) return check_bench_world(w, root, first_line, path);
  if (!first_line.count("rover"))
    throw InputError(path + ":" + std::to_string(root->GetLineNum()) +
                     ": <world> needs a <rover> element (or a <wheel_bench>)");
  if (!w.ground.enabled && w.heightfields.empty())
    throw InputError(path + ":" + std::to_string(root->GetLineNum()) + ": <world> needs a <ground> or a <heightfield>");
}

}  // namespace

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
  check_world_kind(w, root, read_children(root, reader), path);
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
