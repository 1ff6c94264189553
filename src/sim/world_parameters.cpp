// The parameter schema of `--set KEY=VALUE`: one row per key (type, unit, default, range, help, what it
// changes), from which applying an override, `--set help` and `--set help --json` are all produced.

#include <cmath>
#include <functional>
#include <sstream>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/world.hpp"
#include "text.hpp"

namespace mobmanip::sim {
namespace {

using detail::format_number;
using detail::quote;
constexpr double kTwoPi = 2.0 * kPi;

struct Parameter {
  ParameterInfo info;
  /// the element the key needs, or "" when the world has it (checked before apply)
  std::function<bool(const WorldDescription&)> present;
  /// applies the parsed value(s) (one for scalars, `count` for lists)
  std::function<void(WorldDescription&, const std::vector<double>&)> apply;
};

bool always(const WorldDescription&) {
  return true;
}

// a scalar key
Parameter scalar(const char* key, ParameterType type, const char* unit, double lo, double hi, double def,
                 const std::string& help, std::function<void(WorldDescription&, double)> set,
                 const char* applies_to = "", std::function<bool(const WorldDescription&)> present = always) {
  Parameter p;
  p.info.key = key;
  p.info.type = type;
  p.info.unit = unit;
  p.info.min = lo;
  p.info.max = hi;
  p.info.default_value = def;
  p.info.applies_to = applies_to;
  p.info.help = help;
  p.present = std::move(present);
  p.apply = [set = std::move(set)](WorldDescription& w, const std::vector<double>& v) { set(w, v[0]); };
  return p;
}

Parameter number(const char* key, const char* unit, double lo, double hi, double def, const char* help,
                 std::function<void(WorldDescription&, double)> set) {
  return scalar(key, ParameterType::Number, unit, lo, hi, def, help, std::move(set));
}

// a key that changes every element of one kind (every <stairs>, every <rocks>)
template <class Member>
Parameter each(const char* key, ParameterType type, const char* unit, double lo, double hi, double def,
               const std::string& help, const char* element, Member member,
               std::function<void(WorldDescription&, double)> set) {
  return scalar(key, type, unit, lo, hi, def, help, std::move(set), element,
                [member](const WorldDescription& w) { return !(w.*member).empty(); });
}

Parameter from_model(Parameter p) {  // the default comes from the URDF
  p.info.has_default = false;
  return p;
}

const std::vector<Parameter>& table() {
  const PhysicsSettings ph;
  const ContactSettings ct;
  const RoverSpawn rv;
  const StairsSpec st;
  const RockField rf;
  const HeightfieldSpec hf;
  const OutcomeSettings oc;
  const WorldDescription wd;
  using T = ParameterType;
  static const std::vector<Parameter> rows = {
      number("physics.dt", "s", kMinDt, kMaxDt, ph.dt, "physics step", [](auto& w, double v) { w.physics.dt = v; }),
      scalar("physics.iterations", T::Integer, "", 1, 500, ph.iterations, "quickstep solver iterations",
             [](auto& w, double v) { w.physics.iterations = static_cast<int>(v); }),
      number("physics.sor", "", 0.1, 2.0, ph.sor, "quickstep over-relaxation",
             [](auto& w, double v) { w.physics.sor = v; }),
      number("physics.erp", "", 0.0, 1.0, ph.erp, "joint error reduction (ERP)",
             [](auto& w, double v) { w.physics.erp = v; }),
      number("physics.cfm", "", 0.0, 1.0, ph.cfm, "joint constraint force mixing (CFM)",
             [](auto& w, double v) { w.physics.cfm = v; }),
      number("friction", "", 0.0, 100.0, ct.mu, "wheel friction: contact.mu and contact.mu2 together",
             [](auto& w, double v) { w.contact.mu = w.contact.mu2 = v; }),
      number("contact.mu", "", 0.0, 100.0, ct.mu, "wheel friction along the rolling direction",
             [](auto& w, double v) { w.contact.mu = v; }),
      number("contact.mu2", "", 0.0, 100.0, ct.mu2, "wheel friction along the axle",
             [](auto& w, double v) { w.contact.mu2 = v; }),
      number("contact.slip1", "m/(s N)", 0.0, 1.0, ct.slip1, "longitudinal force-dependent slip",
             [](auto& w, double v) { w.contact.slip1 = v; }),
      number("contact.slip2", "m/(s N)", 0.0, 1.0, ct.slip2, "lateral force-dependent slip",
             [](auto& w, double v) { w.contact.slip2 = v; }),
      number("contact.stiffness", "N/m", 1.0, 1e12, ct.stiffness, "normal contact stiffness",
             [](auto& w, double v) { w.contact.stiffness = v; }),
      number("contact.damping", "N s/m", 0.0, 1e12, ct.damping, "normal contact damping",
             [](auto& w, double v) { w.contact.damping = v; }),
      number("contact.obstacle_mu", "", 0.0, 100.0, ct.obstacle_mu, "friction of non-wheel contacts",
             [](auto& w, double v) { w.contact.obstacle_mu = v; }),
      number("speed", "m/s", 0.0, 5.0, rv.speed, "cruise speed of drive tasks",
             [](auto& w, double v) { w.rover.speed = v; }),
      from_model(number("wheel_radius", "m", 0.01, 2.0, 0.0, "radius of every wheel (default: the URDF's)",
                        [](auto& w, double v) { w.rover.wheel_radius = v; })),
      from_model(number("wheel_torque", "N m", 0.0, 1e5, 0.0,
                        "wheel motor torque limit (default and 0: the URDF's effort limit)",
                        [](auto& w, double v) { w.rover.wheel_torque = v; })),
      number("rover.x", "m", -kMaxCoordinate, kMaxCoordinate, rv.position.x(), "spawn x",
             [](auto& w, double v) { w.rover.position.x() = v; }),
      number("rover.y", "m", -kMaxCoordinate, kMaxCoordinate, rv.position.y(), "spawn y",
             [](auto& w, double v) { w.rover.position.y() = v; }),
      number("rover.yaw_deg", "deg", -360.0, 360.0, rv.rpy.z() / kDegToRad, "spawn heading",
             [](auto& w, double v) { w.rover.rpy.z() = v * kDegToRad; }),
      number("rover.control_rate", "Hz", 1.0, 10000.0, rv.control_rate, "controller rate",
             [](auto& w, double v) { w.rover.control_rate = v; }),
      each("step_height", T::Number, "m", kMinExtent, 5.0, st.rise, "rise of every stairs step", "stairs",
           &WorldDescription::stairs, [](auto& w, double v) {
             for (auto& s : w.stairs) s.rise = v;
           }),
      each("stairs.run", T::Number, "m", 0.01, 50.0, st.run, "tread depth of every stairs step", "stairs",
           &WorldDescription::stairs, [](auto& w, double v) {
             for (auto& s : w.stairs) s.run = v;
           }),
      each("rocks.count", T::Integer, "", 0, kMaxStaticRocks, rf.count,
           "rocks of every rock field (a dynamic field takes at most " + std::to_string(kMaxDynamicRocks) + ")", "rocks",
           &WorldDescription::rocks, [](auto& w, double v) {
             for (const auto& r : w.rocks)  // every field checked before any changes: a rejected value changes nothing
               if (r.dynamic && v > kMaxDynamicRocks)
                 throw InputError("option --set: rocks.count=" + format_number(v) + ": the dynamic rock field of line " +
                                  std::to_string(r.line) + " takes at most " + std::to_string(kMaxDynamicRocks));
             for (auto& r : w.rocks) r.count = static_cast<int>(v);
           }),
      each("rocks.size_max", T::Number, "m", kMinExtent, 10.0, rf.size_max, "largest rock diameter", "rocks",
           &WorldDescription::rocks, [](auto& w, double v) {
             for (auto& r : w.rocks) {
               r.size_max = v;
               r.size_min = std::min(r.size_min, v);
             }
           }),
      each("terrain.amplitude", T::Number, "m", 0.0, 100.0, hf.amplitude, "amplitude of every heightfield",
           "heightfield", &WorldDescription::heightfields, [](auto& w, double v) {
             for (auto& h : w.heightfields) h.amplitude = v;
           }),
      scalar("suspension.locked", T::Boolean, "", 0, 1, rv.suspension_locked ? 1 : 0,
             "1: rocker and bogie joints held rigid at their spawn angles, 0: free",
             [](auto& w, double v) { w.rover.suspension_locked = v != 0.0; }),
      number("slope_deg", "deg", 0.0, 89.0, ph.slope / kDegToRad, "ground slope: gravity tilted as on a uniform slope",
             [](auto& w, double v) { w.physics.slope = v * kDegToRad; }),
      number("slope_dir_deg", "deg", -360.0, 360.0, ph.slope_dir / kDegToRad,
             "uphill direction of slope_deg, from world +x towards +y",
             [](auto& w, double v) { w.physics.slope_dir = v * kDegToRad; }),
      number("telemetry.rate", "Hz", 0.1, 10000.0, wd.telemetry_rate, "telemetry rows per simulated second",
             [](auto& w, double v) { w.telemetry_rate = v; }),
      number("outcome.tip_angle_deg", "deg", 1.0, 180.0, oc.tip_angle / kDegToRad, "tip-over angle of roll or pitch",
             [](auto& w, double v) { w.outcome.tip_angle = v * kDegToRad; }),
      number("outcome.stuck_time", "s", 0.1, 1e6, oc.stuck_time, "time without progress that counts as stuck",
             [](auto& w, double v) { w.outcome.stuck_time = v; }),
  };
  return rows;
}

// arm.q=a,b,c,d,e: the one list key (the joint limits are checked when the rover model is loaded)
Parameter arm_q_row() {
  Parameter p;
  p.info.key = "arm.q";
  p.info.type = ParameterType::List;
  p.info.unit = "rad";
  p.info.min = -kTwoPi;
  p.info.max = kTwoPi;
  p.info.default_value = 0.0;
  p.info.count = 5;
  p.info.help = "initial arm joints a,b,c,d,e within the joint limits; the servos hold them";
  p.present = always;
  p.apply = [](WorldDescription& w, const std::vector<double>& q) {
    for (int i = 0; i < 5; ++i) w.rover.arm_q[i] = q[static_cast<std::size_t>(i)];
    w.rover.has_arm_q = true;
  };
  return p;
}

const std::vector<Parameter>& all_rows() {
  static const std::vector<Parameter> rows = [] {
    std::vector<Parameter> r = table();
    r.push_back(arm_q_row());
    return r;
  }();
  return rows;
}

std::string range_text(const ParameterInfo& p) {
  return "[" + format_number(p.min) + ", " + format_number(p.max) + "]";
}

// the values of `text` for parameter p, checked against its type and range
std::vector<double> parse_value(const ParameterInfo& p, const std::string& text) {
  const std::string shown = text.size() > 60 ? text.substr(0, 60) + "..." : text;
  const std::string what = "option --set: " + p.key + "=" + shown;
  std::vector<std::string> parts;
  if (p.type == ParameterType::List) {
    std::string tok;
    std::istringstream in(text);
    while (std::getline(in, tok, ',')) parts.push_back(tok);
    if (!text.empty() && text.back() == ',') parts.emplace_back();
    if (static_cast<int>(parts.size()) != p.count)
      throw InputError(what + ": expected " + std::to_string(p.count) + " comma-separated numbers (" + p.unit + ")");
  } else {
    parts.push_back(text);
  }
  std::vector<double> out;
  for (const auto& part : parts) {
    double v = 0.0;
    if (!detail::parse_finite(part, v)) throw InputError(what + ": bad number " + quote(part));
    if (p.type != ParameterType::Number && p.type != ParameterType::List && v != std::floor(v))
      throw InputError(what + " is not an integer");
    if (v < p.min || v > p.max) throw InputError(what + " is out of range " + range_text(p));
    out.push_back(v);
  }
  return out;
}

std::string default_text(const ParameterInfo& p) {
  if (!p.has_default) return "URDF";
  std::string t = format_number(p.default_value);
  if (p.type == ParameterType::List)
    for (int i = 1; i < p.count; ++i) t += "," + format_number(p.default_value);
  return t;
}

}  // namespace

const char* to_string(ParameterType type) {
  switch (type) {
    case ParameterType::Number: return "number";
    case ParameterType::Integer: return "integer";
    case ParameterType::Boolean: return "boolean";
    case ParameterType::List: return "list";
  }
  return "number";
}

const std::vector<ParameterInfo>& world_parameters() {
  static const std::vector<ParameterInfo> infos = [] {
    std::vector<ParameterInfo> out;
    for (const auto& r : all_rows()) out.push_back(r.info);
    return out;
  }();
  return infos;
}

void apply_world_override(WorldDescription& world, const std::string& key, const std::string& value) {
  for (const auto& row : all_rows()) {
    if (key != row.info.key) continue;
    const std::vector<double> v = parse_value(row.info, value);
    if (!row.present(world))
      throw InputError("option --set: " + key + ": the world has no <" + row.info.applies_to + "> (" + world.path +
                       ")");
    row.apply(world, v);
    return;
  }
  std::string list;
  for (const auto& row : all_rows()) list += (list.empty() ? "" : ", ") + row.info.key;
  throw InputError("option --set: unknown key " + quote(key) + " (known: " + list + "; see --set help)");
}

std::string world_parameters_text() {
  std::ostringstream o;
  char line[512];
  std::snprintf(line, sizeof line, "  %-22s %-8s %-8s %-12s %-22s %s\n", "KEY", "TYPE", "UNIT", "DEFAULT", "RANGE",
                "HELP");
  o << line;
  for (const auto& p : world_parameters()) {
    std::string help = p.help;
    if (!p.applies_to.empty()) help += " (needs <" + p.applies_to + ">)";
    std::snprintf(line, sizeof line, "  %-22s %-8s %-8s %-12s %-22s %s\n", p.key.c_str(), to_string(p.type),
                  p.unit.empty() ? "-" : p.unit.c_str(), default_text(p).c_str(), range_text(p).c_str(), help.c_str());
    o << line;
  }
  return o.str();
}

std::string world_parameters_json() {
  std::ostringstream o;
  o << "{\"parameters\": [";
  bool first = true;
  for (const auto& p : world_parameters()) {
    o << (first ? "\n" : ",\n") << "  {\"key\": " << detail::json_string(p.key) << ", \"type\": \"" << to_string(p.type)
      << "\", \"unit\": " << detail::json_string(p.unit)
      << ", \"default\": " << (p.has_default ? detail::json_number(p.default_value) : "null")
      << ", \"min\": " << detail::json_number(p.min) << ", \"max\": " << detail::json_number(p.max);
    if (p.type == ParameterType::List) o << ", \"count\": " << p.count;
    o << ", \"applies_to\": " << detail::json_string(p.applies_to) << ", \"help\": " << detail::json_string(p.help)
      << "}";
    first = false;
  }
  o << "\n]}\n";
  return o.str();
}

}  // namespace mobmanip::sim
