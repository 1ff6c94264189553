// The single-wheel soil bench (wheel_bench.hpp): carriage -(slider x, driven)- world, sled -(slider z,
// free)- carriage, wheel -(hinge y, driven)- sled; the soil stage's wheel step on a strip of soil.

#include "mobmanip/sim/wheel_bench.hpp"

#include <ode/ode.h>

#include <cmath>
#include <string>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/scene.hpp"
#include "physics/ode_handles.hpp"
#include "physics/soil.hpp"
#include "physics/terrain_builder.hpp"

namespace mobmanip::sim {
namespace {

void check_spec(const WheelBenchSpec& spec, const std::vector<double>& slips) {
  auto positive = [](double v, const char* what) {
    if (!(std::isfinite(v) && v > 0.0)) throw InputError(std::string("wheel bench: ") + what + " must be > 0");
  };
  positive(spec.wheel.radius, "wheel radius");
  positive(spec.wheel.width, "wheel width");
  positive(spec.wheel_mass, "wheel mass");
  positive(spec.load, "load");
  positive(spec.speed, "speed");
  positive(spec.gravity, "gravity");
  positive(spec.dt, "dt");
  positive(spec.settle, "settle time");
  positive(spec.measure, "measuring time");
  if (spec.load <= spec.wheel_mass * spec.gravity)
    throw InputError("wheel bench: the load must exceed the wheel's own weight");
  const std::string why = soil_error(spec.soil.params);
  if (!why.empty()) throw InputError("wheel bench: soil: " + why);
  for (double s : slips)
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

}  // namespace

std::vector<WheelBenchPoint> run_wheel_bench(const WheelBenchSpec& spec, const std::vector<double>& slips) {
  check_spec(spec, slips);
  physics::ode_init_once();
  const double r = spec.wheel.radius;
  const double distance = spec.speed * (spec.settle + spec.measure) * static_cast<double>(slips.size());
  WorldDescription world;
  world.physics.dt = spec.dt;
  world.physics.space = BroadPhase::Hash;
  world.ground.enabled = true;
  SoilSpec soil = spec.soil;
  soil.region = Eigen::Vector4d(-2.0 * r, -spec.wheel.width, distance + 4.0 * r, spec.wheel.width);
  physics::WorldHandle ode(dWorldCreate());
  dWorldSetGravity(ode.get(), 0.0, 0.0, -spec.gravity);
  dWorldSetAutoDisableFlag(ode.get(), 0);
  SceneDescription scene;
  physics::Terrain terrain(world, ode.get(), scene, 0);
  physics::SoilPatch patch(soil);

  const Eigen::Vector3d centre(0.0, 0.0, r);
  const double sled_mass = spec.load / spec.gravity - spec.wheel_mass;
  dBodyID carriage = make_body(ode.get(), 10.0, 0.1, centre + Eigen::Vector3d(0, 0, 0.5));
  dBodyID sled = make_body(ode.get(), sled_mass, 0.05, centre);
  dBodyID wheel = dBodyCreate(ode.get());
  dMass m;
  dMassSetCylinderTotal(&m, spec.wheel_mass, 2, r, spec.wheel.width);  // axis along y
  dBodySetMass(wheel, &m);
  dBodySetPosition(wheel, centre.x(), centre.y(), centre.z());
  dBodySetGravityMode(carriage, 0);  // the carriage rides its rail; the load is the sled and the wheel
  dJointID rail = dJointCreateSlider(ode.get(), nullptr);
  dJointAttach(rail, carriage, nullptr);
  dJointSetSliderAxis(rail, 1.0, 0.0, 0.0);
  dJointSetSliderParam(rail, dParamVel, spec.speed);
  dJointSetSliderParam(rail, dParamFMax, 1e6);
  dJointFeedback rail_force{};
  dJointSetFeedback(rail, &rail_force);
  dJointID lift = dJointCreateSlider(ode.get(), nullptr);
  dJointAttach(lift, carriage, sled);
  dJointSetSliderAxis(lift, 0.0, 0.0, 1.0);
  dJointID axle = dJointCreateHinge(ode.get(), nullptr);
  dJointAttach(axle, wheel, sled);  // ODE's hinge rate is body 1's relative to body 2
  dJointSetHingeAnchor(axle, centre.x(), centre.y(), centre.z());
  dJointSetHingeAxis(axle, 0.0, 1.0, 0.0);  // a positive rate rolls the wheel along +x
  dJointSetHingeParam(axle, dParamFMax, 1e5);
  dJointFeedback axle_force{};
  dJointSetFeedback(axle, &axle_force);

  std::vector<WheelBenchPoint> out;
  double travel_sign = 1.0;
  Eigen::Vector3d contact;
  const long settle_steps = std::lround(spec.settle / spec.dt), measure_steps = std::lround(spec.measure / spec.dt);
  for (double s : slips) {
    dJointSetHingeParam(axle, dParamVel, spec.speed / (r * (1.0 - s)));
    WheelBenchPoint p;
    p.slip = s;
    for (long k = 0; k < settle_steps + measure_steps; ++k) {
      const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(dBodyGetPosition(wheel));
      const physics::WheelSoil w = physics::soil_wheel_step(patch, terrain, wheel, c, Eigen::Vector3d::UnitY(),
                                                            spec.wheel, travel_sign, contact);
      dWorldStep(ode.get(), spec.dt);
      if (k < settle_steps) continue;
      // the rail holds the carriage back with -DP; the hinge motor's torque on the wheel (body 1) about +y
      p.drawbar_pull -= rail_force.f1[0];
      p.torque += axle_force.t1[1];
      p.sinkage += w.sinkage;
      p.normal += w.normal;
    }
    const double k = static_cast<double>(measure_steps);
    p.drawbar_pull /= k;
    p.torque /= k;
    p.sinkage /= k;
    p.normal /= k;
    out.push_back(p);
  }
  return out;
}

}  // namespace mobmanip::sim
