// The single-wheel soil bench (wheel_bench.hpp): carriage -(slider x, driven)- world, sled -(slider z,
// free)- carriage, wheel -(hinge y, driven)- sled; the soil stage's wheel step on a strip of soil.

#include "mobmanip/sim/wheel_bench.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/scene.hpp"
#include "physics/ode_handles.hpp"
#include "physics/soil.hpp"
#include "physics/terrain_builder.hpp"
#include "text.hpp"

namespace mobmanip::sim {
namespace {

// the soil as a strip along +x, long enough for `points` slip points at the carriage's speed
SoilSpec bench_soil(const WheelBenchSpec& spec, std::size_t points) {
  const double r = spec.wheel.radius;
  const double distance = spec.speed * (spec.settle + spec.measure) * static_cast<double>(points);
  SoilSpec soil = spec.soil;
  soil.region = Eigen::Vector4d(-2.0 * r, -spec.wheel.width, distance + 4.0 * r, spec.wheel.width);
  return soil;
}

// what is wrong with a spec for `points` slip points, or ""
std::string spec_error(const WheelBenchSpec& spec, std::size_t points) {
  const std::pair<double, const char*> positive[] = {{spec.wheel.radius, "wheel radius"},
                                                     {spec.wheel.width, "wheel width"},
                                                     {spec.wheel_mass, "wheel mass"},
                                                     {spec.load, "load"},
                                                     {spec.speed, "speed"},
                                                     {spec.gravity, "gravity"},
                                                     {spec.dt, "dt"},
                                                     {spec.settle, "settle time"},
                                                     {spec.measure, "measuring time"}};
  for (const auto& [v, what] : positive)
    if (!(std::isfinite(v) && v > 0.0)) return std::string(what) + " must be > 0";
  if (spec.load <= spec.wheel_mass * spec.gravity)
    return "the load of " + detail::format_number(spec.load) + " N does not exceed the wheel's own weight of " +
           detail::format_number(spec.wheel_mass * spec.gravity) + " N";
  const std::string why = soil_error(spec.soil.params);
  if (!why.empty()) return "soil: " + why;
  const Eigen::Vector4d g = bench_soil(spec, points).region;
  const double cell = spec.soil.cell;
  const double nodes = (std::floor((g[2] - g[0]) / cell) + 2.0) * (std::floor((g[3] - g[1]) / cell) + 2.0);
  if (!(nodes <= kMaxSoilNodes))
    return "the soil strip of " + detail::format_number(g[2] - g[0]) + " m the bench runs on holds " +
           detail::format_number(nodes) + " rut-grid nodes of " + detail::format_number(cell) + " m, more than " +
           detail::format_number(kMaxSoilNodes) + " (fewer points, a lower speed, shorter times or a larger cell)";
  return "";
}

void check_spec(const WheelBenchSpec& spec, std::size_t points) {
  const std::string why = spec_error(spec, points);
  if (!why.empty()) throw InputError("wheel bench: " + why);
}

void check_slip(double s) {
  if (!(s >= 0.0 && s <= 0.95)) throw InputError("wheel bench: slip " + std::to_string(s) + " is not in [0, 0.95]");
}

dBodyID make_body(dWorldID world, double mass, double radius, const Eigen::Vector3d& at) {
  dBodyID b = dBodyCreate(world);
  dMass m;
  dMassSetSphereTotal(&m, mass, radius);
  dBodySetMass(b, &m);
  dBodySetPosition(b, at.x(), at.y(), at.z());
  return b;
}

// the ground plane under the bench: a world of nothing but <ground>
WorldDescription bench_ground(const WheelBenchSpec& spec) {
  WorldDescription world;
  world.physics.dt = spec.dt;
  world.physics.space = BroadPhase::Hash;
  world.ground.enabled = true;
  return world;
}

dWorldID checked_world(const WheelBenchSpec& spec, std::size_t points) {
  check_spec(spec, points);
  physics::ode_init_once();
  return dWorldCreate();
}

}  // namespace

// The ODE world, the soil strip and the rig's bodies and joints; the joint feedbacks live here (ODE writes
// into them), so the Impl never moves.
struct WheelBench::Impl {
  WheelBenchSpec spec;
  physics::WorldHandle ode;
  SceneDescription scene;
  physics::Terrain terrain;
  physics::SoilPatch patch;
  dBodyID carriage = nullptr, sled = nullptr, wheel = nullptr;
  dJointID rail = nullptr, axle = nullptr;
  dJointFeedback rail_force{}, axle_force{};
  double travel_sign = 1.0;
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();
  long settle_steps = 0, measure_steps = 0, steps = 0;

  Impl(const WheelBenchSpec& s, std::size_t points)
      : spec(s),
        ode(checked_world(s, points)),
        terrain(bench_ground(s), ode.get(), scene, 0),
        patch(bench_soil(s, points)),
        settle_steps(std::lround(s.settle / s.dt)),
        measure_steps(std::lround(s.measure / s.dt)) {
    dWorldSetGravity(ode.get(), 0.0, 0.0, -spec.gravity);
    dWorldSetAutoDisableFlag(ode.get(), 0);
    build_rig();
  }

  void build_rig() {
    const double r = spec.wheel.radius;
    const Eigen::Vector3d centre(0.0, 0.0, r);
    const double sled_mass = spec.load / spec.gravity - spec.wheel_mass;
    carriage = make_body(ode.get(), 10.0, 0.1, centre + Eigen::Vector3d(0, 0, 0.5));
    sled = make_body(ode.get(), sled_mass, 0.05, centre);
    wheel = dBodyCreate(ode.get());
    dMass m;
    dMassSetCylinderTotal(&m, spec.wheel_mass, 2, r, spec.wheel.width);  // axis along y
    dBodySetMass(wheel, &m);
    dBodySetPosition(wheel, centre.x(), centre.y(), centre.z());
    dBodySetGravityMode(carriage, 0);  // the carriage rides its rail; the load is the sled and the wheel
    rail = dJointCreateSlider(ode.get(), nullptr);
    dJointAttach(rail, carriage, nullptr);
    dJointSetSliderAxis(rail, 1.0, 0.0, 0.0);
    dJointSetSliderParam(rail, dParamVel, spec.speed);
    dJointSetSliderParam(rail, dParamFMax, 1e6);
    dJointSetFeedback(rail, &rail_force);
    dJointID lift = dJointCreateSlider(ode.get(), nullptr);
    dJointAttach(lift, carriage, sled);
    dJointSetSliderAxis(lift, 0.0, 0.0, 1.0);
    axle = dJointCreateHinge(ode.get(), nullptr);
    dJointAttach(axle, wheel, sled);  // ODE's hinge rate is body 1's relative to body 2
    dJointSetHingeAnchor(axle, centre.x(), centre.y(), centre.z());
    dJointSetHingeAxis(axle, 0.0, 1.0, 0.0);  // a positive rate rolls the wheel along +x
    dJointSetHingeParam(axle, dParamFMax, 1e5);
    dJointSetFeedback(axle, &axle_force);
  }

  // one physics step: the soil's forces on the wheel, then ODE's step
  physics::WheelSoil step() {
    const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(dBodyGetPosition(wheel));
    const physics::WheelSoil w =
        physics::soil_wheel_step(patch, terrain, wheel, c, Eigen::Vector3d::UnitY(), spec.wheel, travel_sign, contact);
    dWorldStep(ode.get(), spec.dt);
    ++steps;
    return w;
  }
};

WheelBench::WheelBench(const WheelBenchSpec& spec, std::size_t points) : impl_(std::make_unique<Impl>(spec, points)) {}

WheelBench::~WheelBench() = default;

std::optional<WheelBenchPoint> WheelBench::run_point(double slip, const std::atomic<bool>* stop) {
  check_slip(slip);
  Impl& b = *impl_;
  dJointSetHingeParam(b.axle, dParamVel, b.spec.speed / (b.spec.wheel.radius * (1.0 - slip)));
  WheelBenchPoint p;
  p.slip = slip;
  for (long k = 0; k < b.settle_steps + b.measure_steps; ++k) {
    if (stop && stop->load(std::memory_order_relaxed)) return std::nullopt;
    const physics::WheelSoil w = b.step();
    if (k < b.settle_steps) continue;
    // the rail holds the carriage back with -DP; the hinge motor's torque on the wheel (body 1) about +y
    p.drawbar_pull -= b.rail_force.f1[0];
    p.torque += b.axle_force.t1[1];
    p.sinkage += w.sinkage;
    p.normal += w.normal;
  }
  const double k = static_cast<double>(b.measure_steps);
  p.drawbar_pull /= k;
  p.torque /= k;
  p.sinkage /= k;
  p.normal /= k;
  return p;
}

long WheelBench::steps() const {
  return impl_->steps;
}

long WheelBench::steps_per_point() const {
  return impl_->settle_steps + impl_->measure_steps;
}

double WheelBench::time() const {
  return static_cast<double>(impl_->steps) * impl_->spec.dt;
}

double WheelBench::carriage_travel() const {
  return dBodyGetPosition(impl_->carriage)[0];
}

Eigen::Vector3d WheelBench::wheel_position() const {
  return Eigen::Map<const Eigen::Vector3d>(dBodyGetPosition(impl_->wheel));
}

std::vector<WheelBenchPoint> run_wheel_bench(const WheelBenchSpec& spec, const std::vector<double>& slips) {
  check_spec(spec, slips.size());
  for (double s : slips) check_slip(s);
  WheelBench bench(spec, slips.size());
  std::vector<WheelBenchPoint> out;
  for (double s : slips) out.push_back(*bench.run_point(s));
  return out;
}

const std::vector<WheelBenchColumn>& wheel_bench_columns() {
  static const std::vector<WheelBenchColumn> columns = {{"slip", "%.4f", &WheelBenchPoint::slip},
                                                        {"drawbar_pull_n", "%.5f", &WheelBenchPoint::drawbar_pull},
                                                        {"torque_nm", "%.6f", &WheelBenchPoint::torque},
                                                        {"sinkage_m", "%.7f", &WheelBenchPoint::sinkage},
                                                        {"normal_n", "%.4f", &WheelBenchPoint::normal}};
  return columns;
}

std::string wheel_bench_csv_header() {
  std::string out;
  for (const WheelBenchColumn& c : wheel_bench_columns()) out += std::string(out.empty() ? "" : ",") + c.name;
  return out;
}

std::string wheel_bench_csv_row(const WheelBenchPoint& point) {
  std::string out;
  for (const WheelBenchColumn& c : wheel_bench_columns()) {
    char field[64];
    std::snprintf(field, sizeof field, c.format, point.*c.value);
    out += std::string(out.empty() ? "" : ",") + field;
  }
  return out + "\n";
}

std::vector<double> wheel_bench_slips(const WheelBenchElement& bench) {
  std::vector<double> out;
  for (long k = 0;; ++k) {
    const double s = bench.slip_min + static_cast<double>(k) * bench.slip_step;
    if (s > bench.slip_max + 1e-9) break;
    out.push_back(std::min(s, bench.slip_max));
  }
  return out;
}

WheelBenchSpec wheel_bench_spec(const WorldDescription& world, const std::string& file) {
  const WheelBenchElement& b = world.wheel_bench;
  const std::string at = (file.empty() ? world.path : file) + ":" + std::to_string(b.line) + ": <wheel_bench>";
  if (!b.enabled) throw InputError((file.empty() ? world.path : file) + ": the world has no <wheel_bench>");
  if (world.soils.size() != 1)
    throw InputError(at + " needs exactly one <soil> (the world has " + std::to_string(world.soils.size()) + ")");
  const Eigen::Vector3d g = world.physics.gravity;
  if (g.x() != 0.0 || g.y() != 0.0 || !(g.z() < 0.0))
    throw InputError(at + ": the bench needs gravity straight down (0 0 -g), not " + detail::format_number(g.x()) +
                     " " + detail::format_number(g.y()) + " " + detail::format_number(g.z()));
  if (world.physics.slope != 0.0) throw InputError(at + ": the bench stands on level ground (no --set slope_deg)");
  if (b.slip_max < b.slip_min)
    throw InputError(at + ": slip_max " + detail::format_number(b.slip_max) + " is below slip_min " +
                     detail::format_number(b.slip_min));
  WheelBenchSpec spec;
  static_cast<WheelBenchRig&>(spec) = b;
  spec.gravity = -g.z();
  spec.dt = world.physics.dt;
  spec.soil = world.soils.front();
  const std::string why = spec_error(spec, wheel_bench_slips(b).size());
  if (!why.empty()) throw InputError(at + ": " + why);
  return spec;
}

}  // namespace mobmanip::sim
