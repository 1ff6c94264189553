// The parameter schema: one row per world-file attribute and `--set KEY=VALUE` key (element, attribute,
// key, type, unit, default, range, help, where the value lives), from which the world file reader's
// numeric attributes, applying an override, `--set help` and `--set help --json` (world_overrides.cpp)
// are all produced.

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/world.hpp"
#include "world_schema.hpp"

namespace mobmanip::sim {
namespace {

using detail::SchemaRow;
using W = WorldDescription;
using T = ParameterType;
constexpr double kTwoPi = 2.0 * kPi;
constexpr const char* kNoKey = "";  // a world-file attribute that `--set` does not reach

/// Where a row's value lives: an element and attribute of the world file, and the field they fill.
struct Place {
  const char* element = "";
  const char* attribute = "";
  const char* applies_to = "";  // for a repeated element: --set needs at least one
  double stored_default = 0.0;  // the field's default, as stored
  std::function<std::size_t(const W&)> count;
  std::function<double(const W&, std::size_t)> get;  // as stored
  std::function<void(W&, std::size_t, double)> set;  // as stored
};

template <class Field>
double as_double(Field v) {
  return static_cast<double>(v);
}

// a default world, built once (a temporary one per row trips GCC's maybe-uninitialized on its strings)
const W& default_world() {
  static const W w;
  return w;
}

// an attribute of <world> or <telemetry>, a field of WorldDescription itself
template <class Field>
Place of_world(const char* element, const char* attribute, Field W::*field) {
  return {element,
          attribute,
          "",
          as_double(default_world().*field),
          [](const W&) -> std::size_t { return 1; },
          [field](const W& w, std::size_t) { return as_double(w.*field); },
          [field](W& w, std::size_t, double v) { w.*field = static_cast<Field>(v); }};
}

// an attribute of a one-off element: a field of the part `part_of(w)` (a `const W&` or a `W&`) picks
template <class Part, class Field, class PartOf>
Place of_one(const char* element, const char* attribute, PartOf part_of, Field Part::*field) {
  return {element,
          attribute,
          "",
          as_double(Part{}.*field),
          [](const W&) -> std::size_t { return 1; },
          [part_of, field](const W& w, std::size_t) { return as_double(part_of(w).*field); },
          [part_of, field](W& w, std::size_t, double v) { part_of(w).*field = static_cast<Field>(v); }};
}

// an attribute of <physics>, <contact>, <rover>, <outcome>: a field of its settings
template <class Part, class Field>
Place of_part(const char* element, const char* attribute, Part W::*part, Field Part::*field) {
  return of_one<Part>(
      element, attribute, [part](auto& w) -> auto& { return w.*part; }, field);
}

// an attribute of a sensor inside <sensors> (<imu>, <encoders>, ...): a field of its spec
template <class Spec, class Field>
Place of_sensor(const char* element, const char* attribute, Spec SensorsSpec::*spec, Field Spec::*field) {
  return of_one<Spec>(
      element, attribute, [spec](auto& w) -> auto& { return w.sensors.*spec; }, field);
}

// an attribute of a repeated element (<stairs>, <rocks>, ...): a field of each; --set changes every one
template <class Spec, class Field>
Place of_each(const char* element, const char* attribute, std::vector<Spec> W::*list, Field Spec::*field) {
  return {element,
          attribute,
          element,
          as_double(Spec{}.*field),
          [list](const W& w) { return (w.*list).size(); },
          [list, field](const W& w, std::size_t i) { return as_double((w.*list)[i].*field); },
          [list, field](W& w, std::size_t i, double v) { (w.*list)[i].*field = static_cast<Field>(v); }};
}

// the columns every row has
ParameterInfo info_of(const char* key, T type, const char* unit, double lo, double hi, double def,
                      const std::string& help) {
  ParameterInfo info;
  info.key = key;
  info.type = type;
  info.unit = unit;
  info.min = lo;
  info.max = hi;
  info.default_value = def;
  info.help = help;
  return info;
}

// a row whose value is `scale` times what the file and --set write
SchemaRow row(const char* key, T type, const char* unit, double lo, double hi, const std::string& help, Place p,
              double scale = 1.0) {
  SchemaRow r;
  r.info = info_of(key, type, unit, lo, hi, p.stored_default / scale, help);
  r.info.applies_to = p.applies_to;
  r.info.element = p.element;
  r.info.attribute = p.attribute;
  r.scale = scale;
  r.count = std::move(p.count);
  r.get = [get = std::move(p.get), scale](const W& w, std::size_t i) { return get(w, i) / scale; };
  r.set = [set = std::move(p.set), scale](W& w, std::size_t i, double v) { set(w, i, v * scale); };
  return r;
}

SchemaRow number(const char* key, const char* unit, double lo, double hi, const std::string& help, Place p) {
  return row(key, T::Number, unit, lo, hi, help, std::move(p));
}
SchemaRow integer(const char* key, double lo, double hi, const std::string& help, Place p) {
  return row(key, T::Integer, "", lo, hi, help, std::move(p));
}
// written in degrees, stored in radians
SchemaRow degrees(const char* key, double lo, double hi, const std::string& help, Place p) {
  return row(key, T::Number, "deg", lo, hi, help, std::move(p), kDegToRad);
}
// a seed: an integer in [0, 2^31 - 1]
SchemaRow seed(const char* key, const std::string& help, Place p) {
  return integer(key, 0, 2147483647, help, std::move(p));
}

// a --set key that is not one attribute: `set` gets the checked value
SchemaRow derived(const char* key, T type, const char* unit, double lo, double hi, double def, const std::string& help,
                  std::function<void(W&, double)> set) {
  SchemaRow r;
  r.info = info_of(key, type, unit, lo, hi, def, help);
  r.apply = [set = std::move(set)](W& w, const std::vector<double>& v) { set(w, v[0]); };
  return r;
}

// a --set key that is not one attribute, on every element of a repeated kind (the world needs one)
template <class Spec>
SchemaRow derived_each(const char* key, const char* unit, double lo, double hi, double def, const std::string& help,
                       const char* element, std::vector<Spec> W::*list, std::function<void(W&, double)> set) {
  SchemaRow r = derived(key, T::Number, unit, lo, hi, def, help, std::move(set));
  r.info.applies_to = element;
  r.count = [list](const W& w) { return (w.*list).size(); };
  return r;
}

SchemaRow from_model(SchemaRow r) {  // the default comes from the URDF
  r.info.has_default = false;
  return r;
}

// a dynamic rock field takes fewer rocks than a static one
SchemaRow with_dynamic_rock_limit(SchemaRow r) {
  r.element_max = [](const W& w, std::size_t i, std::string* what) {
    const RockField& f = w.rocks[i];
    if (what) *what = "the dynamic rock field of line " + std::to_string(f.line);
    return static_cast<double>(f.dynamic ? kMaxDynamicRocks : kMaxStaticRocks);
  };
  return r;
}

// arm.q=a,b,c,d,e: the one list key (the joint limits are checked when the rover model is loaded)
SchemaRow arm_q_row() {
  SchemaRow r;
  r.info = info_of("arm.q", T::List, "rad", -kTwoPi, kTwoPi, 0.0,
                   "initial arm joints a,b,c,d,e within the joint limits; the servos hold them");
  r.info.count = 5;
  r.apply = [](W& w, const std::vector<double>& q) {
    w.rover.arm_q = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
    w.rover.has_arm_q = true;
  };
  return r;
}

// place(attribute, field) for the attributes of one kind of element
template <class Part>
auto in_one(const char* element, Part W::*part) {
  return [=](const char* attribute, auto field) { return of_part(element, attribute, part, field); };
}
template <class Spec>
auto in_each(const char* element, std::vector<Spec> W::*list) {
  return [=](const char* attribute, auto field) { return of_each(element, attribute, list, field); };
}
const auto physics = in_one("physics", &W::physics);
const auto contact = in_one("contact", &W::contact);
const auto rover = in_one("rover", &W::rover);
const auto outcome = in_one("outcome", &W::outcome);
const auto heightfield = in_each("heightfield", &W::heightfields);
const auto rocks = in_each("rocks", &W::rocks);
const auto stairs = in_each("stairs", &W::stairs);
const auto ramp = in_each("ramp", &W::ramps);
const auto box = in_each("box", &W::boxes);
const auto marker = in_each("marker", &W::markers);
const auto camera = in_each("camera", &W::cameras);

using P = PhysicsSettings;
using C = ContactSettings;
using R = RoverSpawn;
using O = OutcomeSettings;

// <world>, <physics>, <contact>
std::vector<SchemaRow> solver_rows() {
  const ContactSettings ct;
  return {
      number(kNoKey, "s", 0.0, 1e6, "run length", of_world("world", "duration", &W::duration)),
      seed(kNoKey, "base seed, mixed into the rock placement", of_world("world", "seed", &W::seed)),
      number("physics.dt", "s", kMinDt, kMaxDt, "physics step", physics("dt", &P::dt)),
      integer("physics.iterations", 1, 500, "quickstep solver iterations", physics("iterations", &P::iterations)),
      number("physics.sor", "", 0.1, 2.0, "quickstep over-relaxation", physics("sor", &P::sor)),
      number("physics.erp", "", 0.0, 1.0, "joint error reduction (ERP)", physics("erp", &P::erp)),
      number("physics.cfm", "", 0.0, 1.0, "joint constraint force mixing (CFM)", physics("cfm", &P::cfm)),
      derived("friction", T::Number, "", 0.0, 100.0, ct.mu, "wheel friction: contact.mu and contact.mu2 together",
              [](W& w, double v) { w.contact.mu = w.contact.mu2 = v; }),
      number("contact.mu", "", 0.0, 100.0, "wheel friction along the rolling direction", contact("mu", &C::mu)),
      number("contact.mu2", "", 0.0, 100.0, "wheel friction along the axle", contact("mu2", &C::mu2)),
      number("contact.slip1", "m/(s N)", 0.0, 1.0, "longitudinal force-dependent slip", contact("slip1", &C::slip1)),
      number("contact.slip2", "m/(s N)", 0.0, 1.0, "lateral force-dependent slip", contact("slip2", &C::slip2)),
      number("contact.stiffness", "N/m", 1.0, 1e12, "normal contact stiffness", contact("stiffness", &C::stiffness)),
      number("contact.damping", "N s/m", 0.0, 1e12, "normal contact damping", contact("damping", &C::damping)),
      number("contact.obstacle_mu", "", 0.0, 100.0, "friction of non-wheel contacts",
             contact("obstacle_mu", &C::obstacle_mu)),
      integer(kNoKey, 1, 16, "contact points kept per geom pair", contact("max_per_pair", &C::max_per_pair)),
      number(kNoKey, "m", 0.0, 0.1, "penetration allowed before it is corrected",
             contact("surface_layer", &C::surface_layer)),
      number(kNoKey, "m/s", 0.0, 100.0, "cap on the velocity that removes penetration",
             contact("max_correcting_vel", &C::max_correcting_vel)),
  };
}

// <rover>, and its spawn pose
std::vector<SchemaRow> rover_rows() {
  const RoverSpawn rv;
  return {
      number(kNoKey, "m", 0.0, 5.0, "gap under the lowest wheel at spawn", rover("clearance", &R::clearance)),
      number("speed", "m/s", 0.0, 5.0, "cruise speed of drive tasks", rover("speed", &R::speed)),
      from_model(number("wheel_radius", "m", 0.01, 2.0, "radius of every wheel (default: the URDF's)",
                        rover("wheel_radius", &R::wheel_radius))),
      from_model(number("wheel_torque", "N m", 0.0, 1e5,
                        "wheel motor torque limit (default and 0: the URDF's effort limit)",
                        rover("wheel_torque", &R::wheel_torque))),
      from_model(number("rover.no_load_speed", "rad/s", 0.0, 1e4,
                        "wheel motors' no-load speed: the torque limit falls linearly to 0 there (default and 0: "
                        "the URDF's <drive>, or none)",
                        rover("no_load_speed", &R::no_load_speed))),
      number(kNoKey, "1/s", 0.1, 1e3, "steering servo gain", rover("steer_gain", &R::steer_gain)),
      number(kNoKey, "1/s", 0.1, 1e3, "arm servo gain", rover("arm_gain", &R::arm_gain)),
      number("rover.brake_gain", "1/s", 0.0, 1e3,
             "servo gain of a wheel holding its angle at a 0 rad/s command (0: off)",
             rover("brake_gain", &R::brake_gain)),
      number(kNoKey, "N m", 0.0, 1e3, "Coulomb friction of the rocker and bogie hinges",
             rover("passive_friction", &R::passive_friction)),
      derived("rover.x", T::Number, "m", -kMaxCoordinate, kMaxCoordinate, rv.position.x(), "spawn x",
              [](W& w, double v) { w.rover.position.x() = v; }),
      derived("rover.y", T::Number, "m", -kMaxCoordinate, kMaxCoordinate, rv.position.y(), "spawn y",
              [](W& w, double v) { w.rover.position.y() = v; }),
      derived("rover.yaw_deg", T::Number, "deg", -360.0, 360.0, rv.rpy.z() / kDegToRad, "spawn heading",
              [](W& w, double v) { w.rover.rpy.z() = v * kDegToRad; }),
      number("rover.control_rate", "Hz", 1.0, 10000.0, "controller rate", rover("control_rate", &R::control_rate)),
  };
}

// <stairs>, <ramp>, <rocks>, <heightfield>
std::vector<SchemaRow> terrain_rows() {
  return {
      degrees(kNoKey, -360.0, 360.0, "climbing direction", stairs("yaw_deg", &StairsSpec::yaw)),
      integer(kNoKey, 1, 200, "number of steps", stairs("steps", &StairsSpec::steps)),
      number("step_height", "m", kMinExtent, 5.0, "rise of every stairs step", stairs("rise", &StairsSpec::rise)),
      number("stairs.run", "m", 0.01, 50.0, "tread depth of every stairs step", stairs("run", &StairsSpec::run)),
      number(kNoKey, "m", 0.01, 100.0, "stairs width", stairs("width", &StairsSpec::width)),
      number(kNoKey, "m", 0.0, 1000.0, "length of the platform at the top", stairs("landing", &StairsSpec::landing)),
      degrees(kNoKey, -360.0, 360.0, "uphill direction", ramp("yaw_deg", &RampSpec::yaw)),
      number(kNoKey, "m", 0.01, 1000.0, "horizontal length", ramp("length", &RampSpec::length)),
      number(kNoKey, "m", 0.01, 1000.0, "ramp width", ramp("width", &RampSpec::width)),
      number(kNoKey, "m", kMinExtent, 100.0, "rise at the top edge", ramp("height", &RampSpec::height)),
      with_dynamic_rock_limit(
          integer("rocks.count", 0, kMaxStaticRocks,
                  "rocks of every rock field (a dynamic field takes at most " + std::to_string(kMaxDynamicRocks) + ")",
                  rocks("count", &RockField::count))),
      seed(kNoKey, "rock placement seed", rocks("seed", &RockField::seed)),
      number(kNoKey, "kg/m^3", 1.0, 1e5, "rock density", rocks("density", &RockField::density)),
      number(kNoKey, "", 0.0, 0.9, "fraction of a static rock's height below the terrain",
             rocks("embed", &RockField::embed)),
      derived_each("rocks.size_max", "m", kMinExtent, 10.0, RockField{}.size_max, "largest rock diameter", "rocks",
                   &W::rocks,
                   [](W& w, double v) {
                     for (auto& r : w.rocks) {
                       r.size_max = v;
                       r.size_min = std::min(r.size_min, v);
                     }
                   }),
      number("terrain.amplitude", "m", 0.0, 100.0, "amplitude of every heightfield",
             heightfield("amplitude", &HeightfieldSpec::amplitude)),
      number(kNoKey, "m", 1e-3, 1e4, "wavelength of the coarsest noise octave",
             heightfield("feature", &HeightfieldSpec::feature)),
      integer(kNoKey, 1, 8, "noise octaves", heightfield("octaves", &HeightfieldSpec::octaves)),
      seed("terrain.seed", "noise seed of every heightfield (the world seed does not change the terrain)",
           heightfield("seed", &HeightfieldSpec::seed)),
      number(kNoKey, "m", 0.0, 1e4, "radius around the spawn where the noise fades to 0",
             heightfield("flat_radius", &HeightfieldSpec::flat_radius)),
  };
}

// <ground>, <box>, <marker>, <camera>
std::vector<SchemaRow> object_rows() {
  return {
      number("ground.height", "m", -kMaxCoordinate, kMaxCoordinate, "height of the ground plane",
             of_part("ground", "height", &W::ground, &GroundPlane::height)),
      number(kNoKey, "kg", 0.0, 1e6, "box mass (0: fixed in the world)", box("mass", &BoxSpec::mass)),
      number(kNoKey, "m", 1e-4, 10.0, "marker sphere radius", marker("radius", &MarkerSpec::radius)),
      number(kNoKey, "deg", 1.0, 170.0, "vertical field of view", camera("fov_deg", &CameraSpec::fov_deg)),
  };
}

// an attribute of a <soil>'s model (SoilSpec::params): a field of each patch's parameters
template <class Field>
Place of_soil_model(const char* attribute, Field SoilParameters::*field) {
  return {"soil",
          attribute,
          "soil",
          as_double(SoilParameters{}.*field),
          [](const W& w) { return w.soils.size(); },
          [field](const W& w, std::size_t i) { return as_double(w.soils[i].params.*field); },
          [field](W& w, std::size_t i, double v) { w.soils[i].params.*field = static_cast<Field>(v); }};
}

SchemaRow from_preset(SchemaRow r) {  // the default is the <soil type>'s
  r.info.has_default = false;
  return r;
}

// <soil>: the model's parameters (a preset's unless given; soil_error() checks them together once read), the
// rut grid and the stage's settings
std::vector<SchemaRow> soil_rows() {
  using Q = SoilParameters;
  using S = SoilSpec;
  const auto soil = in_each("soil", &W::soils);
  const auto model = [](const char* attribute, double Q::*field) { return of_soil_model(attribute, field); };
  return {
      from_preset(number(kNoKey, "", 1e-3, 3.0, "sinkage exponent n", model("n", &Q::n))),
      from_preset(number(kNoKey, "N/m^(n+1)", 0.0, 1e9, "cohesive modulus of deformation", model("k_c", &Q::k_c))),
      from_preset(
          number(kNoKey, "N/m^(n+2)", 1e-3, 1e10, "frictional modulus of deformation", model("k_phi", &Q::k_phi))),
      from_preset(number(kNoKey, "Pa", 0.0, 1e7, "cohesion", model("cohesion", &Q::cohesion))),
      from_preset(degrees(kNoKey, 0.0, 80.0, "internal friction angle", model("friction_deg", &Q::friction_angle))),
      from_preset(number(kNoKey, "m", 1e-5, 1.0, "shear deformation modulus K (Janosi-Hanamoto)",
                         model("shear_modulus", &Q::shear_modulus))),
      from_preset(number(kNoKey, "m", 1e-5, 1.0, "lateral shear deformation modulus K_y",
                         model("lateral_shear_modulus", &Q::lateral_shear_modulus))),
      number(kNoKey, "", 0.0, 0.99, "a0 of the max-stress angle (a0 + a1 s) theta_1", model("a0", &Q::max_stress_a0)),
      number(kNoKey, "", -0.49, 0.49, "a1 of the max-stress angle (a0 +- a1 in [0, 1))",
             model("a1", &Q::max_stress_a1)),
      number(kNoKey, "", 0.0, 0.99, "exit angle over entry angle", model("exit_ratio", &Q::exit_angle_ratio)),
      number(kNoKey, "m", 1e-3, 1.0, "rut grid spacing", soil("cell", &S::cell)),
      number(kNoKey, "N s/m", 0.0, 1e7, "damping per wheel along the surface normal", soil("damping", &S::damping)),
      number(kNoKey, "", 0.0, 1.0, "fraction of a rut's depth the surface recovers", soil("rebound", &S::rebound)),
      integer(kNoKey, 2, 32, "quadrature nodes on each side of the max-stress angle", soil("points", &S::points)),
      number(kNoKey, "m/s", 1e-4, 1.0, "speed below which slip is regularised", soil("v_min", &S::v_min)),
  };
}

// an attribute of <wheel_bench>: a field of the bench or of its wheel (`part_of` picks which); --set
// needs the element
template <class Part, class Field, class PartOf>
Place of_bench(const char* attribute, PartOf part_of, Field Part::*field) {
  Place p = of_one<Part>("wheel_bench", attribute, part_of, field);
  p.applies_to = "wheel_bench";
  p.count = [](const W& w) -> std::size_t { return w.wheel_bench.enabled ? 1 : 0; };
  return p;
}

// <wheel_bench>: the single-wheel soil bench's rig and the slips it runs
std::vector<SchemaRow> bench_rows() {
  using B = WheelBenchElement;
  using G = WheelBenchRig;
  const auto at = [](const char* attribute, auto field) {
    return of_bench(
        attribute, [](auto& w) -> auto& { return w.wheel_bench; }, field);
  };
  const auto wheel = [](const char* attribute, double WheelShape::*field) {
    Place p = of_bench(
        attribute, [](auto& w) -> auto& { return w.wheel_bench.wheel; }, field);
    p.stored_default = G{}.wheel.*field;
    return p;
  };
  return {
      number("bench.radius", "m", 0.01, 2.0, "bench wheel radius", wheel("radius", &WheelShape::radius)),
      number("bench.width", "m", 0.005, 2.0, "bench wheel width", wheel("width", &WheelShape::width)),
      number("bench.wheel_mass", "kg", 0.01, 1000.0, "bench wheel mass (part of the load)",
             at("wheel_mass", &G::wheel_mass)),
      number("bench.load", "N", 0.1, 1e5, "vertical load on the bench wheel (above its own weight)",
             at("load", &G::load)),
      number("bench.speed", "m/s", 0.001, 5.0, "forward speed of the bench's carriage", at("speed", &G::speed)),
      number("bench.settle", "s", 0.01, 1000.0, "settling time at each slip", at("settle", &G::settle)),
      number("bench.measure", "s", 0.01, 1000.0, "averaging time at each slip", at("measure", &G::measure)),
      number("bench.slip_min", "", 0.0, 0.95, "first slip of the bench", at("slip_min", &B::slip_min)),
      number("bench.slip_max", "", 0.0, 0.95, "last slip of the bench (at least slip_min)",
             at("slip_max", &B::slip_max)),
      number("bench.slip_step", "", 0.001, 0.95, "slip between two bench points", at("slip_step", &B::slip_step)),
  };
}

// a mission task's attribute: a field of the task (its index: the task's in <mission>); `def` is the
// kind's default (in the unit the file writes), which the reader gives the task before its attributes
SchemaRow task_row(SchemaRow r, double def) {
  r.info.default_value = def;
  return r;
}

// the mission tasks' numbers (their points, joint lists and choices are read with them)
std::vector<SchemaRow> task_rows() {
  using M = MissionTask;
  const auto in = [](const char* kind) { return in_each(kind, &W::mission); };
  const auto timeout = [&](const char* kind) {
    return task_row(number(kNoKey, "s", 0.0, 1e6,
                           "the task fails when it takes longer (0: three times its expected time and a margin)",
                           in(kind)("timeout", &M::timeout)),
                    0.0);
  };
  return {
      task_row(number(kNoKey, "m/s", 0.0, 5.0, "driving speed (0: the rover's cruise speed)",
                      in("drive_to")("speed", &M::speed)),
               0.0),
      task_row(number(kNoKey, "m", 0.001, 10.0, "arrival distance", in("drive_to")("tolerance", &M::tolerance)), 0.05),
      timeout("drive_to"),
      task_row(
          degrees(kNoKey, -360.0, 360.0, "world heading to turn to", in("turn_in_place")("heading_deg", &M::heading)),
          0.0),
      task_row(number(kNoKey, "rad/s", 0.01, 3.0, "turn rate", in("turn_in_place")("rate", &M::rate)), 0.4),
      task_row(
          degrees(kNoKey, 0.01, 90.0, "heading error accepted", in("turn_in_place")("tolerance_deg", &M::tolerance)),
          2.0),
      timeout("turn_in_place"),
      task_row(number(kNoKey, "m/s", 1e-4, 2.0, "tool speed along the line", in("arm_line")("speed", &M::speed)), 0.05),
      task_row(
          number(kNoKey, "m", 1e-4, 1.0, "tool error accepted at the end", in("arm_line")("tolerance", &M::tolerance)),
          0.005),
      timeout("arm_line"),
      task_row(number(kNoKey, "s", 0.01, 1e4, "move time", in("arm_joints")("duration", &M::duration)), 2.0),
      task_row(number(kNoKey, "m", 1e-4, 1.0, "tool error accepted", in("reach")("tolerance", &M::tolerance)), 0.01),
      task_row(number(kNoKey, "m/s", 1e-4, 2.0, "tool speed of the approach", in("reach")("speed", &M::speed)), 0.05),
      timeout("reach"),
      task_row(number(kNoKey, "s", 0.0, 1e6, "how long the operator drives", in("teleop")("duration", &M::duration)),
               60.0),
      task_row(number(kNoKey, "m/s", 0.01, 5.0, "full forward speed", in("teleop")("speed", &M::speed)), 0.4),
      task_row(number(kNoKey, "rad/s", 0.01, 5.0, "full turn rate", in("teleop")("rate", &M::rate)), 0.6),
      task_row(number(kNoKey, "s", 0.0, 1e6, "wait time", in("wait")("duration", &M::duration)), 0.0),
  };
}

// the experiment keys (docs/simulator.md), <telemetry>, <outcome>, arm.q
std::vector<SchemaRow> run_rows() {
  const RoverSpawn rv;
  const PhysicsSettings ph;
  return {
      derived("suspension.locked", T::Boolean, "", 0, 1, rv.suspension_locked ? 1 : 0,
              "1: rocker and bogie joints held rigid at their spawn angles, 0: free",
              [](W& w, double v) { w.rover.suspension_locked = v != 0.0; }),
      derived("slope_deg", T::Number, "deg", 0.0, 89.0, ph.slope / kDegToRad,
              "ground slope: gravity tilted as on a uniform slope",
              [](W& w, double v) { w.physics.slope = v * kDegToRad; }),
      derived("slope_dir_deg", T::Number, "deg", -360.0, 360.0, ph.slope_dir / kDegToRad,
              "uphill direction of slope_deg, from world +x towards +y",
              [](W& w, double v) { w.physics.slope_dir = v * kDegToRad; }),
      number("telemetry.rate", "Hz", 0.1, 10000.0, "telemetry rows per simulated second",
             of_world("telemetry", "rate", &W::telemetry_rate)),
      derived("telemetry.loads", T::Boolean, "", 0, 1, 0,
              "1: the telemetry has the loads' columns (motor torques, wheel forces, joint reactions)",
              [](W& w, double v) { w.telemetry_loads = v != 0.0; }),
      degrees("outcome.tip_angle_deg", 1.0, 180.0, "tip-over angle of roll or pitch",
              outcome("tip_angle_deg", &O::tip_angle)),
      number("outcome.stuck_time", "s", 0.1, 1e6, "time without progress that counts as stuck",
             outcome("stuck_time", &O::stuck_time)),
      number(kNoKey, "m", 0.0, 100.0, "distance that counts as progress",
             outcome("stuck_distance", &O::stuck_distance)),
      number(kNoKey, "m/s", 0.1, 1e6, "a body faster than this has diverged",
             outcome("max_linear_speed", &O::max_linear_speed)),
      number(kNoKey, "rad/s", 0.1, 1e7, "a body turning faster than this has diverged",
             outcome("max_angular_speed", &O::max_angular_speed)),
      arm_q_row(),
  };
}

// the rate, resolution and noise of an angle sensor group
void add_angle_sensor_rows(std::vector<SchemaRow>& rows, const char* element, AngleSensorSpec SensorsSpec::*spec) {
  using A = AngleSensorSpec;
  const auto at = [&](const char* attribute, double A::*field) { return of_sensor(element, attribute, spec, field); };
  rows.push_back(number(kNoKey, "Hz", 0.1, 1.0 / kMinDt, "samples per second", at("rate_hz", &A::rate_hz)));
  rows.push_back(degrees(kNoKey, 0.0, 90.0, "one count (0: not quantised)", at("resolution_deg", &A::resolution)));
  rows.push_back(degrees(kNoKey, 0.0, 90.0, "white noise, standard deviation", at("noise_deg", &A::noise)));
}

// <sensors>: <imu>, <encoders>, <steering>, <suspension>, <arm_encoders>
std::vector<SchemaRow> sensor_rows() {
  using I = ImuSpec;
  using E = EncoderSpec;
  const auto imu = [](const char* attribute, double I::*field) {
    return of_sensor("imu", attribute, &SensorsSpec::imu, field);
  };
  const auto enc = [](const char* attribute, double E::*field) {
    return of_sensor("encoders", attribute, &SensorsSpec::encoders, field);
  };
  std::vector<SchemaRow> rows = {
      number(kNoKey, "Hz", 0.1, 1.0 / kMinDt, "samples per second", imu("rate_hz", &I::rate_hz)),
      number(kNoKey, "m/s^2/sqrt(Hz)", 0.0, 10.0, "accelerometer white noise density",
             imu("accel_noise_density", &I::accel_noise_density)),
      number(kNoKey, "m/s^3/sqrt(Hz)", 0.0, 10.0, "accelerometer bias random walk",
             imu("accel_bias_random_walk", &I::accel_bias_random_walk)),
      number(kNoKey, "rad/s/sqrt(Hz)", 0.0, 1.0, "gyro white noise density",
             imu("gyro_noise_density", &I::gyro_noise_density)),
      number(kNoKey, "rad/s^2/sqrt(Hz)", 0.0, 1.0, "gyro bias random walk",
             imu("gyro_bias_random_walk", &I::gyro_bias_random_walk)),
      number(kNoKey, "m/s^2", 0.1, 1e4, "accelerometer saturation per axis", imu("accel_range", &I::accel_range)),
      number(kNoKey, "rad/s", 0.1, 1e3, "gyro saturation per axis", imu("gyro_range", &I::gyro_range)),
      number(kNoKey, "Hz", 0.1, 1.0 / kMinDt, "samples per second", enc("rate_hz", &E::rate_hz)),
      integer(kNoKey, 1, 1e9, "ticks per wheel revolution", enc("ticks_per_rev", &E::ticks_per_rev)),
  };
  add_angle_sensor_rows(rows, "steering", &SensorsSpec::steering);
  add_angle_sensor_rows(rows, "suspension", &SensorsSpec::suspension);
  add_angle_sensor_rows(rows, "arm_encoders", &SensorsSpec::arm_encoders);
  using F = WheelForceSpec;
  using T6 = ForceTorqueSpec;
  const auto wheel = [](const char* attribute, double F::*field) {
    return of_sensor("wheel_forces", attribute, &SensorsSpec::wheel_forces, field);
  };
  const auto ft = [](const char* attribute, double T6::*field) {
    return of_sensor("force_torque", attribute, &SensorsSpec::force_torque, field);
  };
  rows.push_back(number(kNoKey, "Hz", 0.1, 1.0 / kMinDt, "samples per second", wheel("rate_hz", &F::rate_hz)));
  rows.push_back(number(kNoKey, "N", 0.0, 1e4, "white noise per axis, standard deviation", wheel("noise", &F::noise)));
  rows.push_back(number(kNoKey, "Hz", 0.1, 1.0 / kMinDt, "samples per second", ft("rate_hz", &T6::rate_hz)));
  rows.push_back(number(kNoKey, "N", 0.0, 1e4, "force white noise per axis, standard deviation",
                        ft("force_noise", &T6::force_noise)));
  rows.push_back(number(kNoKey, "N m", 0.0, 1e4, "torque white noise per axis, standard deviation",
                        ft("torque_noise", &T6::torque_noise)));
  return rows;
}

std::vector<SchemaRow> table() {
  std::vector<SchemaRow> rows;
  for (auto part : {solver_rows(), rover_rows(), terrain_rows(), object_rows(), run_rows(), sensor_rows(), task_rows(),
                    soil_rows(), bench_rows()})
    for (auto& r : part) rows.push_back(std::move(r));
  return rows;
}

}  // namespace

namespace detail {

const std::vector<SchemaRow>& schema_rows() {
  static const std::vector<SchemaRow> rows = table();
  return rows;
}

}  // namespace detail

}  // namespace mobmanip::sim
