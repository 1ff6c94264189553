// World file reader (tinyxml2): every element and attribute of docs/world-format.md, strictly.

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/package_path.hpp"
#include "mobmanip/sim/world.hpp"
#include "text.hpp"

namespace mobmanip::sim {
namespace {

namespace fs = std::filesystem;
using detail::format_number;
using detail::quote;

// One element being read: checks that only known attributes are present and parses them.
class Element {
 public:
  Element(const tinyxml2::XMLElement* e, const std::string& file, std::set<std::string> allowed) : e_(e), file_(file) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      if (!allowed.count(a->Name())) {
        std::string list;
        for (const auto& n : allowed) list += (list.empty() ? "" : ", ") + n;
        fail("unknown attribute '" + std::string(a->Name()) + "' of <" + e->Name() +
             "> (allowed: " + (list.empty() ? "none" : list) + ")");
      }
    }
  }

  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError(file_ + ":" + std::to_string(e_->GetLineNum()) + ": " + msg);
  }
  int line() const { return e_->GetLineNum(); }
  bool has(const char* name) const { return e_->Attribute(name) != nullptr; }

  std::string text(const char* name, const std::string& fallback = "") const {
    const char* v = e_->Attribute(name);
    return v ? std::string(v) : fallback;
  }

  // a list of finite numbers, each within +-bound; exactly `n` of them when n > 0
  std::vector<double> numbers(const char* name, int n, double bound = HUGE_VAL) const {
    const char* v = e_->Attribute(name);
    std::vector<double> out;
    std::istringstream in(v ? v : "");
    std::string tok;
    while (in >> tok) {
      double x = 0.0;
      if (!detail::parse_finite(tok, x)) fail(attr(name) + ": bad number " + quote(tok));
      if (std::fabs(x) > bound)
        fail(attr(name) + ": " + format_number(x) + " is beyond the limit of +-" + format_number(bound) +
             " (docs/world-format.md, limits)");
      out.push_back(x);
      if (out.size() > 64) fail(attr(name) + ": too many numbers");
    }
    if (n > 0 && static_cast<int>(out.size()) != n)
      fail(attr(name) + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(out.size()) + " (" +
           quote(v ? v : "") + ")");
    return out;
  }
  // "attribute 'size' of <box>", the start of a message about an attribute
  std::string attr(const char* name) const { return "attribute '" + std::string(name) + "' of <" + e_->Name() + ">"; }
  void number(const char* name, double& out, double lo = -HUGE_VAL, double hi = HUGE_VAL) const {
    if (!has(name)) return;
    const double x = numbers(name, 1)[0];
    if (x < lo || x > hi)
      fail(attr(name) + ": " + format_number(x) + " is out of range [" + format_number(lo) + ", " + format_number(hi) +
           "]");
    out = x;
  }
  void angle(const char* name, double& out_rad, double lo_deg = -HUGE_VAL, double hi_deg = HUGE_VAL) const {
    double d = out_rad / kDegToRad;
    number(name, d, lo_deg, hi_deg);
    out_rad = d * kDegToRad;
  }
  void integer(const char* name, int& out, int lo, int hi) const {
    if (!has(name)) return;
    const double x = numbers(name, 1)[0];
    if (x != std::floor(x)) fail(attr(name) + ": " + quote(text(name)) + " is not an integer");
    double d = x;
    number(name, d, lo, hi);
    out = static_cast<int>(d);
  }
  void seed(const char* name, std::uint64_t& out) const {
    if (!has(name)) return;
    int v = 0;
    integer(name, v, 0, 2147483647);
    out = static_cast<std::uint64_t>(v);
  }
  // three numbers; a position (the default bound) lies within +-kMaxCoordinate of the origin
  void vec3(const char* name, Eigen::Vector3d& out, double bound = kMaxCoordinate) const {
    if (!has(name)) return;
    const auto v = numbers(name, 3, bound);
    out = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  void angles3(const char* name, Eigen::Vector3d& out_rad) const {
    if (!has(name)) return;
    const auto v = numbers(name, 3, 360.0);
    out_rad = Eigen::Vector3d(v[0], v[1], v[2]) * kDegToRad;
  }
  void rgba(const char* name, Eigen::Vector4f& out) const {
    if (!has(name)) return;
    const auto v = numbers(name, 4);
    for (int i = 0; i < 4; ++i) {
      if (v[static_cast<std::size_t>(i)] < 0.0 || v[static_cast<std::size_t>(i)] > 1.0)
        fail(attr(name) + ": colour components are in [0, 1]");
      out[i] = static_cast<float>(v[static_cast<std::size_t>(i)]);
    }
  }
  void boolean(const char* name, bool& out) const {
    if (!has(name)) return;
    const std::string v = text(name);
    if (v == "true" || v == "1")
      out = true;
    else if (v == "false" || v == "0")
      out = false;
    else
      fail(attr(name) + ": expected true or false, got " + quote(v));
  }
  // one of the words `options` lists, stored as the value it stands for
  template <class T>
  void choice(const char* name, T& out, std::initializer_list<std::pair<const char*, T>> options) const {
    if (!has(name)) return;
    const std::string v = text(name);
    std::string list;
    for (const auto& [word, value] : options) {
      if (v == word) {
        out = value;
        return;
      }
      list += (list.empty() ? "" : "|") + std::string(word);
    }
    fail(attr(name) + ": " + quote(v) + " is not one of " + list);
  }
  // a file: a path relative to the world file, an absolute one, or package://mobmanip/... (the project's
  // data folder: urdf/, meshes/, worlds/; see package_path.hpp); it must exist
  void path(const char* name, std::string& out, const std::string& world_dir) const {
    if (!has(name)) return;
    const std::string v = text(name);
    if (v.empty()) fail(attr(name) + " is empty");
    fs::path p;
    if (is_package_uri(v)) {
      std::string searched;
      p = resolve_package_uri(v, &searched);
      if (p.empty()) fail("file not found: " + quote(v) + " (looked in " + searched + ")");
    } else {
      if (has_uri_scheme(v)) fail(attr(name) + ": " + quote(v) + ": only package://mobmanip/ paths are known");
      p = fs::path(v);
      if (p.is_relative()) p = fs::path(world_dir) / p;
    }
    p = p.lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) fail("file not found: " + quote(v) + " (" + p.string() + ")");
    out = p.string();
  }
  void require(const char* name) const {
    if (!has(name)) fail("<" + std::string(e_->Name()) + "> needs the attribute '" + name + "'");
  }

 private:
  const tinyxml2::XMLElement* e_;
  const std::string& file_;
};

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

void read_mission(const tinyxml2::XMLElement* m, const std::string& file, WorldDescription& w) {
  Element(m, file, {});
  int index = 0;
  std::map<std::string, int> task_names;  // the tasks are the summary's goals: one name each
  for (const tinyxml2::XMLElement* t = m->FirstChildElement(); t; t = t->NextSiblingElement(), ++index) {
    check_no_children(t, file);
    MissionTask task;
    task.line = t->GetLineNum();
    const std::string kind = t->Name();
    task.name = kind + "_" + std::to_string(index + 1);
    if (kind == "drive_to") {
      Element e(t, file, {"name", "position", "speed", "tolerance", "timeout"});
      e.require("position");
      task.type = MissionTask::Type::DriveTo;
      const auto p = e.numbers("position", 2);
      task.point = Eigen::Vector3d(p[0], p[1], 0.0);
      e.number("speed", task.speed, 0.0, 5.0);
      e.number("tolerance", task.tolerance, 0.001, 10.0);
      e.number("timeout", task.timeout, 0.0, 1e6);
      task.name = e.text("name", task.name);
    } else if (kind == "turn_in_place") {
      Element e(t, file, {"name", "heading_deg", "rate", "tolerance_deg", "timeout"});
      e.require("heading_deg");
      task.type = MissionTask::Type::TurnInPlace;
      e.angle("heading_deg", task.heading, -360.0, 360.0);
      e.number("rate", task.rate, 0.01, 3.0);
      task.tolerance = 2.0 * kDegToRad;
      e.angle("tolerance_deg", task.tolerance, 0.01, 90.0);
      e.number("timeout", task.timeout, 0.0, 1e6);
      task.name = e.text("name", task.name);
    } else if (kind == "arm_line") {
      Element e(t, file, {"name", "from", "to", "frame", "speed", "tolerance", "timeout"});
      e.require("to");
      task.type = MissionTask::Type::ArmLine;
      e.vec3("to", task.point);
      task.has_from = e.has("from");
      e.vec3("from", task.from);
      e.choice("frame", task.frame, {{"arm", TaskFrame::Arm}, {"body", TaskFrame::Body}, {"world", TaskFrame::World}});
      task.speed = 0.05;
      e.number("speed", task.speed, 1e-4, 2.0);
      task.tolerance = 0.005;
      e.number("tolerance", task.tolerance, 1e-4, 1.0);
      e.number("timeout", task.timeout, 0.0, 1e6);
      task.name = e.text("name", task.name);
    } else if (kind == "arm_joints") {
      Element e(t, file, {"name", "q_deg", "duration"});
      e.require("q_deg");
      task.type = MissionTask::Type::ArmJoints;
      const auto q = e.numbers("q_deg", 5);
      for (int i = 0; i < 5; ++i) task.q[i] = q[static_cast<std::size_t>(i)] * kDegToRad;
      task.duration = 2.0;
      e.number("duration", task.duration, 0.01, 1e4);
      task.name = e.text("name", task.name);
    } else if (kind == "reach") {
      Element e(t, file, {"name", "position", "tolerance", "speed", "timeout"});
      e.require("position");
      task.type = MissionTask::Type::Reach;
      e.vec3("position", task.point);
      task.tolerance = 0.01;
      e.number("tolerance", task.tolerance, 1e-4, 1.0);
      task.speed = 0.05;
      e.number("speed", task.speed, 1e-4, 2.0);
      e.number("timeout", task.timeout, 0.0, 1e6);
      task.name = e.text("name", task.name);
    } else if (kind == "teleop") {
      Element e(t, file, {"name", "duration", "speed", "rate", "device"});
      task.type = MissionTask::Type::Teleop;
      task.duration = 60.0;
      e.number("duration", task.duration, 0.0, 1e6);
      task.speed = 0.4;
      e.number("speed", task.speed, 0.01, 5.0);
      task.rate = 0.6;
      e.number("rate", task.rate, 0.01, 5.0);
      e.choice("device", task.device,
               {std::pair<const char*, std::string>{"auto", "auto"},
                {"joystick", "joystick"},
                {"keyboard", "keyboard"},
                {"none", "none"}});
      task.name = e.text("name", task.name);
    } else if (kind == "wait") {
      Element e(t, file, {"name", "duration"});
      e.require("duration");
      task.type = MissionTask::Type::Wait;
      e.number("duration", task.duration, 0.0, 1e6);
      task.name = e.text("name", task.name);
    } else {
      throw InputError(file + ":" + std::to_string(t->GetLineNum()) + ": unknown element <" + kind +
                       "> in <mission> (allowed: drive_to, turn_in_place, arm_line, arm_joints, reach, wait, teleop)");
    }
    unique_name(file, task.line, kind, task.name, task_names);
    w.mission.push_back(task);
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
  Element e(c, wr.path, {"dt", "gravity", "iterations", "sor", "erp", "cfm", "space"});
  auto& p = wr.w.physics;
  e.number("dt", p.dt, kMinDt, kMaxDt);
  e.vec3("gravity", p.gravity, kMaxGravity);
  e.integer("iterations", p.iterations, 1, 500);
  e.number("sor", p.sor, 0.1, 2.0);
  e.number("erp", p.erp, 0.0, 1.0);
  e.number("cfm", p.cfm, 0.0, 1.0);
  e.choice("space", p.space,
           {{"grid", BroadPhase::Grid}, {"quadtree", BroadPhase::QuadTree}, {"hash", BroadPhase::Hash}});
}

void read_contact(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path,
            {"mu", "mu2", "slip1", "slip2", "stiffness", "damping", "obstacle_mu", "max_per_pair", "surface_layer",
             "max_correcting_vel"});
  auto& k = wr.w.contact;
  e.number("mu", k.mu, 0.0, 100.0);
  e.number("mu2", k.mu2, 0.0, 100.0);
  e.number("slip1", k.slip1, 0.0, 1.0);
  e.number("slip2", k.slip2, 0.0, 1.0);
  e.number("stiffness", k.stiffness, 1.0, 1e12);
  e.number("damping", k.damping, 0.0, 1e12);
  e.number("obstacle_mu", k.obstacle_mu, 0.0, 100.0);
  e.integer("max_per_pair", k.max_per_pair, 1, 16);
  e.number("surface_layer", k.surface_layer, 0.0, 0.1);
  e.number("max_correcting_vel", k.max_correcting_vel, 0.0, 100.0);
}

void read_rover(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path,
            {"urdf", "position", "rpy_deg", "clearance", "speed", "wheel_radius", "wheel_torque", "steer_gain",
             "arm_gain", "passive_friction", "control_rate"});
  e.require("urdf");
  auto& r = wr.w.rover;
  e.path("urdf", r.urdf, wr.dir);
  e.vec3("position", r.position);
  e.angles3("rpy_deg", r.rpy);
  e.number("clearance", r.clearance, 0.0, 5.0);
  e.number("speed", r.speed, 0.0, 5.0);
  e.number("wheel_radius", r.wheel_radius, 0.01, 2.0);
  e.number("wheel_torque", r.wheel_torque, 0.0, 1e5);
  e.number("steer_gain", r.steer_gain, 0.1, 1e3);
  e.number("arm_gain", r.arm_gain, 0.1, 1e3);
  e.number("passive_friction", r.passive_friction, 0.0, 1e3);
  e.number("control_rate", r.control_rate, 1.0, 10000.0);
}

void read_ground(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"height"});
  wr.w.ground.enabled = true;
  e.number("height", wr.w.ground.height);
}

void read_heightfield(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path,
            {"png", "size", "samples", "position", "amplitude", "feature", "octaves", "seed", "flat_radius"});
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
  e.number("amplitude", h.amplitude, 0.0, 100.0);
  e.number("feature", h.feature, 1e-3, 1e4);
  e.integer("octaves", h.octaves, 1, 8);
  e.seed("seed", h.seed);
  e.number("flat_radius", h.flat_radius, 0.0, 1e4);
  wr.w.heightfields.push_back(h);
}

void read_rocks(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"count", "seed", "size", "region", "density", "dynamic", "shape", "embed"});
  RockField r;
  r.line = e.line();
  e.boolean("dynamic", r.dynamic);
  e.integer("count", r.count, 0, r.dynamic ? kMaxDynamicRocks : kMaxStaticRocks);
  e.seed("seed", r.seed);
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
  e.number("density", r.density, 1.0, 1e5);
  e.choice("shape", r.shape, {{"convex", RockShape::Convex}, {"trimesh", RockShape::TriMesh}});
  e.number("embed", r.embed, 0.0, 0.9);
  wr.w.rocks.push_back(r);
}

void read_stairs(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"position", "yaw_deg", "steps", "rise", "run", "width", "landing"});
  StairsSpec s;
  s.line = e.line();
  e.vec3("position", s.position);
  e.angle("yaw_deg", s.yaw, -360.0, 360.0);
  e.integer("steps", s.steps, 1, 200);
  e.number("rise", s.rise, kMinExtent, 5.0);
  e.number("run", s.run, 0.01, 50.0);
  e.number("width", s.width, 0.01, 100.0);
  e.number("landing", s.landing, 0.0, 1000.0);
  wr.w.stairs.push_back(s);
}

void read_ramp(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"position", "yaw_deg", "length", "width", "height"});
  RampSpec r;
  r.line = e.line();
  e.vec3("position", r.position);
  e.angle("yaw_deg", r.yaw, -360.0, 360.0);
  e.number("length", r.length, 0.01, 1000.0);
  e.number("width", r.width, 0.01, 1000.0);
  e.number("height", r.height, kMinExtent, 100.0);
  wr.w.ramps.push_back(r);
}

void read_box(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"name", "position", "size", "rpy_deg", "mass", "rgba"});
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
  e.number("mass", b.mass, 0.0, 1e6);
  e.rgba("rgba", b.rgba);
  wr.w.boxes.push_back(b);
}

void read_marker(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"name", "position", "radius", "rgba"});
  MarkerSpec m;
  m.name = e.text("name", "marker_" + std::to_string(wr.w.markers.size() + 1));
  unique_name(wr.path, e.line(), "marker", m.name, wr.marker_names);
  if (static_cast<int>(wr.w.markers.size()) >= kMaxMarkers)
    e.fail("more than " + std::to_string(kMaxMarkers) + " markers (docs/world-format.md, limits)");
  e.vec3("position", m.position);
  e.number("radius", m.radius, 1e-4, 10.0);
  e.rgba("rgba", m.rgba);
  wr.w.markers.push_back(m);
}

void read_camera(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"name", "eye", "target", "fov_deg"});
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
  e.number("fov_deg", cam.fov_deg, 1.0, 170.0);
  wr.w.cameras.push_back(cam);
}

void read_outcome(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"tip_angle_deg", "stuck_time", "stuck_distance", "max_linear_speed", "max_angular_speed"});
  auto& o = wr.w.outcome;
  e.angle("tip_angle_deg", o.tip_angle, 1.0, 180.0);
  e.number("stuck_time", o.stuck_time, 0.1, 1e6);
  e.number("stuck_distance", o.stuck_distance, 0.0, 100.0);
  e.number("max_linear_speed", o.max_linear_speed, 0.1, 1e6);
  e.number("max_angular_speed", o.max_angular_speed, 0.1, 1e7);
}

void read_telemetry(const tinyxml2::XMLElement* c, WorldReader& wr) {
  Element e(c, wr.path, {"rate"});
  e.number("rate", wr.w.telemetry_rate, 0.1, 10000.0);
}

// The elements of <world> (but <mission>): each read by its own function; `once` elements may appear once.
struct ElementKind {
  const char* name;
  bool once;
  void (*read)(const tinyxml2::XMLElement*, WorldReader&);
};
const ElementKind kWorldElements[] = {
    {"physics", true, read_physics},
    {"contact", true, read_contact},
    {"rover", true, read_rover},
    {"ground", true, read_ground},
    {"heightfield", false, read_heightfield},
    {"rocks", false, read_rocks},
    {"stairs", false, read_stairs},
    {"ramp", false, read_ramp},
    {"box", false, read_box},
    {"marker", false, read_marker},
    {"camera", false, read_camera},
    {"outcome", true, read_outcome},
    {"telemetry", true, read_telemetry},
};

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
    Element e(root, path, {"name", "duration", "seed"});
    w.name = e.text("name", w.name);
    e.number("duration", w.duration, 0.0, 1e6);
    e.seed("seed", w.seed);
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
    check_no_children(c, path);
    k->read(c, reader);
  }
  if (!seen.count("rover"))
    throw InputError(path + ":" + std::to_string(root->GetLineNum()) + ": <world> needs a <rover> element");
  if (!w.ground.enabled && w.heightfields.empty())
    throw InputError(path + ":" + std::to_string(root->GetLineNum()) + ": <world> needs a <ground> or a <heightfield>");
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
  if (p.is_relative()) {
    const fs::path local = fs::path("worlds") / p;
    if (fs::is_regular_file(local, ec)) return local.string();
    if (!installed_dir.empty()) {
      const fs::path inst = fs::path(installed_dir) / p;
      if (fs::is_regular_file(inst, ec)) return inst.string();
    }
  }
  return {};
}

}  // namespace mobmanip::sim
